// Per-vertex values GL computes in float: the lighting equation (GL 2.1 section 2.14.1) against
// hand-computed values, and the running error bounds of lighting and texgen (lighting.hpp,
// texgen.hpp, running_error.hpp) against the same formulas evaluated in float32, in two
// operation orders: the float result must lie within the bound, and the bound must stay far
// below one 8-bit step (a latitude that is derived and also tight).
//
// Tolerances: 1e-12 on values of order 1 absorbs double rounding (a few dozen operations of
// 2^-53 each); the effects checked are 1e-3 and larger.
#include "ref/gl_tokens.hpp"
#include "ref/lighting.hpp"
#include "ref/running_error.hpp"
#include "ref/texgen.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace gt::ref;

namespace {

Lighting one_white_light() {
    Lighting l;
    l.lights.push_back(Light{}); // GL_LIGHT0: white, from (0, 0, 1, 0)
    return l;
}

// The lighting equation in float32, one directional light, infinite viewer, no colour
// material: what a float implementation computes, in the order given (or reversed sums).
glm::vec4 light_in_float(const Lighting &l, const glm::dmat4 &mv_d, const glm::dvec3 &normal_d,
                         bool reversed) {
    const glm::mat4 mv(mv_d);
    const glm::mat3 inv = glm::inverse(glm::mat3(mv));
    glm::vec3 n = glm::vec3(normal_d) * inv; // row vector times Mu^-1
    if (l.normalize) n = n / std::sqrt(glm::dot(n, n));
    const Light &light = l.lights[0];
    glm::vec3 vp(light.position);
    vp = vp / std::sqrt(glm::dot(vp, vp));
    glm::vec3 h = vp + glm::vec3(0, 0, 1);
    h = h / std::sqrt(glm::dot(h, h));
    auto dot = [&](glm::vec3 a, glm::vec3 b) {
        return reversed ? a.z * b.z + a.y * b.y + a.x * b.x : a.x * b.x + a.y * b.y + a.z * b.z;
    };
    const float nvp = dot(n, vp), nh = std::max(dot(n, h), 0.0f);
    const glm::vec4 e(l.material.emission), a(l.material.ambient), d(l.material.diffuse),
        s(l.material.specular), ma(l.model_ambient), la(light.ambient), ld(light.diffuse),
        ls(light.specular);
    const float spec = nvp > 0 ? std::pow(nh, static_cast<float>(l.material.shininess)) : 0.0f;
    glm::vec4 c;
    for (int k = 0; k < 3; ++k) {
        const float base = e[k] + a[k] * ma[k];
        const float term =
            a[k] * la[k] + std::max(nvp, 0.0f) * (d[k] * ld[k]) + spec * (s[k] * ls[k]);
        c[k] = std::clamp(reversed ? term + base : base + term, 0.0f, 1.0f);
    }
    c.a = d.a;
    return c;
}

glm::dvec3 random_unit(std::mt19937 &rng) {
    std::normal_distribution<double> g;
    return glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)));
}

glm::dmat4 random_modelview(std::mt19937 &rng) {
    std::uniform_real_distribution<double> angle(-180, 180), shift(-3, 3);
    glm::dmat4 m =
        glm::translate(glm::dmat4(1.0), glm::dvec3(shift(rng), shift(rng), -5 + shift(rng)));
    m = glm::rotate(m, glm::radians(angle(rng)), random_unit(rng));
    return m;
}

} // namespace

