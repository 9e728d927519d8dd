// Fixed-function lighting per vertex: GL 2.1 section 2.14.1's lighting equation, evaluated
// exactly (the ideal colour GL interpolates) together with the latitude of float arithmetic
// (running_error.hpp), for one side (front, GL_LIGHT_MODEL_TWO_SIDE off):
//
//   c = e_cm + a_cm a_cs + sum_i att_i [a_cm a_cli + (n . VP_i)+ d_cm d_cli
//                                       + f_i (n . h_i)+^s_rm s_cm s_cli]
//
// (x)+ = max(x, 0); VP_i is the unit vector from the vertex to light i (its direction for w = 0);
// h_i = VP_i + (0, 0, 1) (infinite viewer) or VP_i + unit(-V) (GL_LIGHT_MODEL_LOCAL_VIEWER),
// normalized; f_i = 1 where n . VP_i > 0, else 0; att_i = 1 / (k0 + k1 d + k2 d^2), 1 for w = 0.
// Alpha is d_cm's. The result is clamped to [0, 1] per vertex (section 2.14.6), then
// interpolated by the rasterizer. Spot lights (cutoff 180 only) and two-sided lighting are not
// modelled; GL_COLOR_MATERIAL replaces the material colour(s) it names by the vertex's colour.
#pragma once

#include <glm/glm.hpp>

#include <vector>

namespace gt::ref {

// The latitude of GL's float arithmetic here. Both Mesa drivers run the fixed-function vertex
// program (ffvertex_prog.c) through gallivm in IEEE float32: every add, multiply, divide and
// square root rounds once, 2^-24 relative (a reciprocal square root is a square root then a
// division; gallivm's rsqrtps fast path is disabled). The matrices, normals and positions given
// in double become floats (one more rounding each). The exception is pow (the specular term's
// (n . h)^s), which gallivm builds as exp2(s log2 x) from polynomial approximations whose
// precision Mesa does not state: for it the reference takes GL 2.1 section 2.1.1's
// requirement that floating-point results be "accurate to about 1 part in 10^5".
constexpr double kFloat32Rounding = 1.0 / (1 << 24);
constexpr double kSpecPowRelative = 1e-5;

struct Light {
    glm::dvec4 position{0, 0, 1, 0}; // eye coordinates, as glLightfv(GL_POSITION) stores it
    glm::dvec4 position_error{0.0};  // how far GL's float M p may be from it (set_light_position)
    glm::dvec4 ambient{0, 0, 0, 1}, diffuse{1, 1, 1, 1}, specular{1, 1, 1, 1}; // GL_LIGHT0's
    double constant_attenuation = 1, linear_attenuation = 0, quadratic_attenuation = 0;
};

struct Material {
    glm::dvec4 emission{0, 0, 0, 1}, ambient{0.2, 0.2, 0.2, 1}, diffuse{0.8, 0.8, 0.8, 1},
        specular{0, 0, 0, 1};
    double shininess = 0; // GL_SHININESS, 0..128
};

struct Lighting {
    std::vector<Light> lights; // the enabled ones
    Material material;
    glm::dvec4 model_ambient{0.2, 0.2, 0.2, 1}; // GL_LIGHT_MODEL_AMBIENT
    bool local_viewer = false;                  // GL_LIGHT_MODEL_LOCAL_VIEWER
    // GL_COLOR_MATERIAL's mode when enabled (GL_AMBIENT_AND_DIFFUSE, GL_DIFFUSE, GL_AMBIENT,
    // GL_SPECULAR, GL_EMISSION), 0 when disabled.
    int color_material = 0;
    bool normalize = false; // GL_NORMALIZE
};

// A vertex's lit colour in [0, 1] and how far (per channel, in [0, 1] units) an implementation
// computing it in float may be from it.
struct LitVertex {
    glm::dvec4 color{0.0};
    glm::dvec4 error{0.0};
};

// The vertex at object position `object` with normal `normal` under `modelview` (the matrix
// current when the vertex is drawn), with the current colour `color` (for GL_COLOR_MATERIAL).
// Throws std::invalid_argument for a colour-material mode GL does not have or a shininess
// outside [0, 128].
LitVertex light_vertex(const Lighting &lighting, const glm::dmat4 &modelview,
                       const glm::dvec4 &object, const glm::dvec3 &normal, const glm::dvec4 &color);

// glLightfv(GL_POSITION, p): GL stores M p with M the modelview current at that call (in float:
// position_error).
void set_light_position(Light &light, const glm::dvec4 &p, const glm::dmat4 &modelview);

} // namespace gt::ref
