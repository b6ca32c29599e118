/* The loader's generated data, as the hand-written runtime sees it. */
#ifndef GLEW_TABLES_H
#define GLEW_TABLES_H

#include <GL/glew.h>
#include <GL/glxew.h>
#include <GL/eglew.h>

enum glew_api { GLEW_API_GL = 0, GLEW_API_GLX = 1, GLEW_API_EGL = 2 };

/* One loaded entry point: its name and the exported pointer it fills. */
struct glew_command {
  unsigned name;            /* offset into glew_names */
  void **slot;
  unsigned char api;        /* enum glew_api */
  unsigned char compat_only; /* removed from the GL core profile */
};

/* A version or an extension, with the entry points its flag depends on. */
struct glew_unit {
  unsigned name;            /* offset into glew_names */
  GLboolean *flag;
  unsigned char api;
  unsigned char is_feature;
  unsigned char major, minor;
  unsigned char linked;     /* entry points linked by the application */
  unsigned char undeclared; /* needs types no header declares: never supported */
  unsigned first;           /* into glew_unit_commands */
  unsigned short nflag;     /* the first nflag commands decide the flag */
  unsigned short nall;      /* all commands the unit brings in */
};

extern const struct glew_command glew_commands[];
extern const unsigned glew_command_count;
extern const unsigned short glew_unit_commands[];
extern const struct glew_unit glew_units[];   /* sorted by name */
extern const unsigned glew_unit_count;
extern const char glew_names[];

#endif
