// The loader's C API, compiled as C11 in c_api_probe.c, and proof that the
// build used our generated header and our library, not the system's GLEW.
#include <gtest/gtest.h>

#include <string>

#include "c_api_probe.h"

TEST(CApi, GeneratedHeaderWinsOverTheSystemOne) { EXPECT_TRUE(probe_header_is_ours()); }

TEST(CApi, LinkedLibraryIsOurs) {
  std::string path = probe_library_path();
  EXPECT_EQ(path.rfind(GLEW_BUILD_LIB_DIR, 0), 0u) << "libGLEW came from " << path;
}

TEST(CApi, InitUnderOSMesaFromC) {
  probe_result r;
  ASSERT_EQ(probe_osmesa_init(&r), 0);
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.platform, 3);
  EXPECT_TRUE(r.has_gen_buffers);
  EXPECT_TRUE(r.version_2_0);
  EXPECT_TRUE(r.arb_vbo);
  EXPECT_TRUE(r.supported);
  EXPECT_GT(r.buffer, 0);
}
