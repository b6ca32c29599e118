#include "tool_args.h"

#include <GL/glew.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int fail(const char *tool, const char *option, const char *what) {
  fprintf(stderr, "%s: error: %s: %s\n", tool, option, what);
  return -1;
}

static int parse_int(const char *text, int *out) {
  char *end = NULL;
  long v = strtol(text, &end, 0);
  if (!*text || *end || v < 0 || v > 0x7fffffff)
    return -1;
  *out = (int)v;
  return 0;
}

int tool_args_parse(const char *tool, int argc, char **argv, tool_args *out) {
  memset(out, 0, sizeof *out);
  glctx_default_options(&out->context);
  for (int i = 1; i < argc; ++i) {
    const char *opt = argv[i];
    if (!strcmp(opt, "-h") || !strcmp(opt, "--help") || !strcmp(opt, "-help")) {
      out->help = 1;
      continue;
    }
    if (!strcmp(opt, "-experimental")) {
      out->experimental = 1;
      continue;
    }
    const char *value = i + 1 < argc ? argv[i + 1] : NULL;
    int known = !strcmp(opt, "-display") || !strcmp(opt, "-visual") || !strcmp(opt, "-version") ||
                !strcmp(opt, "-profile") || !strcmp(opt, "-flag") || !strcmp(opt, "-platform");
    if (!known)
      return fail(tool, opt, "unknown option (see -h)");
    if (!value)
      return fail(tool, opt, "needs a value");
    ++i;
    if (!strcmp(opt, "-display")) {
      out->context.display = value;
    } else if (!strcmp(opt, "-visual")) {
      if (parse_int(value, &out->context.visual))
        return fail(tool, opt, "expected a visual id such as 0x21");
    } else if (!strcmp(opt, "-version")) {
      int major = 0, minor = 0;
      char extra;
      if (sscanf(value, "%d.%d%c", &major, &minor, &extra) != 2 || major < 1 || minor < 0 || major > 9)
        return fail(tool, opt, "expected MAJOR.MINOR such as 3.3");
      out->context.major = major;
      out->context.minor = minor;
    } else if (!strcmp(opt, "-profile")) {
      if (!strcmp(value, "core"))
        out->context.profile = GLCTX_PROFILE_CORE;
      else if (!strcmp(value, "compatibility") || !strcmp(value, "compat"))
        out->context.profile = GLCTX_PROFILE_COMPAT;
      else
        return fail(tool, opt, "expected core or compatibility");
    } else if (!strcmp(opt, "-flag")) {
      if (!strcmp(value, "debug"))
        out->context.debug = 1;
      else if (!strcmp(value, "forward"))
        out->context.forward_compatible = 1;
      else
        return fail(tool, opt, "expected debug or forward");
    } else if (glctx_parse_platform(value, &out->context.platform)) {
      return fail(tool, opt, "expected glx, egl or osmesa");
    }
  }
  return 0;
}

void tool_args_usage(const char *tool, const char *summary) {
  printf("Usage: %s [options]\n%s\n\n"
         "Options:\n"
         "  -platform glx|egl|osmesa  context platform (default: GLX when a display is\n"
         "                            reachable, else EGL, else OSMesa)\n"
         "  -display NAME             X display (GLX) or EGL platform: surfaceless|device\n"
         "  -visual ID                GLX visual or FBConfig id to use\n"
         "  -version MAJOR.MINOR      OpenGL version to ask for\n"
         "  -profile core|compatibility\n"
         "  -flag debug|forward       context flag; repeatable\n"
         "  -experimental             set glewExperimental before glewInit\n"
         "  -h                        this help\n",
         tool, summary);
}

glctx *tool_create_context(const char *tool, const tool_args *args) {
  char err[256] = "";
  glctx *ctx = glctx_create(&args->context, err, sizeof err);
  if (!ctx)
    fprintf(stderr, "%s: error: %s context: %s\n", tool,
            glctx_platform_name(args->context.platform == GLCTX_PLATFORM_AUTO
                                    ? glctx_default_platform(args->context.display)
                                    : args->context.platform),
            err);
  return ctx;
}

glctx *tool_start(const char *tool, const char *summary, int argc, char **argv, tool_args *args,
                  int *exit_code) {
  *exit_code = 2;
  if (tool_args_parse(tool, argc, argv, args))
    return NULL;
  *exit_code = 0;
  if (args->help) {
    tool_args_usage(tool, summary);
    return NULL;
  }
  *exit_code = 1;
  glctx *ctx = tool_create_context(tool, args);
  if (!ctx)
    return NULL;
  glewExperimental = args->experimental ? GL_TRUE : GL_FALSE;
  GLenum status = glewInit();
  if (status != GLEW_OK) {
    fprintf(stderr, "%s: error: glewInit: %s\n", tool, glewGetErrorString(status));
    glctx_destroy(ctx);
    return NULL;
  }
  *exit_code = 0;
  return ctx;
}
