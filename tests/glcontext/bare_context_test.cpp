// bare_context_test.cpp - glcontext's bare contexts (glcontext_bare.h), asked of GL itself
// on each platform: objects are shared within a share group and only there, creating a
// context leaves the current one current, the request reaches the context (version,
// profile, debug flag), and a GLX display's X errors never reach the process's handler.
// Each test runs with an Xvfb of its own ($DISPLAY).
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

// After gtest: Xlib defines None, a name gtest uses.
#include <GL/gl.h>
#include <GL/glext.h>
#include <X11/Xlib.h>

#include "glcontext.h"
#include "glcontext_bare.h"

namespace {

struct Gl {
    PFNGLGENBUFFERSPROC GenBuffers;
    PFNGLBINDBUFFERPROC BindBuffer;
    PFNGLISBUFFERPROC IsBuffer;
    void(APIENTRY *GetIntegerv)(GLenum, GLint *);  // GL 1.0: no PFN type in glext.h
};

template <typename F>
void load(glctx_bare_display *d, F &slot, const char *name) {
    slot = reinterpret_cast<F>(glctx_bare_proc_address(d, name));
    ASSERT_NE(slot, nullptr) << name;
}

class Bare : public ::testing::TestWithParam<glctx_platform> {
  protected:
    void SetUp() override {
        char why[256];
        // EGL as glremote opens it: a GPU where there is one, else the surfaceless platform.
        display_ = glctx_bare_open(GetParam(), GetParam() == GLCTX_PLATFORM_EGL ? "gpu" : nullptr, why, sizeof why);
        ASSERT_NE(display_, nullptr) << why;
        load(display_, gl_.GenBuffers, "glGenBuffers");
        load(display_, gl_.BindBuffer, "glBindBuffer");
        load(display_, gl_.IsBuffer, "glIsBuffer");
        load(display_, gl_.GetIntegerv, "glGetIntegerv");
    }
    void TearDown() override {
        if (!display_) return;
        glctx_bare_make_current(display_, nullptr);
        for (glctx_bare_context *c : made_) glctx_bare_destroy(display_, c);
        glctx_bare_close(display_);
    }
    glctx_bare_context *create(const context_request &request, glctx_bare_context *share = nullptr) {
        char why[256];
        glctx_bare_context *c = glctx_bare_create(display_, &request, share, why, sizeof why);
        EXPECT_NE(c, nullptr) << why;
        if (c) made_.push_back(c);
        return c;
    }
    GLuint new_buffer() {
        GLuint name = 0;
        gl_.GenBuffers(1, &name);
        gl_.BindBuffer(GL_ARRAY_BUFFER, name);  // a name becomes a buffer when first bound
        gl_.BindBuffer(GL_ARRAY_BUFFER, 0);
        return name;
    }

    glctx_bare_display *display_ = nullptr;
    Gl gl_{};
    std::vector<glctx_bare_context *> made_;
};

TEST_P(Bare, ObjectsAreSharedInTheShareGroupOnly) {
    const context_request legacy{};
    glctx_bare_context *first = create(legacy);
    glctx_bare_context *sharing = create(legacy, first);
    glctx_bare_context *alone = create(legacy);
    ASSERT_TRUE(first && sharing && alone);
    ASSERT_EQ(glctx_bare_make_current(display_, first), 0);
    const GLuint buffer = new_buffer();
    ASSERT_NE(buffer, 0u);
    ASSERT_EQ(glctx_bare_make_current(display_, sharing), 0);
    EXPECT_TRUE(gl_.IsBuffer(buffer)) << "a context of the same share group sees the buffer";
    ASSERT_EQ(glctx_bare_make_current(display_, alone), 0);
    EXPECT_FALSE(gl_.IsBuffer(buffer)) << "a context of another share group sees it";
}

TEST_P(Bare, CreatingAContextLeavesTheCurrentOneCurrent) {
    const context_request legacy{};
    glctx_bare_context *first = create(legacy);
    ASSERT_TRUE(first);
    ASSERT_EQ(glctx_bare_make_current(display_, first), 0);
    const GLuint buffer = new_buffer();
    ASSERT_TRUE(create(legacy));  // of another share group: current, it would not see the buffer
    EXPECT_TRUE(gl_.IsBuffer(buffer));
}

TEST_P(Bare, TheRequestReachesTheContext) {
    context_request core{};
    core.major = 3;
    core.minor = 3;
    core.profile = CONTEXT_PROFILE_CORE;
    core.debug = GetParam() != GLCTX_PLATFORM_OSMESA;  // OSMesa has no context flags
    glctx_bare_context *c = create(core);
    ASSERT_TRUE(c);
    ASSERT_EQ(glctx_bare_make_current(display_, c), 0);
    GLint major = 0, minor = 0, profile = 0, flags = 0;
    gl_.GetIntegerv(GL_MAJOR_VERSION, &major);
    gl_.GetIntegerv(GL_MINOR_VERSION, &minor);
    gl_.GetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
    gl_.GetIntegerv(GL_CONTEXT_FLAGS, &flags);
    EXPECT_GE(major * 10 + minor, 33);
    EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT) << "profile mask 0x" << std::hex << profile;
    if (core.debug) {
        EXPECT_TRUE(flags & GL_CONTEXT_FLAG_DEBUG_BIT) << "flags 0x" << std::hex << flags;
    }
}

