// Whole fixed-function scenes against the reference's Scene (rasterization, perspective-correct
// texcoords, per-quad LOD, mipmaps, cube maps, the texture environment over several units), on
// the driver GALLIUM_DRIVER names: every pixel inside the bounds, and a one-token change of
// the GL state in the reference (env mode, min filter, wrap, a unit switched off) outside.
#include "backend.hpp"
#include "ref/gl_tokens.hpp"
#include "ref/scene.hpp"
#include "verify.hpp"

#include <GL/gl.h>
#include <GL/glext.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <gtest/gtest.h>

#include <functional>
#include <random>
#include <string>

namespace {

using gt::ref::Color;
using gt::ref::SceneState;

constexpr int kSize = 128;
const gt::ref::Color kClear(51, 77, 102, 255);

struct SceneVertex {
    glm::dvec3 position;
    glm::dvec4 color;       // 8-bit units
    glm::dvec4 texcoord[2]; // units 0 and 1
};

struct TextureData {
    std::shared_ptr<gt::ref::Texture> ref;
    std::vector<std::vector<std::vector<std::uint8_t>>> client; // [face][level]
};

// A random RGBA texture with a full chain, independent levels; six faces for a cube map, each
// tinted by its index so a wrong face shows.
TextureData random_texture(int target, int size, unsigned seed) {
    std::mt19937 rng(seed);
    TextureData t;
    t.ref = std::make_shared<gt::ref::Texture>();
    t.ref->target = target;
    t.ref->base_format = GL_RGBA;
    const int faces = target == GL_TEXTURE_CUBE_MAP ? 6 : 1;
    t.ref->faces.resize(faces);
    t.client.resize(faces);
    for (int f = 0; f < faces; ++f)
        for (int s = size; s >= 1; s /= 2) {
            std::vector<std::uint8_t> data(static_cast<size_t>(s) * s * 4);
            for (size_t k = 0; k < data.size(); ++k)
                data[k] =
                    static_cast<std::uint8_t>(k % 4 == 0 ? 40 * f + (rng() & 31) : rng() & 255);
            t.ref->faces[f].push_back(gt::ref::make_level(s, s, 1, GL_RGBA, data.data()));
            t.client[f].push_back(std::move(data));
        }
    return t;
}

GLuint upload(const TextureData &t) {
    GLuint name = 0;
    glGenTextures(1, &name);
    glBindTexture(t.ref->target, name);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (size_t f = 0; f < t.client.size(); ++f)
        for (size_t l = 0; l < t.client[f].size(); ++l) {
            const gt::ref::Level &level = t.ref->level(static_cast<int>(l), static_cast<int>(f));
            const GLenum target = t.ref->target == GL_TEXTURE_CUBE_MAP
                                      ? GL_TEXTURE_CUBE_MAP_POSITIVE_X + static_cast<GLenum>(f)
                                      : static_cast<GLenum>(t.ref->target);
            glTexImage2D(target, static_cast<GLint>(l), GL_RGBA, level.width, level.height, 0,
                         GL_RGBA, GL_UNSIGNED_BYTE, t.client[f][l].data());
        }
    return name;
}

void apply_state(const SceneState &state, const GLuint names[2]) {
    for (int k = 0; k < 2; ++k) {
        glActiveTexture(GL_TEXTURE0 + k);
        const gt::ref::SceneUnit &u = state.units[k];
        glDisable(GL_TEXTURE_2D);
        glDisable(GL_TEXTURE_CUBE_MAP);
        if (!u.texture) continue;
        const GLenum target = static_cast<GLenum>(u.texture->target);
        glBindTexture(target, names[k]);
        if (!u.enabled) continue;
        glEnable(target);
        glTexParameteri(target, GL_TEXTURE_WRAP_S, u.sampler.wrap_s);
        glTexParameteri(target, GL_TEXTURE_WRAP_T, u.sampler.wrap_t);
        glTexParameteri(target, GL_TEXTURE_MIN_FILTER, u.sampler.min_filter);
        glTexParameteri(target, GL_TEXTURE_MAG_FILTER, u.sampler.mag_filter);
        glTexParameterf(target, GL_TEXTURE_MAX_ANISOTROPY_EXT,
                        static_cast<float>(u.sampler.max_anisotropy));
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, u.env.mode);
    }
    glActiveTexture(GL_TEXTURE0);
}

struct Case {
    std::string name;
    std::vector<SceneVertex> quad; // 4 vertices
    SceneState state;
    std::vector<std::pair<std::string, std::function<void(SceneState &)>>> changes;
};

