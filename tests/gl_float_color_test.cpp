// Float colours becoming bytes, on the driver GALLIUM_DRIVER names: glClearColor, glColor4f on
// untextured quads (as gt_expect_color describes them, and as a scene), GL_TEXTURE_ENV_COLOR
// under GL_BLEND (a scene) and GL_TEXTURE_BORDER_COLOR under GL_NEAREST (gt_expect_texture_2d),
// each over a sweep of values: every k/255, every tie (k + 1/2)/255 and its float neighbours,
// and 0.3, whose 255 * 0.3f = 76.500003 both drivers write as 76. Every render must lie inside
// the reference's bounds, and a reference one step (1/255) off must reject it wherever the step
// moves the correctly rounded byte (precision.hpp, float_color_latitude).
#include "backend.hpp"
#include "gl_state.hpp"
#include "ref/c_api.hpp"
#include "ref/gl_tokens.hpp"
#include "ref/scene.hpp"
#include "verify.hpp"

#include <GL/gl.h>
#include <GL/glext.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace {

using gt::ref::Color;

// Every k/255 and (k + 1/4)/255 (no tie near: a step of 1/255 must be seen), every tie
// (k + 1/2)/255 with its 4 float neighbours either side, and 0.3; with grid, also every
// multiple of 1e-5 in [0, 1].
struct Sweep {
    std::vector<float> values;
    std::vector<bool> clear_of_ties; // a reference 1/255 off must reject this value's byte
};

Sweep sweep(bool grid) {
    Sweep s;
    auto add = [&](float v, bool clear) {
        s.values.push_back(v);
        s.clear_of_ties.push_back(clear);
    };
    // Groups of four (one RGBA value each) hold only values clear of ties, or only ties.
    for (int k = 0; k <= 255; ++k) {
        add(static_cast<float>(k / 255.0), true);
        add(static_cast<float>((k + 0.25) / 255.0), true);
    }
    for (int k = 0; k < 255; ++k) {
        float lo = static_cast<float>((k + 0.5) / 255.0), hi = lo;
        add(lo, false);
        for (int n = 0; n < 4; ++n) {
            lo = std::nextafter(lo, 0.0f);
            hi = std::nextafter(hi, 2.0f);
            add(lo, false);
            add(hi, false);
        }
    }
    add(0.3f, false);
    while (s.values.size() % 4)
        add(0.3f, false);
    if (grid) {
        for (int i = 0; i <= 100000; ++i) {
            const float v = static_cast<float>(i * 1e-5);
            const double f = v * 255.0 - std::floor(v * 255.0);
            add(v, std::abs(f - 0.5) > 1e-3); // a step is seen unless 255 v is near a tie
        }
        while (s.values.size() % 4)
            add(0.0f, true);
    }
    return s;
}

gt_expect make_expect(int w, int h) {
    const std::string r = gt::gl_renderer();
    return gt_expect{gt::ref::Expectation(w, h), {},
                     r.find("softpipe") != std::string::npos ? "softpipe" : "llvmpipe"};
}

// The values c[0 .. n) shifted by step / 255, clamped to [0, 1]; false if any was clamped.
bool shifted(const float *c, int n, double step, float *out) {
    bool whole = true;
    for (int k = 0; k < n; ++k) {
        const double v = c[k] + step / 255.0;
        whole = whole && v >= 0.0 && v <= 1.0;
        out[k] = static_cast<float>(std::clamp(v, 0.0, 1.0));
    }
    return whole;
}

// What a sweep found: values whose render fell outside the bounds, and shifted references
// that accepted a render they should not have.
struct Tally {
    long groups = 0, outside = 0, shifted_accepted = 0, shifted_checked = 0;
    std::string first_outside, first_accepted;
    void report(const char *path) const {
        std::printf("%-36s %ld of %ld colours outside, %ld of %ld one-step-off references "
                    "accepted\n",
                    path, outside, groups, shifted_accepted, shifted_checked);
    }
};

constexpr int kSize = 64; // glColor and border sweeps: one value group per pixel

