// The headless backends: both make a context on the driver GALLIUM_DRIVER names, and GLU's
// gluBuild2DMipmaps works under each (the linking trap in the top-level CMakeLists),
// producing the box filter (a + b + c + d + 2) / 4 that GLU documents for a 2x2 halving.
// Both draw into the same kind of framebuffer object and so rasterize byte for byte alike.
#include "backend.hpp"
#include "gt_demo.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glu.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>

namespace {

class Backend : public ::testing::TestWithParam<std::string> {
  protected:
    std::unique_ptr<gt::HeadlessContext> make(bool needs_depth = false) {
        auto ctx = GetParam() == "egl" ? gt::make_egl_context(needs_depth)
                                       : gt::make_osmesa_context(needs_depth);
        ctx->resize(8, 8);
        return ctx;
    }
};

GLint get_integer(GLenum name) {
    GLint v = 0;
    glGetIntegerv(name, &v);
    return v;
}

// The RGBA of pixel (x, y) as 0xRRGGBBAA.
unsigned rgba_at(const gt::Image &image, int x, int y) {
    const std::uint8_t *p = image.pixel(x, y);
    return unsigned(p[0]) << 24 | unsigned(p[1]) << 16 | unsigned(p[2]) << 8 | p[3];
}

TEST_P(Backend, RunsOnTheRequestedDriver) {
    auto ctx = make();
    EXPECT_STREQ(ctx->backend_name(), GetParam().c_str());
    const char *driver = std::getenv("GALLIUM_DRIVER");
    const std::string renderer = gt::gl_renderer();
    EXPECT_NE(renderer.find(driver ? driver : "llvmpipe"), std::string::npos) << renderer;
    EXPECT_NE(gt::gl_version().find("Compatibility Profile"), std::string::npos);
}

TEST_P(Backend, DrawsIntoItsFramebufferObject) {
    auto ctx = make();
    const unsigned fbo = ctx->framebuffer().name();
    EXPECT_NE(fbo, 0u);
    EXPECT_EQ(gt::target_framebuffer(), fbo);
    EXPECT_EQ(gt_target_framebuffer(), fbo);
    EXPECT_EQ(get_integer(GL_DRAW_FRAMEBUFFER_BINDING), static_cast<GLint>(fbo));
    EXPECT_EQ(get_integer(GL_READ_FRAMEBUFFER_BINDING), static_cast<GLint>(fbo));
}

// As a window's first binding does: a demo that never calls glViewport or glScissor sees the
// whole frame on both backends.
TEST_P(Backend, ViewportAndScissorBoxStartAsTheFrame) {
    auto ctx = make();
    GLint viewport[4] = {}, scissor[4] = {};
    glGetIntegerv(GL_VIEWPORT, viewport);
    glGetIntegerv(GL_SCISSOR_BOX, scissor);
    for (const GLint *box : {viewport, scissor}) {
        EXPECT_EQ(box[0], 0);
        EXPECT_EQ(box[1], 0);
        EXPECT_EQ(box[2], 8);
        EXPECT_EQ(box[3], 8);
    }
}

// A render-to-texture demo binds its own FBO, then binds back target_framebuffer(); the frame
// read back is ours even if the demo's FBO is still bound for reading.
TEST_P(Backend, ReadsBackItsOwnFrameWhateverIsBound) {
    auto ctx = make();
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    GLuint tex = 0, own = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glGenFramebuffers(1, &own);
    glBindFramebuffer(GL_FRAMEBUFFER, own);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
    ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER),
              static_cast<GLenum>(GL_FRAMEBUFFER_COMPLETE));
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, gt::target_framebuffer());
    const gt::Image frame = ctx->read_pixels();
    EXPECT_EQ(rgba_at(frame, 0, 0), 0x00ff00ffu);
    EXPECT_EQ(rgba_at(frame, 7, 7), 0x00ff00ffu);
    EXPECT_EQ(get_integer(GL_READ_FRAMEBUFFER_BINDING), static_cast<GLint>(own));
    glBindFramebuffer(GL_FRAMEBUFFER, gt::target_framebuffer());
    glDeleteFramebuffers(1, &own);
    glDeleteTextures(1, &tex);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_P(Backend, HasA24BitDepthBufferWhenAsked) {
    auto ctx = make(true);
    EXPECT_EQ(get_integer(GL_DEPTH_BITS), 24);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (const float z : {-0.5f, 0.5f}) { // near red first; the far green must not overwrite it
        glColor3f(z < 0 ? 1.0f : 0.0f, z < 0 ? 0.0f : 1.0f, 0.0f);
        glBegin(GL_QUADS);
        glVertex3f(-1, -1, z);
        glVertex3f(1, -1, z);
        glVertex3f(1, 1, z);
        glVertex3f(-1, 1, z);
        glEnd();
    }
    glDisable(GL_DEPTH_TEST);
    EXPECT_EQ(rgba_at(ctx->read_pixels(), 3, 3), 0xff0000ffu);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_P(Backend, HasNoDepthBufferUnlessAsked) {
    auto ctx = make(false);
    EXPECT_EQ(get_integer(GL_DEPTH_BITS), 0);
}

TEST_P(Backend, ResizeGivesAFrameOfTheNewSize) {
    auto ctx = make();
    ctx->resize(13, 5);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    const gt::Image frame = ctx->read_pixels();
    EXPECT_EQ(frame.width, 13);
    EXPECT_EQ(frame.height, 5);
    EXPECT_EQ(rgba_at(frame, 12, 4), 0x0000ffffu);
    EXPECT_EQ(gt::target_framebuffer(), ctx->framebuffer().name());
}

TEST_P(Backend, GluBuild2DMipmapsHalvesWithTheRoundedBoxFilter) {
    auto ctx = make();
    unsigned char rgb[4 * 4 * 3];
    for (int k = 0; k < 48; ++k)
        rgb[k] = static_cast<unsigned char>((k * 53 + 11) & 255);
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    ASSERT_EQ(gluBuild2DMipmaps(GL_TEXTURE_2D, 3, 4, 4, GL_RGB, GL_UNSIGNED_BYTE, rgb), 0);
    unsigned char level1[2 * 2 * 3] = {}, level2[3] = {};
    glGetTexImage(GL_TEXTURE_2D, 1, GL_RGB, GL_UNSIGNED_BYTE, level1);
    glGetTexImage(GL_TEXTURE_2D, 2, GL_RGB, GL_UNSIGNED_BYTE, level2);
    ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    auto at = [&](int i, int j, int c) { return rgb[(j * 4 + i) * 3 + c]; };
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i)
            for (int c = 0; c < 3; ++c) {
                const int sum = at(2 * i, 2 * j, c) + at(2 * i + 1, 2 * j, c) +
                                at(2 * i, 2 * j + 1, c) + at(2 * i + 1, 2 * j + 1, c);
                EXPECT_EQ(level1[(j * 2 + i) * 3 + c], (sum + 2) / 4) << i << "," << j << "," << c;
            }
    for (int c = 0; c < 3; ++c) {
        const int sum = level1[c] + level1[3 + c] + level1[6 + c] + level1[9 + c];
        EXPECT_EQ(level2[c], (sum + 2) / 4);
    }
    glDeleteTextures(1, &tex);
}

