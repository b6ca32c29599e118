// The loader against real contexts: GLX (Xvfb), EGL (Mesa surfaceless) and
// OSMesa, each with a compatibility and a core 3.3 context. Every flag is
// compared with what the driver reports and what its getter resolves, asked
// independently of the loader.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <set>
#include <string>
#include <tuple>
#include <vector>

extern "C" {
#include "glew_internal.h"
#include "glcontext.h"
}

namespace {

struct ContextCase {
  glctx_platform platform;
  glctx_profile profile;
  int major, minor;
};

std::string CaseName(const testing::TestParamInfo<ContextCase> &info) {
  std::string name = glctx_platform_name(info.param.platform);
  name += info.param.profile == GLCTX_PROFILE_CORE ? "_core" : "_compat";
  name += std::to_string(info.param.major) + std::to_string(info.param.minor);
  return name;
}

class LoaderContext : public testing::TestWithParam<ContextCase> {
protected:
  void SetUp() override {
    const ContextCase &c = GetParam();
    if (c.platform == GLCTX_PLATFORM_GLX && !std::getenv("DISPLAY"))
      GTEST_SKIP() << "no X display (the ctest run starts Xvfb)";
    glctx_options o;
    glctx_default_options(&o);
    o.platform = c.platform;
    o.profile = c.profile;
    o.major = c.major;
    o.minor = c.minor;
    char err[256] = "";
    ctx_ = glctx_create(&o, err, sizeof err);
    ASSERT_NE(ctx_, nullptr) << err;
    glewExperimental = GL_FALSE;
  }
  void TearDown() override {
    if (ctx_)
      glctx_destroy(ctx_);
  }

  void *Proc(const char *name) const { return glctx_get_proc_address(ctx_, name); }

  GLenum DriverError() const {
    auto get_error = reinterpret_cast<GLenum (*)()>(Proc("glGetError"));
    return get_error();
  }

  std::pair<int, int> DriverVersion() const {
    auto get_string = reinterpret_cast<const GLubyte *(*)(GLenum)>(Proc("glGetString"));
    int major = 0, minor = 0;
    sscanf(reinterpret_cast<const char *>(get_string(GL_VERSION)), "%d.%d", &major, &minor);
    return {major, minor};
  }

  std::set<std::string> DriverExtensions() const {
    auto get_integerv = reinterpret_cast<void (*)(GLenum, GLint *)>(Proc("glGetIntegerv"));
    auto get_stringi = reinterpret_cast<const GLubyte *(*)(GLenum, GLuint)>(Proc("glGetStringi"));
    GLint n = 0;
    get_integerv(GL_NUM_EXTENSIONS, &n);
    std::set<std::string> out;
    for (GLint i = 0; i < n; ++i)
      out.insert(reinterpret_cast<const char *>(get_stringi(GL_EXTENSIONS, static_cast<GLuint>(i))));
    return out;
  }

  bool IsCore() const {
    auto get_integerv = reinterpret_cast<void (*)(GLenum, GLint *)>(Proc("glGetIntegerv"));
    GLint mask = 0;
    get_integerv(GL_CONTEXT_PROFILE_MASK, &mask);
    return (mask & GL_CONTEXT_CORE_PROFILE_BIT) != 0;
  }

  // "Driver reports it, and all its entry points resolve", asked of the getter.
  bool Expected(const glew_unit &u, const std::set<std::string> &reported) const {
    auto [major, minor] = DriverVersion();
    bool on = u.is_feature ? (major > u.major || (major == u.major && minor >= u.minor))
                           : reported.count(glew_unit_name(&u)) > 0;
    if (!on || u.undeclared)
      return false;
    for (unsigned j = 0; j < u.nflag; ++j) {
      const glew_command &c = glew_commands[glew_unit_commands[u.first + j]];
      if (IsCore() && c.compat_only)
        continue;
      if (!Proc(glew_names + c.name))
        return false;
    }
    return true;
  }