// A pixel quad in window coordinates (gl_window_coordinates).
void pixel_quad(int x, int y, int w = 1, int h = 1) {
    glVertex2i(x, y);
    glVertex2i(x + w, y);
    glVertex2i(x + w, y + h);
    glVertex2i(x, y + h);
}

// Verifies groups [first, first + n) of the sweep, one per pixel of image, against a
// reference that describe(expect, pixel, colour) builds, then against references one step
// off for the groups whose every value is clear of ties.
template <class Describe>
void check_pixels(const Sweep &s, size_t first, size_t n, const gt::Image &image, int w, int h,
                  Describe describe, Tally &t) {
    gt_expect e = make_expect(w, h);
    for (size_t i = 0; i < n; ++i)
        describe(&e, static_cast<int>(i) % w, static_cast<int>(i) / w, &s.values[4 * (first + i)]);
    for (size_t i = n; i < static_cast<size_t>(w) * h; ++i) { // unused pixels: cleared to 0
        const float zero[4] = {0, 0, 0, 0};
        gt_expect_color(&e, static_cast<int>(i) % w, static_cast<int>(i) / w, zero);
    }
    ASSERT_EQ(e.error, "");
    const gt::Verdict v = gt::verify(e.impl, image);
    t.groups += static_cast<long>(n);
    t.outside += v.outside;
    if (!v.pass() && t.first_outside.empty()) t.first_outside = v.reason();
    for (double step : {-1.0, 1.0}) {
        for (size_t i = 0; i < n; ++i) {
            const size_t g = first + i;
            bool clear = true;
            for (int c = 0; c < 4; ++c)
                clear = clear && s.clear_of_ties[4 * g + c];
            if (!clear) continue;
            float moved[4];
            if (!shifted(&s.values[4 * g], 4, step, moved)) continue; // clamped at 0 or 1
            gt_expect one = make_expect(1, 1);
            describe(&one, 0, 0, moved);
            gt::Image px(1, 1);
            std::copy(image.pixel(static_cast<int>(i) % w, static_cast<int>(i) / w),
                      image.pixel(static_cast<int>(i) % w, static_cast<int>(i) / w) + 4,
                      px.pixel(0, 0));
            ++t.shifted_checked;
            if (gt::verify(one.impl, px).pass()) {
                ++t.shifted_accepted;
                if (t.first_accepted.empty())
                    t.first_accepted = "value " + std::to_string(s.values[4 * g]) + " shifted by " +
                                       std::to_string(step) + "/255";
            }
        }
    }
}

void expect_clean(const Tally &t, const char *path) {
    t.report(path);
    EXPECT_EQ(t.outside, 0) << path << ": " << t.first_outside;
    EXPECT_GT(t.shifted_checked, 0) << path;
    EXPECT_EQ(t.shifted_accepted, 0) << path << ": " << t.first_accepted;
}

class GlFloatColor : public ::testing::Test {
  protected:
    void SetUp() override {
        ctx_ = gt::make_egl_context(false);
        std::printf("%s\n", gt::gl_renderer().c_str());
    }
    std::unique_ptr<gt::HeadlessContext> ctx_;
    Sweep sweep_ = sweep(false);
    Sweep grid_ = sweep(true);
};

