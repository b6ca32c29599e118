/*
 * GLX extensions with the GLEW 2.2 API. GLX 1.0 to 1.2 are linked by the
 * application (libGL); later versions and extensions are loaded by glxewInit(),
 * which glewInit() calls when the current context is a GLX one.
 */
#ifndef __glxew_h__
#define __glxew_h__
#define __GLXEW_H__

#ifndef GLX_H
#define GLX_H
#endif
#ifndef __glx_h__
#define __glx_h__
#endif
#ifndef __glxext_h_
#define __glxext_h_
#endif

#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/Xmd.h>
#include <GL/glew.h>

#ifdef __cplusplus
extern "C" {
#endif