const glm::dmat4 kProjection = glm::frustum(-0.5, 0.5, -0.5, 0.5, 1.0, 20.0);

gt::Image render(const Case &c, gt::HeadlessContext &ctx, const GLuint names[2]) {
    glViewport(0, 0, kSize, kSize);
    glClearColor(static_cast<float>(kClear.r / 255), static_cast<float>(kClear.g / 255),
                 static_cast<float>(kClear.b / 255), 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(glm::value_ptr(kProjection));
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_SMOOTH);
    apply_state(c.state, names);
    glBegin(GL_QUADS);
    for (const SceneVertex &v : c.quad) {
        glColor4ub(static_cast<GLubyte>(v.color.r), static_cast<GLubyte>(v.color.g),
                   static_cast<GLubyte>(v.color.b), static_cast<GLubyte>(v.color.a));
        for (int k = 0; k < 2; ++k)
            glMultiTexCoord4d(GL_TEXTURE0 + k, v.texcoord[k].x, v.texcoord[k].y, v.texcoord[k].z,
                              v.texcoord[k].w);
        glVertex3d(v.position.x, v.position.y, v.position.z);
    }
    glEnd();
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    return ctx.read_pixels();
}

gt::ref::Expectation expectation(const Case &c, const SceneState &state) {
    auto scene = std::make_shared<gt::ref::Scene>(gt::ref::Viewport{0, 0, kSize, kSize}, kClear);
    gt::ref::RasterVertex v[4];
    for (int k = 0; k < 4; ++k) {
        const SceneVertex &s = c.quad[k];
        v[k].clip = kProjection * glm::dvec4(s.position, 1.0);
        for (int a = 0; a < 4; ++a) {
            v[k].attr[gt::ref::kColorAttribute + a] = s.color[a];
            for (int u = 0; u < 2; ++u)
                v[k].attr[gt::ref::texcoord_attribute(u) + a] = s.texcoord[u][a];
        }
    }
    scene->add_quad(v, state);
    gt::ref::Expectation e(kSize, kSize);
    e.set_model(0, 0, kSize, kSize, scene);
    return e;
}

// A floor receding from the camera: lambda from about 0 near to 5 far, 8 repeats.
std::vector<SceneVertex> floor_quad(double repeats) {
    const double y = -1, near = -1.2, far = -16, x = 1.6;
    std::vector<SceneVertex> q(4);
    q[0] = {{-x, y, near}, {255, 200, 120, 255}, {{0, 0, 0, 1}, {0, 0, 0, 1}}};
    q[1] = {{x, y, near}, {120, 255, 200, 255}, {{repeats, 0, 0, 1}, {1, 0, 0, 1}}};
    q[2] = {{x, y, far}, {200, 120, 255, 255}, {{repeats, repeats, 0, 1}, {1, 1, 0, 1}}};
    q[3] = {{-x, y, far}, {255, 255, 255, 255}, {{0, repeats, 0, 1}, {0, 1, 0, 1}}};
    return q;
}