TEST_F(GlFloatColor, ClearColorThreeTenths) {
    constexpr int w = 16, h = 8;
    ctx_->resize(w, h);
    glClearColor(0.3f, 0.3f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    const gt::Image image = ctx_->read_pixels();
    EXPECT_EQ(image.pixel(3, 4)[0], 76) << "255 * 0.3f = 76.500003: both drivers write 76";
    const float sky[4] = {0.3f, 0.3f, 0.3f, 1.0f};
    gt_expect e = make_expect(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            gt_expect_color(&e, x, y, sky);
    const gt::Verdict v = gt::verify(e.impl, image);
    EXPECT_TRUE(v.pass()) << v.reason();
    // One step up: 77.500003 may be 77 or 78, never 76.
    const float above[4] = {0.3f + 1 / 255.0f, 0.3f + 1 / 255.0f, 0.3f + 1 / 255.0f, 1.0f};
    gt_expect f = make_expect(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            gt_expect_color_from(&f, x, y, above, "clear colour");
    const gt::Verdict off = gt::verify(f.impl, image);
    EXPECT_EQ(off.outside, w * h);
    // The message names the colour the reference expected there.
    EXPECT_NE(off.reason().find(": 76 not in [77, 78] (by 1); value from: clear colour "
                                "(0.303922, 0.303922, 0.303922, 1)"),
              std::string::npos)
        << off.reason();
}

TEST_F(GlFloatColor, ClearColorSweep) {
    constexpr int w = 4, h = 4;
    ctx_->resize(w, h);
    Tally t;
    for (size_t g = 0; 4 * g < grid_.values.size(); ++g) {
        const float *c = &grid_.values[4 * g];
        glClearColor(c[0], c[1], c[2], c[3]);
        glClear(GL_COLOR_BUFFER_BIT);
        const gt::Image full = ctx_->read_pixels();
        gt::Image one(1, 1);
        std::copy(full.pixel(1, 1), full.pixel(1, 1) + 4, one.pixel(0, 0));
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                ASSERT_TRUE(std::equal(full.pixel(x, y), full.pixel(x, y) + 4, one.pixel(0, 0)));
        check_pixels(grid_, g, 1, one, 1, 1,
                     [](gt_expect *e, int x, int y, const float *rgba) {
                         gt_expect_color(e, x, y, rgba);
                     },
                     t);
    }
    expect_clean(t, "glClearColor");
}

TEST_F(GlFloatColor, VertexColorSweepAsPlainColors) {
    ctx_->resize(kSize, kSize);
    gt::gl_window_coordinates(kSize, kSize);
    glShadeModel(GL_SMOOTH);
    Tally t;
    const size_t groups = grid_.values.size() / 4, per_frame = kSize * kSize;
    for (size_t first = 0; first < groups; first += per_frame) {
        const size_t n = std::min(per_frame, groups - first);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        glBegin(GL_QUADS);
        for (size_t i = 0; i < n; ++i) {
            const float *c = &grid_.values[4 * (first + i)];
            glColor4f(c[0], c[1], c[2], c[3]); // every corner the same: a flat smooth quad
            pixel_quad(static_cast<int>(i) % kSize, static_cast<int>(i) / kSize);
        }
        glEnd();
        ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        check_pixels(grid_, first, n, ctx_->read_pixels(), kSize, kSize,
                     [](gt_expect *e, int x, int y, const float *rgba) {
                         gt_expect_color(e, x, y, rgba);
                     },
                     t);
    }
    expect_clean(t, "glColor4f, plain colours");
}

// How a scene shows the sweep's values.
enum class ScenePath {
    vertex_color, // glColor4f on an untextured quad
    env_constant, // GL_COMBINE, GL_REPLACE of GL_CONSTANT: the env colour itself, RGBA
    env_blend,    // GL_BLEND over a white texel: Cp (1 - Cs) + Cc Cs = Cc; alpha Ap As = 1
};

// A scene of 4x4-pixel quads, one group of the sweep each. A reference `step` units of 1/255
// off must reject every quad whose values are clear of ties: one step, except under GL_BLEND,
// whose lerp may round by kTexEnvProductRounding (128/255, llvmpipe's 8-bit lerp) before the
// framebuffer does, so its bounds are a byte wider either way and two steps are the least
// they must see.
void scene_sweep(gt::HeadlessContext &ctx, const Sweep &s, ScenePath path, double step_size,
                 Tally &t) {
    const bool env_color = path != ScenePath::vertex_color;
    constexpr int cell = 4, cells = kSize / cell;
    ctx.resize(kSize, kSize);
    gt::gl_window_coordinates(kSize, kSize);
    glShadeModel(GL_SMOOTH);
    const std::uint8_t white[4] = {255, 255, 255, 255};
    auto texture = std::make_shared<gt::ref::Texture>(gt::ref::make_texture_2d(1, 1, 4, white));
    GLuint name = 0;
    if (env_color) {
        glGenTextures(1, &name);
        glBindTexture(GL_TEXTURE_2D, name);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        if (path == ScenePath::env_blend) {
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
        } else {
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
            glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_REPLACE);
            glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_CONSTANT);
            glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_SRC_COLOR);
            glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
            glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_CONSTANT);
            glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_ALPHA);
        }
        glEnable(GL_TEXTURE_2D);
    }
    const glm::dmat4 ortho(glm::dvec4(2.0 / kSize, 0, 0, 0), glm::dvec4(0, 2.0 / kSize, 0, 0),
                           glm::dvec4(0, 0, -1, 0), glm::dvec4(-1, -1, 0, 1));
    // Each value's group and what the reference makes of it.
    auto reference = [&](size_t first, size_t n, double step) {
        auto scene = std::make_shared<gt::ref::Scene>(gt::ref::Viewport{0, 0, kSize, kSize},
                                                      Color(0.0));
        for (size_t i = 0; i < n; ++i) {
            float c[4];
            shifted(&s.values[4 * (first + i)], 4, step, c);
            gt::ref::SceneState state;
            gt::ref::RasterVertex v[4];
            const int x = static_cast<int>(i % cells) * cell, y = static_cast<int>(i / cells) * cell;
            const int xs[4] = {x, x + cell, x + cell, x}, ys[4] = {y, y, y + cell, y + cell};
            for (int k = 0; k < 4; ++k) {
                v[k].clip = ortho * glm::dvec4(xs[k], ys[k], 0, 1);
                for (int a = 0; a < 4; ++a) {
                    v[k].attr[gt::ref::kColorAttribute + a] =
                        env_color ? (a == 3 ? 255.0 : 0.0) : static_cast<double>(c[a]) * 255.0;
                    v[k].attr[gt::ref::texcoord_attribute(0) + a] = a == 3 ? 1.0 : 0.5;
                }
            }
            if (env_color) {
                gt::ref::SceneUnit &u = state.units[0];
                u.enabled = true;
                u.texture = texture;
                u.sampler.min_filter = u.sampler.mag_filter = GL_NEAREST;
                if (path == ScenePath::env_blend) {
                    u.env.mode = GL_BLEND;
                } else {
                    u.env.mode = GL_COMBINE;
                    u.env.combine_rgb = u.env.combine_alpha = GL_REPLACE;
                    u.env.source_rgb[0] = u.env.source_alpha[0] = GL_CONSTANT;
                    u.env.operand_rgb[0] = GL_SRC_COLOR;
                    u.env.operand_alpha[0] = GL_SRC_ALPHA;
                }
                u.env.env_color = Color(c[0], c[1], c[2], c[3]) * 255.0;
            }
            scene->add_quad(v, state);
        }
        gt::ref::Expectation e(kSize, kSize);
        e.set_model(0, 0, kSize, kSize, scene);
        return e;
    };
    const size_t groups = s.values.size() / 4, per_frame = cells * cells;
    for (size_t first = 0; first < groups; first += per_frame) {
        const size_t n = std::min(per_frame, groups - first);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        for (size_t i = 0; i < n; ++i) {
            const float *c = &s.values[4 * (first + i)];
            if (env_color) glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, c);
            glBegin(GL_QUADS);
            if (env_color)
                glColor4f(0, 0, 0, 1);
            else
                glColor4f(c[0], c[1], c[2], c[3]);
            glTexCoord2f(0.5f, 0.5f);
            pixel_quad(static_cast<int>(i % cells) * cell, static_cast<int>(i / cells) * cell, cell,
                       cell);
            glEnd();
        }
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        const gt::Image image = ctx.read_pixels();
        const gt::Verdict v = gt::verify(reference(first, n, 0.0), image);
        t.groups += static_cast<long>(n);
        t.outside += v.outside / (cell * cell); // a quad's pixels show one colour
        if (!v.pass() && t.first_outside.empty()) t.first_outside = v.reason();
        // One step off, per quad whose values are all clear of ties (alpha too for glColor;
        // env colours reach RGB only).
        for (double step : {-step_size, step_size}) {
            const gt::ref::Expectation off = reference(first, n, step);
            for (size_t i = 0; i < n; ++i) {
                const size_t g = first + i;
                const int channels = path == ScenePath::env_blend ? 3 : 4;
                bool clear = true;
                for (int c = 0; c < channels; ++c)
                    clear = clear && s.clear_of_ties[4 * g + c];
                float m[4];
                if (!clear || !shifted(&s.values[4 * g], channels, step, m)) continue;
                // The quad's inner 2x2 pixels: away from every edge's coverage latitude.
                const int x = static_cast<int>(i % cells) * cell + 1;
                const int y = static_cast<int>(i / cells) * cell + 1;
                bool accepted = true;
                for (int py = y; py < y + 2; ++py)
                    for (int px = x; px < x + 2; ++px) {
                        glm::u8vec4 lo, hi;
                        off.byte_bounds(px, py, lo, hi);
                        for (int ch = 0; ch < 4; ++ch)
                            accepted = accepted && image.pixel(px, py)[ch] >= lo[ch] &&
                                       image.pixel(px, py)[ch] <= hi[ch];
                    }
                ++t.shifted_checked;
                if (accepted) {
                    ++t.shifted_accepted;
                    if (t.first_accepted.empty())
                        t.first_accepted = "value group " + std::to_string(g) + " shifted by " +
                                           std::to_string(step) + "/255";
                }
            }
        }
    }
    if (env_color) {
        glDisable(GL_TEXTURE_2D);
        glDeleteTextures(1, &name);
    }
}