TEST(Lighting, AmbientPlusDiffuseByHand) {
    // Defaults: material ambient 0.2, diffuse (0.8, 0.8, 0.8, 1); model ambient 0.2; light at
    // (0, 0, 1, 0) with ambient 0, diffuse 1. n = (0, 0, 1): 0.2 * 0.2 + 1 * 0.8 = 0.84; alpha
    // d_cm's, 1.
    const Lighting l = one_white_light();
    const LitVertex v = light_vertex(l, glm::dmat4(1.0), {0, 0, 0, 1}, {0, 0, 1}, {1, 1, 1, 1});
    for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(v.color[c], 0.84, 1e-12);
    EXPECT_NEAR(v.color.a, 1.0, 1e-12);
    // n at 60 degrees from the light: 0.04 + 0.8 * cos 60 = 0.44.
    const double r = glm::radians(60.0);
    const LitVertex w =
        light_vertex(l, glm::dmat4(1.0), {0, 0, 0, 1}, {std::sin(r), 0, std::cos(r)}, {1, 1, 1, 1});
    EXPECT_NEAR(w.color.r, 0.44, 1e-12);
    // Facing away: ambient only.
    const LitVertex b = light_vertex(l, glm::dmat4(1.0), {0, 0, 0, 1}, {0, 0, -1}, {1, 1, 1, 1});
    EXPECT_NEAR(b.color.r, 0.04, 1e-12);
}

TEST(Lighting, SpecularUsesTheHalfVectorAndShininess) {
    // Light from (1, 0, 1) (w = 0), infinite viewer: h = unit((1, 0, 1) / sqrt 2 + (0, 0, 1)).
    // With n = h the specular factor is 1: 0.04 + 0.5 cos(22.5 deg) + 0.3.
    Lighting l = one_white_light();
    l.lights[0].position = {1, 0, 1, 0};
    l.material.diffuse = {0.5, 0.5, 0.5, 1};
    l.material.specular = {0.3, 0.3, 0.3, 1};
    l.material.shininess = 20;
    const glm::dvec3 vp = glm::normalize(glm::dvec3(1, 0, 1));
    const glm::dvec3 h = glm::normalize(vp + glm::dvec3(0, 0, 1));
    const LitVertex v = light_vertex(l, glm::dmat4(1.0), {0, 0, 0, 1}, h, {1, 1, 1, 1});
    EXPECT_NEAR(v.color.r, 0.04 + 0.5 * glm::dot(h, vp) + 0.3, 1e-12);
    // 10 degrees off h the factor is cos(10 deg)^20.
    const glm::dvec3 off = glm::dvec3(
        glm::rotate(glm::dmat4(1.0), glm::radians(10.0), glm::dvec3(0, 1, 0)) * glm::dvec4(h, 0));
    const LitVertex w = light_vertex(l, glm::dmat4(1.0), {0, 0, 0, 1}, off, {1, 1, 1, 1});
    EXPECT_NEAR(w.color.g,
                0.04 + 0.5 * glm::dot(off, vp) + 0.3 * std::pow(std::cos(glm::radians(10.0)), 20),
                1e-12);
}

TEST(Lighting, ColorMaterialReplacesAmbientAndDiffuse) {
    Lighting l = one_white_light();
    l.color_material = GL_AMBIENT_AND_DIFFUSE;
    const LitVertex v =
        light_vertex(l, glm::dmat4(1.0), {0, 0, 0, 1}, {0, 0, 1}, {0.5, 0.25, 1, 0.6});
    // c = 0.2 a + 1 d with a = d = the vertex colour: 1.2 x (0.5, 0.25, 1 -> clamped 1).
    EXPECT_NEAR(v.color.r, 0.6, 1e-12);
    EXPECT_NEAR(v.color.g, 0.3, 1e-12);
    EXPECT_NEAR(v.color.b, 1.0, 1e-12);
    EXPECT_NEAR(v.color.a, 0.6, 1e-12);
    l.color_material = 0x1234;
    EXPECT_THROW(light_vertex(l, glm::dmat4(1.0), {0, 0, 0, 1}, {0, 0, 1}, {1, 1, 1, 1}),
                 std::invalid_argument);
}

