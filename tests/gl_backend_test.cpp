// The headless backends: both make a context on the driver GALLIUM_DRIVER names, and GLU's
// gluBuild2DMipmaps works under each (the linking trap of DESIGN.md), producing the box
// filter (a + b + c + d + 2) / 4 that GLU documents for a 2x2 halving.
#include "backend.hpp"

#include <GL/gl.h>
#include <GL/glu.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace {

class Backend : public ::testing::TestWithParam<std::string> {
  protected:
    std::unique_ptr<gt::HeadlessContext> make() {
        auto ctx =
            GetParam() == "egl" ? gt::make_egl_context(false) : gt::make_osmesa_context(false);
        ctx->resize(8, 8);
        return ctx;
    }
};

TEST_P(Backend, RunsOnTheRequestedDriver) {
    auto ctx = make();
    EXPECT_STREQ(ctx->backend_name(), GetParam().c_str());
    const char *driver = std::getenv("GALLIUM_DRIVER");
    const std::string renderer = gt::gl_renderer();
    EXPECT_NE(renderer.find(driver ? driver : "llvmpipe"), std::string::npos) << renderer;
    EXPECT_NE(gt::gl_version().find("Compatibility Profile"), std::string::npos);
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

INSTANTIATE_TEST_SUITE_P(Headless, Backend, ::testing::Values("egl", "osmesa"));

} // namespace