  glctx *ctx_ = nullptr;
};

TEST_P(LoaderContext, InitSucceedsAndLeavesNoError) {
  EXPECT_EQ(glewInit(), GLEW_OK);
  EXPECT_EQ(DriverError(), static_cast<GLenum>(GL_NO_ERROR));
  int expected = GetParam().platform == GLCTX_PLATFORM_GLX   ? GLEW_PLATFORM_GLX
                 : GetParam().platform == GLCTX_PLATFORM_EGL ? GLEW_PLATFORM_EGL
                                                             : GLEW_PLATFORM_OSMESA;
  EXPECT_EQ(glewGetPlatform(), expected);
  EXPECT_EQ(IsCore(), GetParam().profile == GLCTX_PROFILE_CORE);
}

TEST_P(LoaderContext, VersionFlagsFollowTheDriver) {
  ASSERT_EQ(glewInit(), GLEW_OK);
  auto [major, minor] = DriverVersion();
  if (major == 4 && minor == 5) { // Mesa 22's llvmpipe
    EXPECT_TRUE(GLEW_VERSION_4_5);
    EXPECT_FALSE(GLEW_VERSION_4_6);
  }
  EXPECT_TRUE(GLEW_VERSION_3_3);
  EXPECT_TRUE(GLEW_VERSION_1_1);
}

TEST_P(LoaderContext, EveryFlagIsReportedAndResolved) {
  ASSERT_EQ(glewInit(), GLEW_OK);
  const auto reported = DriverExtensions();
  int on = 0;
  for (unsigned i = 0; i < glew_unit_count; ++i) {
    const glew_unit &u = glew_units[i];
    if (u.api != GLEW_API_GL)
      continue;
    EXPECT_EQ(*u.flag != 0, Expected(u, reported)) << glew_unit_name(&u);
    on += *u.flag != 0;
  }
  EXPECT_GT(on, 100) << "a Mesa context supports well over 100 extensions";
}

TEST_P(LoaderContext, ExperimentalNeverAddsUnreportedExtensions) {
  glewExperimental = GL_TRUE;
  ASSERT_EQ(glewInit(), GLEW_OK);
  const auto reported = DriverExtensions();
  int loaded_unreported = 0;
  for (unsigned i = 0; i < glew_unit_count; ++i) {
    const glew_unit &u = glew_units[i];
    if (u.api != GLEW_API_GL || u.is_feature)
      continue;
    if (!reported.count(glew_unit_name(&u))) {
      EXPECT_FALSE(*u.flag) << glew_unit_name(&u);
      for (unsigned j = 0; j < u.nall; ++j)
        loaded_unreported += *glew_commands[glew_unit_commands[u.first + j]].slot != nullptr;
    }
  }
  // Experimental still loads the entry points themselves, as with GLEW.
  EXPECT_GT(loaded_unreported, 0);
  EXPECT_EQ(DriverError(), static_cast<GLenum>(GL_NO_ERROR));
}

// glewIsSupported follows the flags; glewGetExtension, as in GLEW, the
// driver's extension string alone.
TEST_P(LoaderContext, QueriesAgreeWithFlagsAndTheString) {
  ASSERT_EQ(glewInit(), GLEW_OK);
  const auto reported = DriverExtensions();
  for (unsigned i = 0; i < glew_unit_count; ++i) {
    const glew_unit &u = glew_units[i];
    const char *name = glew_unit_name(&u);
    EXPECT_EQ(glewIsSupported(name), *u.flag) << name;
    if (u.api == GLEW_API_GL) {
      bool in_string = !u.is_feature && reported.count(name) > 0;
      EXPECT_EQ(glewGetExtension(name) != 0, in_string) << name;
    }
    if (u.is_feature) {
      EXPECT_FALSE(u.api == GLEW_API_GLX   ? glxewGetExtension(name)
                   : u.api == GLEW_API_EGL ? eglewGetExtension(name)
                                           : glewGetExtension(name))
          << name;
    }
  }
  EXPECT_TRUE(glewIsSupported("GL_VERSION_1_2  GL_VERSION_2_0"));
  EXPECT_FALSE(glewIsSupported("GL_VERSION_2_0 GL_NO_such_extension"));
  EXPECT_FALSE(glewGetExtension("GL_NO_such_extension"));
  EXPECT_FALSE(glewGetExtension(nullptr));
}

TEST_P(LoaderContext, WindowSystemExtensionsOfThePlatform) {
  ASSERT_EQ(glewInit(), GLEW_OK);
  if (GetParam().platform == GLCTX_PLATFORM_GLX) {
    EXPECT_TRUE(GLXEW_VERSION_1_3);
    EXPECT_TRUE(GLXEW_ARB_create_context);
    EXPECT_NE(glXCreateContextAttribsARB, nullptr);
  }
  if (GetParam().platform == GLCTX_PLATFORM_EGL) {
    EXPECT_TRUE(EGLEW_VERSION_1_5);
    EXPECT_TRUE(EGLEW_MESA_platform_surfaceless);
    EXPECT_TRUE(EGLEW_KHR_surfaceless_context || EGLEW_KHR_create_context);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Contexts, LoaderContext,
    testing::Values(ContextCase{GLCTX_PLATFORM_OSMESA, GLCTX_PROFILE_COMPAT, 0, 0},
                    ContextCase{GLCTX_PLATFORM_OSMESA, GLCTX_PROFILE_CORE, 3, 3},
                    ContextCase{GLCTX_PLATFORM_EGL, GLCTX_PROFILE_COMPAT, 0, 0},
                    ContextCase{GLCTX_PLATFORM_EGL, GLCTX_PROFILE_CORE, 3, 3},
                    ContextCase{GLCTX_PLATFORM_GLX, GLCTX_PROFILE_COMPAT, 0, 0},
                    ContextCase{GLCTX_PLATFORM_GLX, GLCTX_PROFILE_CORE, 3, 3}),
    CaseName);

TEST(LoaderWithoutContext, InitReportsNoContext) {
  EXPECT_EQ(glewInit(), static_cast<GLenum>(GLEW_ERROR_NO_CONTEXT));
  EXPECT_STRNE(reinterpret_cast<const char *>(glewGetErrorString(GLEW_ERROR_NO_CONTEXT)),
               "Unknown error");
}

TEST(LoaderWithoutContext, EveryErrorCodeHasAMessage) {
  for (GLenum code = GLEW_OK; code <= GLEW_ERROR_NO_EGL_DISPLAY; ++code)
    EXPECT_STRNE(reinterpret_cast<const char *>(glewGetErrorString(code)), "Unknown error") << code;
  EXPECT_STREQ(reinterpret_cast<const char *>(glewGetErrorString(99)), "Unknown error");
  EXPECT_STREQ(reinterpret_cast<const char *>(glewGetString(GLEW_VERSION)), "2.2.0");
}

} // namespace