TEST(Lighting, FloatEvaluationsLieInsideTheBoundAndTheBoundIsTight) {
    // Random directional lights, materials, rotated and translated modelviews, normals: the
    // float32 equation (two summation orders) lies within the bound of every channel, and the
    // bound stays below a tenth of an 8-bit step away from the specular switch (where it must
    // admit the whole specular term). Its largest part is the specular term's: pow's 1e-5 and
    // the shininess (up to 64 here) times the error of n . h.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(0, 1), shininess(1, 64);
    double widest = 0;
    int checked = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        Lighting l = one_white_light();
        l.lights[0].position = glm::dvec4(random_unit(rng), 0);
        l.lights[0].ambient = {unit(rng) * 0.3, unit(rng) * 0.3, unit(rng) * 0.3, 1};
        l.material.diffuse = {unit(rng), unit(rng), unit(rng), unit(rng)};
        l.material.specular = {unit(rng), unit(rng), unit(rng), 1};
        l.material.shininess = shininess(rng);
        l.material.emission = {unit(rng) * 0.2, 0, 0, 1};
        l.normalize = trial % 2 == 0;
        const glm::dmat4 mv = random_modelview(rng);
        // An object normal whose eye-space normal is the random unit vector.
        const glm::dvec3 eye_n = random_unit(rng);
        const glm::dvec3 n = eye_n * glm::dmat3(mv);
        const LitVertex v = light_vertex(l, mv, {0.3, -0.2, 0.1, 1}, n, {1, 1, 1, 1});
        for (bool reversed : {false, true}) {
            const glm::vec4 f = light_in_float(l, mv, n, reversed);
            for (int c = 0; c < 4; ++c)
                ASSERT_LE(std::abs(f[c] - v.color[c]), v.error[c])
                    << "trial " << trial << " channel " << c;
        }
        const double nvp = glm::dot(eye_n, glm::dvec3(l.lights[0].position));
        if (std::abs(nvp) > 1e-3) {
            for (int c = 0; c < 4; ++c)
                widest = std::max(widest, v.error[c] * 255);
            ++checked;
        }
    }
    EXPECT_GT(checked, 2900);
    EXPECT_LT(widest, 0.1) << "the lighting latitude in 8-bit units";
    std::printf("widest lighting latitude away from the specular switch: %.2e of a byte\n", widest);
}

TEST(Lighting, TheSpecularSwitchAdmitsBothSides) {
    // n . VP within its float error of 0: f_i may be 0 or 1, so the bound holds the full
    // specular term (shininess 0 makes it the specular colour itself).
    // Light from unit(1, 0, 1), n perpendicular to it up to 1e-9: the products n_i VP_i are
    // +-1/2, so the dot product's float error (~1e-7) exceeds its value.
    Lighting l = one_white_light();
    l.lights[0].position = {1, 0, 1, 0};
    l.material.specular = {0.5, 0.5, 0.5, 1};
    l.material.shininess = 0;
    const glm::dvec3 n = glm::normalize(glm::dvec3(1, 0, -1 + 1e-9));
    const LitVertex v = light_vertex(l, glm::dmat4(1.0), {0, 0, 0, 1}, n, {1, 1, 1, 1});
    EXPECT_GE(v.error.r, 0.5);
}