TEST_F(GlFloatColor, VertexColorSweepInAScene) {
    Tally t;
    scene_sweep(*ctx_, sweep_, ScenePath::vertex_color, 1, t);
    expect_clean(t, "glColor4f, scene");
}

TEST_F(GlFloatColor, TextureEnvColorSweepInAScene) {
    Tally t;
    scene_sweep(*ctx_, sweep_, ScenePath::env_constant, 1, t);
    expect_clean(t, "GL_TEXTURE_ENV_COLOR, COMBINE REPLACE");
    Tally blend;
    scene_sweep(*ctx_, sweep_, ScenePath::env_blend, 2, blend);
    expect_clean(blend, "GL_TEXTURE_ENV_COLOR, GL_BLEND");
}

TEST_F(GlFloatColor, BorderColorSweep) {
    ctx_->resize(kSize, kSize);
    gt::gl_window_coordinates(kSize, kSize);
    const std::uint8_t texel[3] = {10, 20, 30};
    GLuint name = 0;
    glGenTextures(1, &name);
    glBindTexture(GL_TEXTURE_2D, name);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, texel);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    std::unique_ptr<gt_ref_texture, void (*)(gt_ref_texture *)> ref(
        gt_ref_texture_image(GL_TEXTURE_2D, GL_RGBA, 1, 1, 1,
                             std::vector<unsigned char>{10, 20, 30, 255}.data()),
        gt_ref_texture_free);
    // Every pixel reads (3, 3): outside the texture, the border colour under NEAREST.
    auto describe = [&](gt_expect *e, int x, int y, const float *rgba) {
        gt_ref_sampler smp = gt_ref_sampler_defaults();
        smp.wrap_s = smp.wrap_t = GL_CLAMP_TO_BORDER;
        smp.min_filter = smp.mag_filter = GL_NEAREST;
        std::copy(rgba, rgba + 4, smp.border_color);
        gt_expect_texture_2d(e, x, y, ref.get(), &smp, 3.0, 3.0, 0, 0, 0, 0);
    };
    Tally t;
    const size_t groups = sweep_.values.size() / 4, per_frame = kSize * kSize;
    for (size_t first = 0; first < groups; first += per_frame) {
        const size_t n = std::min(per_frame, groups - first);
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        for (size_t i = 0; i < n; ++i) {
            glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, &sweep_.values[4 * (first + i)]);
            glBegin(GL_QUADS);
            glTexCoord2f(3.0f, 3.0f);
            pixel_quad(static_cast<int>(i) % kSize, static_cast<int>(i) / kSize);
            glEnd();
        }
        ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
        check_pixels(sweep_, first, n, ctx_->read_pixels(), kSize, kSize, describe, t);
    }
    glDisable(GL_TEXTURE_2D);
    glDeleteTextures(1, &name);
    expect_clean(t, "GL_TEXTURE_BORDER_COLOR, GL_NEAREST");
}

} // namespace
