/* The command line glewinfo and visualinfo share, in GLEW's single-dash style. */
#ifndef TOOL_ARGS_H
#define TOOL_ARGS_H

#include "glcontext.h"

typedef struct tool_args {
  glctx_options context;
  int experimental; /* glewinfo: set glewExperimental before glewInit */
  int help;
} tool_args;

/* Parses argv into `out`. On a bad argument prints
   "<tool>: error: <option>: <what>" to stderr and returns -1. */
int tool_args_parse(const char *tool, int argc, char **argv, tool_args *out);
void tool_args_usage(const char *tool, const char *summary);

/* Creates the context the arguments ask for, or prints the error and returns NULL. */
glctx *tool_create_context(const char *tool, const tool_args *args);

/* What every tool does first: parse argv, answer -h, create the context, run
   glewInit (with glewExperimental from -experimental). Returns the context, or
   NULL with *exit_code set: 0 after -h, 1 or 2 after a printed error. */
glctx *tool_start(const char *tool, const char *summary, int argc, char **argv, tool_args *args,
                  int *exit_code);

#endif