TEST(TexgenBounded, ValuesAreGenerateTexcoordsAndFloatLiesInside) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> coord(-1, 1);
    const int modes[] = {GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP, GL_REFLECTION_MAP,
                         GL_NORMAL_MAP};
    double widest[5] = {0, 0, 0, 0, 0}; // per mode
    for (int trial = 0; trial < 2000; ++trial) {
        TexGen gen;
        const int mode = modes[trial % 5];
        const glm::dmat4 at_spec = random_modelview(rng), mv = random_modelview(rng);
        for (int i = 0; i < (mode == GL_SPHERE_MAP ? 2 : 3); ++i) {
            gen.enabled[i] = true;
            set_texgen_mode(gen, i, mode);
            gen.object_plane[i] = {coord(rng), coord(rng), coord(rng), coord(rng)};
            set_eye_plane(gen, i, {coord(rng), coord(rng), coord(rng), coord(rng)}, at_spec);
        }
        const glm::dvec4 v(coord(rng), coord(rng), coord(rng), 1);
        const glm::dvec3 n = random_unit(rng) * glm::dmat3(mv);
        const glm::dmat4 tm = glm::translate(glm::dmat4(1.0), glm::dvec3(0.25, -0.5, 0));
        const BoundedTexcoord b = generate_texcoord_bounded(gen, {0, 0, 0, 1}, v, mv, n, true, tm);
        const glm::dvec4 want =
            apply_texture_matrix(tm, generate_texcoord(gen, {0, 0, 0, 1}, v, mv, n, true));
        // The same formulas in float32 (eye plane from a float inverse, as GL stores it).
        const glm::mat4 mvf(mv);
        const glm::vec4 eye = mvf * glm::vec4(v);
        glm::vec3 nf = glm::vec3(n) * glm::inverse(glm::mat3(mvf));
        nf = nf / std::sqrt(glm::dot(nf, nf));
        const glm::vec3 u = glm::vec3(eye) / std::sqrt(glm::dot(glm::vec3(eye), glm::vec3(eye)));
        const glm::vec3 r = u - 2.0f * nf * glm::dot(nf, u);
        const float m = 2.0f * std::sqrt(r.x * r.x + r.y * r.y + (r.z + 1) * (r.z + 1));
        glm::vec4 f(0, 0, 0, 1);
        for (int i = 0; i < 3; ++i) {
            if (!gen.enabled[i]) continue;
            if (mode == GL_OBJECT_LINEAR)
                f[i] = glm::dot(glm::vec4(gen.object_plane[i]), glm::vec4(v));
            if (mode == GL_EYE_LINEAR) {
                glm::dvec4 p(0);
                for (int k = 0; k < 4;
                     ++k) // the original plane again, stored through a float inverse
                    p[k] = gen.eye_plane[i][k];
                const glm::vec4 plane_f = glm::vec4(p * at_spec) * glm::inverse(glm::mat4(at_spec));
                f[i] = glm::dot(plane_f, eye);
            }
            if (mode == GL_SPHERE_MAP) f[i] = r[i] / m + 0.5f;
            if (mode == GL_REFLECTION_MAP) f[i] = r[i];
            if (mode == GL_NORMAL_MAP) f[i] = nf[i];
        }
        f = glm::mat4(tm) * f;
        for (int i = 0; i < 4; ++i) {
            ASSERT_NEAR(b.value[i], want[i], 1e-12) << "trial " << trial;
            ASSERT_LE(std::abs(f[i] - b.value[i]), b.error[i])
                << "trial " << trial << " coord " << i;
            if (mode != GL_SPHERE_MAP || m > 1)
                widest[trial % 5] = std::max(widest[trial % 5], b.error[i]);
        }
    }
    // The bound is relative to the operands and first order at every step, so it adds up over
    // the ~20 operations of a reflection vector to a few hundred 2^-24 (the vertices here lie up
    // to 8 from the eye; EYE_LINEAR also carries translations up to 8 through the plane's float
    // inverse, terms of order 64). The sphere map grows like 1/m^2 towards its singular
    // direction (m > 1 counted here). Below 1e-4 everywhere: 0.026 texel on 256 texels.
    const char *names[5] = {"OBJECT_LINEAR", "EYE_LINEAR", "SPHERE_MAP", "REFLECTION_MAP",
                            "NORMAL_MAP"};
    for (int k = 0; k < 5; ++k) {
        std::printf("widest texgen latitude, %s: %.2e\n", names[k], widest[k]);
        EXPECT_LT(widest[k], 1e-4) << names[k];
    }
}

TEST(TexgenBounded, TheSphereMapsSingularDirectionIsUnspecifiedNotNaN) {
    // r = (0, 0, -1): the eye looks along -z at a vertex on the axis whose normal is
    // perpendicular to the view: u = (0, 0, -1), n . u = 0, r = u; m = 0.
    TexGen gen;
    for (int i = 0; i < 2; ++i) {
        gen.enabled[i] = true;
        set_texgen_mode(gen, i, GL_SPHERE_MAP);
    }
    const BoundedTexcoord b = generate_texcoord_bounded(
        gen, {0, 0, 0, 1}, {0, 0, -3, 1}, glm::dmat4(1.0), {1, 0, 0}, false, glm::dmat4(1.0));
    for (int i = 0; i < 2; ++i) {
        EXPECT_TRUE(std::isfinite(b.value[i]));
        EXPECT_EQ(b.error[i], std::numeric_limits<double>::infinity());
    }
    EXPECT_TRUE(std::isnan(sphere_map({0, 0, -3}, {1, 0, 0}).x)); // the plain formula: 0/0
}