TEST(GlScene, ScenesLieInsideTheBoundsAndOneTokenChangesOutside) {
    auto ctx = gt::make_egl_context(false);
    ctx->resize(kSize, kSize);
    const TextureData bricks = random_texture(GL_TEXTURE_2D, 64, 1);
    const TextureData light = random_texture(GL_TEXTURE_2D, 16, 2);
    const TextureData cube = random_texture(GL_TEXTURE_CUBE_MAP, 128, 3);
    const GLuint names2d[2] = {upload(bricks), upload(light)};
    const GLuint names_cube[2] = {upload(cube), 0};

    std::vector<Case> cases;
    {
        Case c{"floor, trilinear, MODULATE", floor_quad(8), {}, {}};
        gt::ref::SceneUnit &u = c.state.units[0];
        u.enabled = true;
        u.texture = bricks.ref;
        u.sampler.min_filter = GL_LINEAR_MIPMAP_LINEAR;
        u.env.mode = GL_MODULATE;
        c.changes = {
            {"env REPLACE", [](SceneState &s) { s.units[0].env.mode = GL_REPLACE; }},
            {"min LINEAR_MIPMAP_NEAREST",
             [](SceneState &s) { s.units[0].sampler.min_filter = GL_LINEAR_MIPMAP_NEAREST; }},
            {"min LINEAR", [](SceneState &s) { s.units[0].sampler.min_filter = GL_LINEAR; }},
            {"affine texcoords",
             [](SceneState &s) { s.interpolation = gt::ref::Interpolation::affine; }}};
        cases.push_back(c);
    }
    {
        Case c{"floor, 16x anisotropic", floor_quad(8), {}, {}};
        gt::ref::SceneUnit &u = c.state.units[0];
        u.enabled = true;
        u.texture = bricks.ref;
        u.sampler.min_filter = GL_LINEAR_MIPMAP_LINEAR;
        u.sampler.max_anisotropy = 16;
        u.env.mode = GL_MODULATE;
        // The anisotropic criterion is the hull of the texels under the footprint; over this
        // noise texture that spans most bytes, so an env change hides in it. The isotropic
        // bounds are tight, and the render must leave them (gl_anisotropic_tests checks
        // striped scenes in both directions).
        c.changes = {
            {"anisotropy 1", [](SceneState &s) { s.units[0].sampler.max_anisotropy = 1; }}};
        cases.push_back(c);
    }
    {
        Case c{"floor, light map on unit 1", floor_quad(8), {}, {}};
        gt::ref::SceneUnit &base = c.state.units[0];
        base.enabled = true;
        base.texture = bricks.ref;
        base.sampler.min_filter = GL_LINEAR_MIPMAP_NEAREST;
        base.env.mode = GL_REPLACE;
        gt::ref::SceneUnit &lightmap = c.state.units[1];
        lightmap.enabled = true;
        lightmap.texture = light.ref;
        lightmap.sampler.wrap_s = lightmap.sampler.wrap_t = GL_CLAMP_TO_EDGE;
        lightmap.sampler.min_filter = GL_LINEAR;
        lightmap.env.mode = GL_MODULATE;
        c.changes = {{"unit 1 env ADD", [](SceneState &s) { s.units[1].env.mode = GL_ADD; }},
                     {"unit 1 off", [](SceneState &s) { s.units[1].enabled = false; }},
                     {"unit 0 MODULATE", [](SceneState &s) { s.units[0].env.mode = GL_MODULATE; }}};
        cases.push_back(c);
    }
    {
        // A wall facing the camera whose texcoords are directions spanning +X, -Z and +Y.
        Case c{"cube map by direction", {}, {}, {}};
        c.quad = {{{-1, -1, -3}, {255, 255, 255, 255}, {{-0.4, -1, -1, 1}, {0, 0, 0, 1}}},
                  {{1, -1, -3}, {255, 255, 255, 255}, {{1, -0.3, -0.6, 1}, {0, 0, 0, 1}}},
                  {{1, 1, -3}, {255, 255, 255, 255}, {{0.8, 1, -0.2, 1}, {0, 0, 0, 1}}},
                  {{-1, 1, -3}, {255, 255, 255, 255}, {{-0.5, 0.6, -1, 1}, {0, 0, 0, 1}}}};
        gt::ref::SceneUnit &u = c.state.units[0];
        u.enabled = true;
        u.texture = cube.ref;
        u.sampler.wrap_s = u.sampler.wrap_t = GL_CLAMP_TO_EDGE;
        u.sampler.min_filter = GL_LINEAR_MIPMAP_LINEAR;
        u.env.mode = GL_REPLACE;
        c.changes = {
            {"min LINEAR", [](SceneState &s) { s.units[0].sampler.min_filter = GL_LINEAR; }},
            {"min NEAREST_MIPMAP_NEAREST",
             [](SceneState &s) { s.units[0].sampler.min_filter = GL_NEAREST_MIPMAP_NEAREST; }}};
        cases.push_back(c);
    }

    const bool softpipe = gt::gl_renderer().find("softpipe") != std::string::npos;
    for (const Case &c : cases) {
        const bool is_cube = c.state.units[0].texture->target == GL_TEXTURE_CUBE_MAP;
        const gt::Image image = render(c, *ctx, is_cube ? names_cube : names2d);
        if (is_cube && softpipe) {
            // softpipe's cube map LOD depends on the length of the direction (measured: the
            // same directions scaled by 1/4 render differently; llvmpipe's do not), which GL's
            // face coordinates s = (sc / |ma| + 1) / 2 rule out. Its cube maps are not checked
            // against the bounds; this shows the deviation is still there.
            Case shorter = c;
            for (SceneVertex &v : shorter.quad)
                v.texcoord[0] = glm::dvec4(glm::dvec3(v.texcoord[0]) * 0.25, 1.0);
            const gt::Image other = render(shorter, *ctx, names_cube);
            EXPECT_NE(other.rgba, image.rgba)
                << "softpipe's cube maps no longer depend on the direction's length: check "
                   "them against the bounds";
            continue;
        }
        const gt::Verdict v = gt::verify(expectation(c, c.state), image);
        EXPECT_TRUE(v.pass()) << c.name << ": " << v.reason();
        std::printf("%-30s worst |GL - ideal| %.2f/255, mean %.3f, PSNR %.1f dB\n", c.name.c_str(),
                    v.max_error, v.mean_error, v.psnr);
        for (const auto &[what, change] : c.changes) {
            SceneState wrong = c.state;
            change(wrong);
            const gt::Verdict w = gt::verify(expectation(c, wrong), image);
            std::printf("  reference with %-26s %ld pixels outside\n", what.c_str(), w.outside);
            EXPECT_GT(w.outside, 0)
                << c.name << ": the reference with " << what << " accepts the render";
        }
    }
}

} // namespace

