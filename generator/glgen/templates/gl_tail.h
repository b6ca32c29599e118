/* ------------------------------------------------------------------------ */

/* error codes, as in GLEW 2.2, plus the ones a multi-platform build needs */
#define GLEW_OK 0
#define GLEW_NO_ERROR 0
#define GLEW_ERROR_NO_GL_VERSION 1       /* missing GL version */
#define GLEW_ERROR_GL_VERSION_10_ONLY 2  /* need at least OpenGL 1.1 */
#define GLEW_ERROR_GLX_VERSION_11_ONLY 3 /* need at least GLX 1.2 */
#define GLEW_ERROR_NO_GLX_DISPLAY 4      /* need a GLX display for GLX support */
#define GLEW_ERROR_NO_CONTEXT 5          /* no current GLX, EGL or OSMesa context */
#define GLEW_ERROR_NO_EGL_DISPLAY 6      /* need an EGL display for EGL support */

/* string codes */
#define GLEW_VERSION 1
#define GLEW_VERSION_MAJOR 2
#define GLEW_VERSION_MINOR 3
#define GLEW_VERSION_MICRO 4

/* the platform of the context glewInit() found (an addition to GLEW 2.2) */
#define GLEW_PLATFORM_NONE 0
#define GLEW_PLATFORM_GLX 1
#define GLEW_PLATFORM_EGL 2
#define GLEW_PLATFORM_OSMESA 3

GLEWAPI GLenum GLEWAPIENTRY glewInit (void);
GLEWAPI GLenum GLEWAPIENTRY glewContextInit (void);
GLEWAPI GLboolean GLEWAPIENTRY glewIsSupported (const char *name);
#define glewIsExtensionSupported(x) glewIsSupported(x)

#ifndef GLEW_GET_VAR
#define GLEW_GET_VAR(x) (*(const GLboolean*)&x)
#endif
#ifndef GLEW_GET_FUN
#define GLEW_GET_FUN(x) x
#endif

GLEWAPI GLboolean glewExperimental;
GLEWAPI GLboolean GLEWAPIENTRY glewGetExtension (const char *name);
GLEWAPI const GLubyte * GLEWAPIENTRY glewGetErrorString (GLenum error);
GLEWAPI const GLubyte * GLEWAPIENTRY glewGetString (GLenum name);

/* additions to GLEW 2.2 */
GLEWAPI int GLEWAPIENTRY glewGetPlatform (void);
GLEWAPI void * GLEWAPIENTRY glewGetProcAddress (const char *name);

#ifdef __cplusplus
}
#endif

#endif /* __glew_h__ */