TEST_P(Bare, ImpossibleRequestFailsWithASentence) {
    context_request impossible{};
    impossible.major = 9;
    impossible.minor = 9;
    impossible.profile = CONTEXT_PROFILE_CORE;
    char why[256] = "";
    EXPECT_EQ(glctx_bare_create(display_, &impossible, nullptr, why, sizeof why), nullptr);
    EXPECT_NE(std::string(why), "");
}

TEST_P(Bare, DescriptionNamesThePlatform) {
    const std::string description = glctx_bare_description(display_);
    switch (GetParam()) {
    case GLCTX_PLATFORM_EGL:
        EXPECT_TRUE(description == "EGL surfaceless" || description.rfind("EGL device ", 0) == 0) << description;
        break;
    case GLCTX_PLATFORM_GLX: EXPECT_EQ(description, std::string("GLX on ") + std::getenv("DISPLAY")); break;
    default: EXPECT_EQ(description, "OSMesa");
    }
}

INSTANTIATE_TEST_SUITE_P(Platforms, Bare,
                         ::testing::Values(GLCTX_PLATFORM_OSMESA, GLCTX_PLATFORM_EGL, GLCTX_PLATFORM_GLX),
                         [](const ::testing::TestParamInfo<glctx_platform> &info) {
                             return std::string(glctx_platform_name(info.param));
                         });

// X errors of glcontext's own connections, on GLX: the process's handler sees none of them
// (glcontext catches them on its connection instead of swapping the handler, which would
// also take another thread's).
int g_process_errors = 0;
int count_error(Display *, XErrorEvent *) {
    ++g_process_errors;
    return 0;
}

TEST(GlxErrors, NeverReachTheProcessHandler) {
    XErrorHandler previous = XSetErrorHandler(count_error);
    g_process_errors = 0;
    char why[256];
    glctx_bare_display *bare = glctx_bare_open(GLCTX_PLATFORM_GLX, nullptr, why, sizeof why);
    ASSERT_NE(bare, nullptr) << why;
    context_request impossible{};
    impossible.major = 9;
    impossible.minor = 9;
    impossible.profile = CONTEXT_PROFILE_CORE;
    EXPECT_EQ(glctx_bare_create(bare, &impossible, nullptr, why, sizeof why), nullptr);
    EXPECT_NE(std::string(why).find("X error"), std::string::npos) << why;
    glctx_bare_close(bare);

    glctx_options options;
    glctx_default_options(&options);
    options.platform = GLCTX_PLATFORM_GLX;
    options.major = 9;
    options.minor = 9;
    options.profile = GLCTX_PROFILE_CORE;
    EXPECT_EQ(glctx_create(&options, why, sizeof why), nullptr);
    EXPECT_NE(std::string(why).find("X error"), std::string::npos) << why;
    EXPECT_EQ(g_process_errors, 0);
    XSetErrorHandler(previous);
}

}  // namespace