namespace {
// A cube map of one level whose faces are split in halves of two colours: at a face edge,
// GL_REPEAT blends the edge texel with the opposite edge's (another colour), CLAMP_TO_EDGE
// does not. A wall facing the camera reads +X across the face's whole t range near s = 1.
TextureData halves_cube(int size) {
    TextureData t;
    t.ref = std::make_shared<gt::ref::Texture>();
    t.ref->target = GL_TEXTURE_CUBE_MAP;
    t.ref->base_format = GL_RGBA;
    t.ref->faces.resize(6);
    t.client.resize(6);
    for (int f = 0; f < 6; ++f) {
        std::vector<std::uint8_t> data(static_cast<size_t>(size) * size * 4);
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i) {
                std::uint8_t *p = &data[(static_cast<size_t>(j) * size + i) * 4];
                const bool right = i >= size / 2;
                p[0] = right ? 230 : 20, p[1] = static_cast<std::uint8_t>(40 * f), p[2] = 128;
                p[3] = 255;
            }
        t.ref->faces[f].push_back(gt::ref::make_level(size, size, 1, GL_RGBA, data.data()));
        t.client[f].push_back(std::move(data));
    }
    return t;
}
} // namespace

// Mesa 22.3.6 defect, kept as an expected failure: llvmpipe ignores GL_TEXTURE_WRAP_S/T on cube
// maps and draws REPEAT, CLAMP and CLAMP_TO_BORDER as CLAMP_TO_EDGE (its render with REPEAT is
// byte-identical to the one with CLAMP_TO_EDGE). GL 2.1 section 3.8.6 samples the chosen face
// "using the rules given in sections 3.8.7 through 3.8.9", wrap modes included (seamless
// filtering, which ignores them, came with GL 3.2 behind GL_TEXTURE_CUBE_MAP_SEAMLESS, off by
// default). softpipe follows the spec. Minimal reproduction: a 16 x 16 cube map, LINEAR,
// GL_REPEAT, directions with s from 0.9 to 1 on +X. The demos use CLAMP_TO_EDGE on cube maps,
// where both drivers agree; token_swap_test.sh runs their cube-map wrap swaps on softpipe.
TEST(GlScene, CubeMapWrapModesLlvmpipeDrawsAsClampToEdge) {
    auto ctx = gt::make_egl_context(false);
    ctx->resize(kSize, kSize);
    const TextureData cube = halves_cube(16);
    const GLuint names[2] = {upload(cube), 0};
    // +X: s = (-rz / rx + 1) / 2; rz from -0.8 to -1 gives s from 0.9 to 1.
    const std::vector<SceneVertex> quad = {
        {{-1, -1, -3}, {255, 255, 255, 255}, {{1, -0.9, -0.8, 1}, {0, 0, 0, 1}}},
        {{1, -1, -3}, {255, 255, 255, 255}, {{1, -0.9, -1.0, 1}, {0, 0, 0, 1}}},
        {{1, 1, -3}, {255, 255, 255, 255}, {{1, 0.9, -1.0, 1}, {0, 0, 0, 1}}},
        {{-1, 1, -3}, {255, 255, 255, 255}, {{1, 0.9, -0.8, 1}, {0, 0, 0, 1}}}};
    Case c{"cube map near the +X face's s = 1 edge", quad, {}, {}};
    gt::ref::SceneUnit &u = c.state.units[0];
    u.enabled = true;
    u.texture = cube.ref;
    u.sampler.min_filter = u.sampler.mag_filter = GL_LINEAR;
    u.env.mode = GL_REPLACE;
    SceneState repeat = c.state, edge = c.state;
    repeat.units[0].sampler.wrap_s = repeat.units[0].sampler.wrap_t = GL_REPEAT;
    edge.units[0].sampler.wrap_s = edge.units[0].sampler.wrap_t = GL_CLAMP_TO_EDGE;
    c.state = repeat;
    const gt::Image with_repeat = render(c, *ctx, names);
    c.state = edge;
    const gt::Image with_edge = render(c, *ctx, names);
    const gt::Verdict as_repeat = gt::verify(expectation(c, repeat), with_repeat);
    const gt::Verdict as_edge = gt::verify(expectation(c, edge), with_edge);
    EXPECT_TRUE(as_edge.pass()) << as_edge.reason();
    // The two wrap modes differ in the reference wherever s is within half a texel of 1.
    EXPECT_GT(gt::verify(expectation(c, edge), with_repeat).outside +
                  gt::verify(expectation(c, repeat), with_edge).outside,
              0);
    if (gt::gl_renderer().find("llvmpipe") != std::string::npos) {
        EXPECT_FALSE(as_repeat.pass())
            << "llvmpipe now samples cube maps with GL_REPEAT as the spec says: drop this "
               "expected failure and the softpipe detour in token_swap_test.sh";
        EXPECT_EQ(with_repeat.rgba, with_edge.rgba);
        std::printf("llvmpipe cube map GL_REPEAT: %ld pixels outside the REPEAT bounds (the "
                    "known defect)\n",
                    as_repeat.outside);
    } else {
        EXPECT_TRUE(as_repeat.pass()) << as_repeat.reason();
    }
}