TEST_P(Backend, ChecksGlRendererAgainstTheDriver) {
    auto ctx = make();
    const char *driver = std::getenv("GALLIUM_DRIVER");
    const std::string asked = driver && *driver ? driver : "llvmpipe";
    EXPECT_NO_THROW(gt::check_renderer(asked, "EGL"));
    EXPECT_THROW(gt::check_renderer(asked == "llvmpipe" ? "softpipe" : "llvmpipe", "EGL"),
                 std::runtime_error);
}

// Before any context: OSMesa crashed (SIGSEGV) on a driver it cannot load.
TEST_P(Backend, RefusesAnUnknownGalliumDriverNamingTheVariable) {
    const char *saved = std::getenv("GALLIUM_DRIVER");
    const std::string restore = saved ? saved : "";
    setenv("GALLIUM_DRIVER", "nosuchdriver", 1);
    std::string message;
    try {
        make();
    } catch (const std::runtime_error &e) {
        message = e.what();
    }
    if (saved)
        setenv("GALLIUM_DRIVER", restore.c_str(), 1);
    else
        unsetenv("GALLIUM_DRIVER");
    EXPECT_EQ(message, "GALLIUM_DRIVER=nosuchdriver: this Mesa's software rasterizers are "
                       "llvmpipe and softpipe; unset GALLIUM_DRIVER or set it to one of them");
    auto ctx = make(); // and the next context is fine
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

INSTANTIATE_TEST_SUITE_P(Headless, Backend, ::testing::Values("egl", "osmesa"));

TEST(DriverChecks, GalliumDriverAcceptsTheSoftwareRasterizersAndUnset) {
    EXPECT_EQ(gt::gallium_driver_problem(nullptr), "");
    EXPECT_EQ(gt::gallium_driver_problem(""), ""); // Mesa reads empty as unset
    EXPECT_EQ(gt::gallium_driver_problem("llvmpipe"), "");
    EXPECT_EQ(gt::gallium_driver_problem("softpipe"), "");
}

TEST(DriverChecks, GalliumDriverRefusesEverythingElse) {
    // zink works only under EGL with LIBGL_ALWAYS_SOFTWARE=1 (on lavapipe) and crashes OSMesa;
    // the reference models llvmpipe and softpipe. Mesa compares names exactly.
    for (const char *v :
         {"nosuchdriver", "zink", "virpipe", "d3d12", "swr", "LLVMPIPE", " llvmpipe"}) {
        const std::string p = gt::gallium_driver_problem(v);
        EXPECT_EQ(p.rfind(std::string("GALLIUM_DRIVER=") + v + ": ", 0), 0u) << p;
        EXPECT_NE(p.find("unset GALLIUM_DRIVER or set it to one of them"), std::string::npos);
        EXPECT_EQ(p.find('\n'), std::string::npos);
    }
}

TEST(DriverChecks, RendererMustNameTheDriver) {
    EXPECT_EQ(gt::renderer_problem("llvmpipe", "llvmpipe (LLVM 15.0.6, 256 bits)", "EGL"), "");
    EXPECT_EQ(gt::renderer_problem("softpipe", "softpipe", "OSMesa"), "");
    // A GPU's render node under surfaceless EGL, zink on lavapipe, a longer name.
    const std::string gpu = gt::renderer_problem("llvmpipe", "AMD Radeon RX 6600 (navi23)", "EGL");
    EXPECT_NE(gpu.find("'AMD Radeon RX 6600 (navi23)', not on llvmpipe"), std::string::npos);
    EXPECT_NE(gpu.find("LIBGL_ALWAYS_SOFTWARE=1"), std::string::npos) << gpu;
    EXPECT_NE(gt::renderer_problem("llvmpipe", "zink (llvmpipe (LLVM 15.0.6))", "EGL"), "");
    EXPECT_NE(gt::renderer_problem("softpipe", "softpipe2", "OSMesa"), "");
    EXPECT_EQ(gt::renderer_problem("softpipe", "llvmpipe", "OSMesa").find("LIBGL_ALWAYS_SOFTWARE"),
              std::string::npos); // OSMesa has no GPU path to leave
}

// A receding checkerboard (glFrustum, gluBuild2DMipmaps): lines of pixel centres lie exactly
// on texel edges (s = 1 and s = 7 run through the vanishing point at slopes of 1/3), where the
// float rounding of the interpolated coordinates decides the NEAREST texel. Any framebuffer
// choice is conforming there; the backends must still make the same one.
struct PerspectiveCase {
    GLint min_filter, mag_filter;
    int width, height;
};

gt::Image render_perspective(gt::HeadlessContext &ctx, const PerspectiveCase &c) {
    ctx.resize(c.width, c.height);
    unsigned char checks[64 * 64 * 3];
    for (int j = 0; j < 64; ++j)
        for (int i = 0; i < 64; ++i)
            for (int k = 0; k < 3; ++k)
                checks[(j * 64 + i) * 3 + k] = ((i / 8 + j / 8) & 1) ? 255 : 0;
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 64, 64, GL_RGB, GL_UNSIGNED_BYTE, checks);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, c.min_filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, c.mag_filter);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glViewport(0, 0, c.width, c.height);
    glClearColor(0.2f, 0.3f, 0.4f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 100);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS); // the floor y = -1, from the near plane to z = -60
    glTexCoord2f(0, 0);
    glVertex3f(-4, -1, -1);
    glTexCoord2f(8, 0);
    glVertex3f(4, -1, -1);
    glTexCoord2f(8, 40);
    glVertex3f(4, -1, -60);
    glTexCoord2f(0, 40);
    glVertex3f(-4, -1, -60);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glDeleteTextures(1, &tex);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    return ctx.read_pixels();
}

