/*
 * EGL extensions with the GLEW 2.2 API. EGL 1.0 to 1.5 are linked by the
 * application (libEGL); extensions are loaded by eglewInit(), which glewInit()
 * calls when the current context is an EGL one.
 */
#ifndef __eglew_h__
#define __eglew_h__
#define __EGLEW_H__

/* EGL/egl.h may come before or after this header; its blocks match ours. */
#ifndef __egl_h_
#define __egl_h_
#endif
#ifndef __eglext_h_
#define __eglext_h_
#endif

#include <GL/glew.h>

#ifndef EGL_CAST
#if defined(__cplusplus)
#define EGL_CAST(type, value) (static_cast<type>(value))
#else
#define EGL_CAST(type, value) ((type) (value))
#endif
#endif

#ifdef __cplusplus
extern "C" {
#endif