// Mesa 22.3.6 defect, kept as an expected failure: softpipe's cube-map LOD is formed from the
// derivatives of the direction (s, t, r) itself times size / 2 (sp_tex_sample.c,
// compute_lambda_cube), not from the face coordinates s = (sc / |ma| + 1) / 2, which GL's
// lambda uses (cube_map.hpp). Beyond the length dependence the first cube case shows, that
// makes it pick a finer level wherever |ma| < 1 even for unit directions: off a face's centre by
// up to log2(1 / |ma|) = 0.79 levels at a corner, far beyond the LOD latitude. Minimal
// reproduction: unit directions towards the corners of +X (|ma| = 0.71), minified about 7 times,
// LINEAR_MIPMAP_LINEAR over independent random levels. llvmpipe stays inside the bounds. The
// cube_map demo (mipmapped, any direction) fails on softpipe for this reason; its softpipe
// snapshots are kept as expected failures (tests/CMakeLists.txt).
TEST(GlScene, SoftpipeCubeMapLodIgnoresTheFaceProjection) {
    auto ctx = gt::make_egl_context(false);
    ctx->resize(kSize, kSize);
    const TextureData cube = random_texture(GL_TEXTURE_CUBE_MAP, 128, 4);
    const GLuint names[2] = {upload(cube), 0};
    auto unit_dir = [](double x, double y, double z) {
        const glm::dvec3 d = glm::normalize(glm::dvec3(x, y, z));
        return glm::dvec4(d, 1.0);
    };
    const double h = 0.3; // a 26-pixel quad across most of the face
    const std::vector<SceneVertex> quad = {
        {{-h, -h, -3}, {255, 255, 255, 255}, {unit_dir(1, -0.7, 0.7), {0, 0, 0, 1}}},
        {{h, -h, -3}, {255, 255, 255, 255}, {unit_dir(1, -0.7, -0.7), {0, 0, 0, 1}}},
        {{h, h, -3}, {255, 255, 255, 255}, {unit_dir(1, 0.7, -0.7), {0, 0, 0, 1}}},
        {{-h, h, -3}, {255, 255, 255, 255}, {unit_dir(1, 0.7, 0.7), {0, 0, 0, 1}}}};
    Case c{"unit directions to +X's corners, minified", quad, {}, {}};
    gt::ref::SceneUnit &u = c.state.units[0];
    u.enabled = true;
    u.texture = cube.ref;
    u.sampler.wrap_s = u.sampler.wrap_t = GL_CLAMP_TO_EDGE;
    u.sampler.min_filter = GL_LINEAR_MIPMAP_LINEAR;
    u.env.mode = GL_REPLACE;
    const gt::Verdict v = gt::verify(expectation(c, c.state), render(c, *ctx, names));
    if (gt::gl_renderer().find("softpipe") != std::string::npos) {
        EXPECT_FALSE(v.pass()) << "softpipe's cube-map LOD now follows the face coordinates: "
                                  "drop the cube_map demo's expected softpipe failures";
        std::printf("softpipe cube map LOD: %ld pixels outside (the known defect)\n", v.outside);
    } else {
        EXPECT_TRUE(v.pass()) << v.reason();
    }
}
