/*
 * The OpenGL extension loader with the GLEW 2.2 API. One build serves GLX,
 * EGL and OSMesa contexts; the context is found at run time by glewInit().
 */
#ifndef __glew_h__
#define __glew_h__
#define __GLEW_H__

/*
 * GL/gl.h and GL/glext.h may come before this header (GL/osmesa.h includes
 * them): their definitions match ours, and the enum blocks below are
 * guarded like glext.h's. Coming after it, they are skipped.
 */
#ifndef __gl_h_
#define __gl_h_
#endif
#ifndef __GL_H__
#define __GL_H__
#endif
#ifndef _GL_H
#define _GL_H
#endif
#ifndef __gltypes_h_
#define __gltypes_h_
#endif
#ifndef __glext_h_
#define __glext_h_
#endif
#ifndef __GLEXT_H_
#define __GLEXT_H_
#endif
#ifndef __gl_glext_h_
#define __gl_glext_h_
#endif
#ifndef __glcorearb_h_
#define __glcorearb_h_
#endif
#ifndef __gl_glcorearb_h_
#define __gl_glcorearb_h_
#endif

#include <stddef.h>

#ifndef APIENTRY
#define APIENTRY
#endif
#ifndef APIENTRYP
#define APIENTRYP APIENTRY *
#endif
#ifndef GLAPIENTRY
#define GLAPIENTRY APIENTRY
#endif
/* GLAPI stays defined after this header: GL/osmesa.h and GL/glx.h need it. */
#ifndef GLAPI
#define GLAPI extern
#endif

#ifndef GLEWAPIENTRY
#define GLEWAPIENTRY
#endif
#ifndef GLEWAPI
#  if defined(GLEW_STATIC)
#    define GLEWAPI extern
#  else
#    define GLEWAPI extern __attribute__ ((visibility("default")))
#  endif
#endif
#define GLEW_VAR_EXPORT GLEWAPI
#define GLEW_FUN_EXPORT GLEWAPI

#ifdef __cplusplus
extern "C" {
#endif
