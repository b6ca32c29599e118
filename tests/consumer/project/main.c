#include <GL/glew.h>
#include <GL/osmesa.h>
#include <stdio.h>

#ifndef GLEW_PLATFORM_OSMESA
#error "found a GL/glew.h other than the installed one"
#endif

int main(void) {
  static unsigned char pixels[16 * 16 * 4];
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, NULL);
  if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, 16, 16)) {
    fprintf(stderr, "consumer: error: OSMesa: cannot create a context\n");
    return 1;
  }
  GLenum status = glewInit();
  if (status != GLEW_OK) {
    fprintf(stderr, "consumer: error: glewInit: %s\n", glewGetErrorString(status));
    return 1;
  }
  GLuint vao = 0;
  glGenVertexArrays(1, &vao);
  printf("consumer: GLEW %s, GL 3.3 %s, vertex array %u, error 0x%x\n", glewGetString(GLEW_VERSION),
         GLEW_VERSION_3_3 ? "yes" : "no", vao, glGetError());
  OSMesaDestroyContext(ctx);
  return GLEW_VERSION_3_3 && vao != 0 ? 0 : 1;
}
