// The attribute lists of common/glcontext/context_request.h against the token values the
// extension specifications give (GLX_ARB_create_context(_profile), EGL_KHR_create_context,
// EGL 1.5, OSMesa's header of Mesa 7.10 and later), written out here by hand rather than
// taken from the headers the code under test includes.
#include <gtest/gtest.h>

#include <vector>

#include "context_request.h"

namespace {

using List = std::vector<int>;

List glx(const context_request &r) {
    int out[CONTEXT_ATTRIBUTES_MAX];
    return List(out, out + context_request_glx_attributes(&r, out));
}

List egl(const context_request &r, bool khr) {
    int out[CONTEXT_ATTRIBUTES_MAX];
    return List(out, out + context_request_egl_attributes(&r, khr, out));
}

List osmesa(const context_request &r) {
    int out[CONTEXT_ATTRIBUTES_MAX];
    return List(out, out + context_request_osmesa_attributes(&r, 24, 8, out));
}

constexpr context_request kDefault{0, 0, CONTEXT_PROFILE_ANY, 0, 0};
constexpr context_request kCore45Debug{4, 5, CONTEXT_PROFILE_CORE, 1, 0};
constexpr context_request kCompat33Forward{3, 3, CONTEXT_PROFILE_COMPAT, 0, 1};

TEST(ContextRequest, DefaultIsThePlainCreateCall) {
    EXPECT_TRUE(context_request_is_default(&kDefault));
    EXPECT_FALSE(context_request_is_default(&kCore45Debug));
    const context_request debug_only{0, 0, CONTEXT_PROFILE_ANY, 1, 0};
    EXPECT_FALSE(context_request_is_default(&debug_only));
}

TEST(ContextRequest, Glx) {
    EXPECT_EQ(glx(kDefault), (List{0}));
    EXPECT_EQ(glx(kCore45Debug), (List{0x2091, 4, 0x2092, 5, 0x9126, 0x1, 0x2094, 0x1, 0}));
    EXPECT_EQ(glx(kCompat33Forward), (List{0x2091, 3, 0x2092, 3, 0x9126, 0x2, 0x2094, 0x2, 0}));
}

TEST(ContextRequest, EglWithKhrFlagsAndAsEgl15) {
    EXPECT_EQ(egl(kDefault, true), (List{0x3038}));
    EXPECT_EQ(egl(kCore45Debug, true), (List{0x3098, 4, 0x30FB, 5, 0x30FD, 0x1, 0x30FC, 0x1, 0x3038}));
    EXPECT_EQ(egl(kCore45Debug, false), (List{0x3098, 4, 0x30FB, 5, 0x30FD, 0x1, 0x31B0, 1, 0x3038}));
    EXPECT_EQ(egl(kCompat33Forward, false), (List{0x3098, 3, 0x30FB, 3, 0x30FD, 0x2, 0x31B1, 1, 0x3038}));
}

TEST(ContextRequest, OsmesaHasNoFlags) {
    const List format = {0x22, 0x1908, 0x30, 24, 0x31, 8};
    List want = format;
    want.insert(want.end(), {0x36, 4, 0x37, 5, 0x33, 0x34, 0});
    EXPECT_EQ(osmesa(kCore45Debug), want);
    want = format;
    want.push_back(0);
    EXPECT_EQ(osmesa(kDefault), want);
}

TEST(ContextRequest, EveryListFitsTheRoomGiven) {
    const context_request all{4, 6, CONTEXT_PROFILE_CORE, 1, 1};
    EXPECT_LE(glx(all).size(), std::size_t{CONTEXT_ATTRIBUTES_MAX});
    EXPECT_LE(egl(all, false).size(), std::size_t{CONTEXT_ATTRIBUTES_MAX});
    EXPECT_LE(osmesa(all).size(), std::size_t{CONTEXT_ATTRIBUTES_MAX});
}

TEST(ContextRequest, Describes) {
    char text[128];
    context_request_describe(&kCore45Debug, text, sizeof text);
    EXPECT_STREQ(text, "OpenGL 4.5 core profile (debug)");
    context_request_describe(&kDefault, text, sizeof text);
    EXPECT_STREQ(text, "the default OpenGL context");
}

}  // namespace
