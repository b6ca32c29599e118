/* ------------------------------------------------------------------------ */

GLEWAPI GLenum GLEWAPIENTRY eglewInit (EGLDisplay display);
GLEWAPI GLboolean GLEWAPIENTRY eglewIsSupported (const char *name);
GLEWAPI GLboolean GLEWAPIENTRY eglewGetExtension (const char *name);

#ifndef EGLEW_GET_VAR
#define EGLEW_GET_VAR(x) (*(const GLboolean*)&x)
#endif
#ifndef EGLEW_GET_FUN
#define EGLEW_GET_FUN(x) x
#endif

#ifdef __cplusplus
}
#endif

#endif /* __eglew_h__ */