std::string filter_name(GLint filter) {
    switch (filter) {
    case GL_NEAREST:
        return "NEAREST";
    case GL_LINEAR:
        return "LINEAR";
    case GL_NEAREST_MIPMAP_NEAREST:
        return "NEAREST_MIPMAP_NEAREST";
    case GL_LINEAR_MIPMAP_NEAREST:
        return "LINEAR_MIPMAP_NEAREST";
    case GL_NEAREST_MIPMAP_LINEAR:
        return "NEAREST_MIPMAP_LINEAR";
    default:
        return "LINEAR_MIPMAP_LINEAR";
    }
}

class BackendsAgree : public ::testing::TestWithParam<PerspectiveCase> {};

TEST_P(BackendsAgree, PerspectiveMipmappedCheckerboardByteForByte) {
    const PerspectiveCase &c = GetParam();
    gt::Image egl, osmesa;
    {
        auto ctx = gt::make_egl_context(false);
        egl = render_perspective(*ctx, c);
    }
    {
        auto ctx = gt::make_osmesa_context(false);
        osmesa = render_perspective(*ctx, c);
    }
    ASSERT_EQ(egl.rgba.size(), osmesa.rgba.size());
    int differ = 0, worst = 0, first_x = -1, first_y = -1;
    for (int y = 0; y < c.height; ++y)
        for (int x = 0; x < c.width; ++x) {
            int d = 0;
            for (int k = 0; k < 4; ++k)
                d = std::max(d, std::abs(egl.pixel(x, y)[k] - osmesa.pixel(x, y)[k]));
            if (d && differ++ == 0) first_x = x, first_y = y;
            worst = std::max(worst, d);
        }
    const char *driver = std::getenv("GALLIUM_DRIVER");
    EXPECT_EQ(differ, 0) << differ << " pixels differ between EGL and OSMesa on "
                         << (driver ? driver : "llvmpipe") << " (max " << worst << ", first at "
                         << first_x << "," << first_y << ")";
}

