// How far from the origin Perlin noise survives GLSL's float: the demo's own noise() (read from
// shaders/procedural.frag, its main() replaced by one that writes (noise(p) + 1) / 2) drawn at
// p = 1.1 (2^k, 2^k) + 3.3 (s, t), z 0.3, over a 128 x 128 frame (39 pixels a lattice cell), for
// k = 0 .. 24, against the reference's noise in double at the same p. The argument is a float:
// its spacing ulp(2^k) = 2^(k-23) grows with k until it reaches a pixel's 2^-5 (k = 18, the
// pattern turns into blocks) and a cell (k = 23, the noise collapses). Before that, the cell
// offset f = p - floor(p) keeps only 23 - k bits, and the noise's slope (up to about 2 per unit)
// turns that into error. Prints one row per k; as a test it checks the two ends, whose outcome
// follows from float32's 24 bits: within one byte of the reference (framebuffer rounding 1/2 plus
// float error < 2^(k-24) * 2 * 127.5 bytes < 0.01 for k <= 10) up to 2^10, and visibly broken
// (more than 2 bytes off somewhere) at 2^22, where p moves in steps of 8 pixels.
// usage: noise_precision_tests [--table]   (GALLIUM_DRIVER picks the driver)
#define GL_GLEXT_PROTOTYPES
#include "backend.hpp"
#include "perlin.h"
#include "ref/procedural.hpp"

#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

constexpr int kSize = 128;
// Lattice cells across the frame: not a power of two, so that pixel centres, 3.3 (x + 1/2) / 128
// from the offset, are not dyadic and do not land on floats by luck.
constexpr double kCells = 3.3;
constexpr float kZ = 0.3f;

std::string read(const std::string &path) {
    std::ifstream in(path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

GLuint compile(GLenum type, const std::string &source) {
    const GLuint s = glCreateShader(type);
    const char *text = source.c_str();
    glShaderSource(s, 1, &text, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[4096];
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        ADD_FAILURE() << log;
    }
    return s;
}

struct Row {
    int k;
    double max_error = 0, mean_error = 0; // bytes
    long visible = 0;                     // pixels more than 2 bytes off
    double bound = 0;                     // the reference's 1e-5 latitude, largest (bytes)
};

class NoisePrecision : public ::testing::Test {
  protected:
    void SetUp() override {
        context_ = gt::make_egl_context(false);
        context_->resize(kSize, kSize);
        const char *env = std::getenv("GT_SHADER_DIR");
        const std::string dir = env && *env ? env : GT_SHADER_DIR;
        std::string frag = read(dir + "/procedural.frag");
        const size_t main_at = frag.find("void main()");
        ASSERT_NE(main_at, std::string::npos) << "procedural.frag has no main()";
        frag = frag.substr(0, main_at) +
               "uniform vec2 offset;\n"
               "void main() {\n"
               "    vec3 p = vec3(offset + gl_TexCoord[0].st * scale, z);\n"
               "    gl_FragColor = vec4(vec3(noise(p) * 0.5 + 0.5), 1.0);\n"
               "}\n";
        program_ = glCreateProgram();
        glAttachShader(program_, compile(GL_VERTEX_SHADER, read(dir + "/procedural.vert")));
        glAttachShader(program_, compile(GL_FRAGMENT_SHADER, frag));
        glLinkProgram(program_);
        GLint ok = 0;
        glGetProgramiv(program_, GL_LINK_STATUS, &ok);
        ASSERT_TRUE(ok);
        gt_perlin_lattice_make(&c_lattice_, 2002);
        std::memcpy(lattice_.permutation.data(), c_lattice_.permutation, 256);
        std::memcpy(lattice_.gradient.data(), c_lattice_.gradient, 256);
        unsigned char texels[256 * 4];
        gt_perlin_lattice_texels(&c_lattice_, texels);
        glGenTextures(1, &texture_);
        glBindTexture(GL_TEXTURE_1D, texture_);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA8, 256, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
        glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    Row measure(int k) {
        // 1.1 * 2^k: an offset with every mantissa bit in use, so pixel centres (dyadic: 4 (x +
        // 1/2) / 128) do not land on floats by luck as they would beside a power of two.
        const float offset = static_cast<float>(1.1 * std::ldexp(1.0, k));
        glViewport(0, 0, kSize, kSize);
        glUseProgram(program_);
        glUniform1i(glGetUniformLocation(program_, "lattice"), 0);
        glUniform1f(glGetUniformLocation(program_, "scale"), static_cast<float>(kCells));
        glUniform1f(glGetUniformLocation(program_, "z"), kZ);
        glUniform2f(glGetUniformLocation(program_, "offset"), offset, offset);
        glBegin(GL_QUADS);
        glTexCoord2f(0, 0), glVertex2f(-1, -1);
        glTexCoord2f(1, 0), glVertex2f(1, -1);
        glTexCoord2f(1, 1), glVertex2f(1, 1);
        glTexCoord2f(0, 1), glVertex2f(-1, 1);
        glEnd();
        glUseProgram(0);
        const gt::Image image = context_->read_pixels();
        Row row{k};
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                const double px = offset + (x + 0.5) / kSize * kCells;
                const double py = offset + (y + 0.5) / kSize * kCells;
                const double n = gt::ref::perlin_noise(lattice_, px, py, kZ);
                const double err = std::abs(image.pixel(x, y)[0] - (n * 0.5 + 0.5) * 255);
                row.mean_error += err / (kSize * kSize);
                row.visible += err > 2;
                row.max_error = std::max(row.max_error, err);
                if (x % 8 == 0 && y % 8 == 0) { // the latitude GLSL's 1e-5 rule allows (sampled)
                    const double e = 4 * gt::ref::kGlslRelative * (offset + kCells);
                    const double b =
                        gt::ref::perlin_noise(lattice_, {px, e}, {py, e}, gt::ref::exact(kZ),
                                              gt::ref::kGlslRelative)
                            .e *
                        0.5 * 255;
                    row.bound = std::max(row.bound, b);
                }
            }
        return row;
    }
    std::unique_ptr<gt::HeadlessContext> context_;
    GLuint program_ = 0, texture_ = 0;
    gt_perlin_lattice c_lattice_;
    gt::ref::PerlinLattice lattice_;
};

TEST_F(NoisePrecision, SurvivesNearTheOriginAndBreaksFarOut) {
    std::printf("%s: (noise + 1) / 2 at 1.1 (2^k, 2^k) + 3.3 (s, t), 128 x 128, against double\n",
                gt::gl_renderer().c_str());
    std::printf("   k  offset    float step/pixel  max err  mean err  pixels > 2  1e-5 bound\n");
    for (int k = 0; k <= 24; ++k) {
        const Row r = measure(k);
        const double step = std::ldexp(1.0, k - 23) / (kCells / kSize); // ulp(1.1 2^k) / pixel
        std::printf("  %2d  %-9.0f %12.4g  %8.2f  %8.3f  %10ld  %9.3g\n", k,
                    1.1 * std::ldexp(1.0, k), step, r.max_error, r.mean_error, r.visible, r.bound);
        if (k <= 10) {
            EXPECT_LE(r.max_error, 1.0) << "2^" << k;
        }
        if (k == 22) {
            EXPECT_GT(r.max_error, 2.0) << "2^22: p moves in steps of 8 pixels";
        }
    }
}

} // namespace