INSTANTIATE_TEST_SUITE_P(
    Filters, BackendsAgree,
    ::testing::Values(PerspectiveCase{GL_NEAREST, GL_NEAREST, 256, 256},
                      PerspectiveCase{GL_NEAREST, GL_LINEAR, 256, 256},
                      PerspectiveCase{GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST, 256, 256},
                      PerspectiveCase{GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 256, 256},
                      PerspectiveCase{GL_NEAREST_MIPMAP_LINEAR, GL_NEAREST, 251, 193}),
    [](const ::testing::TestParamInfo<PerspectiveCase> &p) {
        return filter_name(p.param.min_filter) + "_" + filter_name(p.param.mag_filter) + "_" +
               std::to_string(p.param.width) + "x" + std::to_string(p.param.height);
    });

// The window path renders into an OffscreenFramebuffer and blits it to the window: the copy
// must be exact even with a demo's scissor test on, and leave the bindings as they were.
TEST(OffscreenFramebuffer, BlitCopiesPixelForPixelAndRestoresState) {
    auto ctx = gt::make_egl_context(false);
    const gt::Image scene = render_perspective(*ctx, {GL_NEAREST, GL_LINEAR, 96, 64});
    gt::OffscreenFramebuffer window(false); // stands in for the window's framebuffer
    window.resize(96, 64);
    ctx->framebuffer().bind();
    glEnable(GL_SCISSOR_TEST);
    glScissor(10, 10, 4, 4);
    ctx->framebuffer().blit_to(window.name(), 0, 0, 96, 64);
    EXPECT_EQ(get_integer(GL_DRAW_FRAMEBUFFER_BINDING),
              static_cast<GLint>(ctx->framebuffer().name()));
    EXPECT_EQ(get_integer(GL_READ_FRAMEBUFFER_BINDING),
              static_cast<GLint>(ctx->framebuffer().name()));
    EXPECT_TRUE(glIsEnabled(GL_SCISSOR_TEST));
    glDisable(GL_SCISSOR_TEST);
    const gt::Image copy = window.read_pixels();
    EXPECT_TRUE(copy.rgba == scene.rgba);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

} // namespace
