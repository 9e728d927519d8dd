// Texture coordinate generation and the texture matrix, per vertex: GL 2.1 sections 2.11.2
// (texture matrix), 2.11.3 (normal transformation) and 2.12.4 (texgen), GL 4.6 compatibility
// section 12.1.4; the slide "Automatic Texture Generation" and the sphere-map slide's
// L = sqrt(Rx^2 + Ry^2 + (Rz+1)^2).
//
// Vectors are columns as in GL; a plane (p1 p2 p3 p4) is a row, so "p M^-1" is the row vector
// times the matrix. glm::dmat4 is column-major like GL's matrices, and glm's `row * matrix`
// is exactly that row-vector product.
#pragma once

#include <glm/glm.hpp>

namespace gt::ref {

// How normals reach eye space (GL 2.1 section 2.11.3): GL_NORMALIZE, GL_RESCALE_NORMAL or
// neither. normalize wins when both are enabled (rescaling does not change a normalized
// direction).
enum class NormalScaling { none, rescale, normalize };

// The texgen state of one texture unit: coordinates s, t, r, q are indices 0..3. The defaults
// are GL's initial state (end of GL 2.1 section 2.12.4): all disabled, mode EYE_LINEAR, object
// and eye plane (1,0,0,0) for s, (0,1,0,0) for t, zero for r and q.
struct TexGen {
    bool enabled[4] = {false, false, false, false};
    int mode[4] = {0x2400, 0x2400, 0x2400, 0x2400}; // GL_EYE_LINEAR
    glm::dvec4 object_plane[4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}};
    glm::dvec4 eye_plane[4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}};
    // How far GL's stored eye plane (p M^-1 with M^-1 inverted in float) may be from eye_plane,
    // per component; set_eye_plane fills it.
    glm::dvec4 eye_plane_error[4] = {};
};

// glTexGeni(coord, GL_TEXTURE_GEN_MODE, mode) with coord 0..3 for GL_S..GL_Q. Throws
// std::invalid_argument where GL raises INVALID_ENUM: SPHERE_MAP for r or q, REFLECTION_MAP or
// NORMAL_MAP for q, or an unknown mode.
void set_texgen_mode(TexGen &gen, int coord, int mode);
// glTexGenfv(coord, GL_EYE_PLANE, plane): GL stores p M^-1 with M the modelview matrix current
// at this call, not the one current when vertices are drawn.
void set_eye_plane(TexGen &gen, int coord, glm::dvec4 plane, const glm::dmat4 &modelview);
// The plane glTexGenfv(GL_EYE_PLANE) stores: p' = p M^-1.
glm::dvec4 eye_plane_as_stored(glm::dvec4 plane, const glm::dmat4 &modelview);

// The eye-space normal n' = n Mu^-1 (Mu = upper-left 3x3 of the modelview), i.e. n times the
// inverse transpose, then rescaled by f = 1/sqrt(m31^2 + m32^2 + m33^2) (third row of Mu^-1)
// or normalized as scaling asks.
glm::dvec3 eye_normal(const glm::dmat4 &modelview, glm::dvec3 object_normal, NormalScaling scaling);

// The reflection vector r = u - 2 n' (n'.u), u the unit vector from the eye-space origin to
// the vertex. u normalizes (xe, ye, ze) and ignores we, as Mesa's fixed-function vertex program
// does; for we > 0 that is the direction to the point (xe, ye, ze) / we.
glm::dvec3 reflection_vector(glm::dvec3 eye_position, glm::dvec3 eye_normal);

// SPHERE_MAP from a reflection vector: m = 2 sqrt(rx^2 + ry^2 + (rz+1)^2), s = rx/m + 1/2,
// t = ry/m + 1/2. With the slide's L = m/2 this is s = 0.5 (rx/L + 1), t = 0.5 (ry/L + 1):
// rx/m + 1/2 = (rx/L)/2 + 1/2.
// m = 0 exactly when r = (0, 0, -1) (a silhouette vertex: n' perpendicular to u). GL gives no
// rule for it: GL 2.1 section 2.1.1 says a division by zero gives an unspecified result but
// must not interrupt GL. Mesa's vertex program computes rsq(0) = +inf, then 0 * inf = NaN:
// llvmpipe's GL_FEEDBACK returned s = t = NaN for that vertex (Mesa 22.3.6). The reference
// returns NaN for both s and t there, so a bound built on it must accept any texel.
glm::dvec2 sphere_map_from_reflection(glm::dvec3 r);
glm::dvec2 sphere_map(glm::dvec3 eye_position, glm::dvec3 eye_normal);

// The texture coordinates GL 2.1 section 2.12.4 produces for one vertex: each enabled
// coordinate from its mode, each disabled one kept from current (the glTexCoord value).
// OBJECT_LINEAR: object_plane . object_vertex. EYE_LINEAR: eye_plane . (M object_vertex).
// SPHERE_MAP: s, t as above. REFLECTION_MAP: rx, ry, rz. NORMAL_MAP: n'x, n'y, n'z.
glm::dvec4 generate_texcoord(const TexGen &gen, glm::dvec4 current, glm::dvec4 object_vertex,
                             const glm::dmat4 &modelview, glm::dvec3 object_normal,
                             NormalScaling scaling);
// The same with GL_NORMALIZE on or off and no GL_RESCALE_NORMAL.
glm::dvec4 generate_texcoord(const TexGen &gen, glm::dvec4 current, glm::dvec4 object_vertex,
                             const glm::dmat4 &modelview, glm::dvec3 object_normal, bool normalize);

// The latitude of GL's float arithmetic in texgen: Mesa runs it in the fixed-function vertex
// program in IEEE float32 (lighting.hpp: kFloat32Rounding per operation, a reciprocal square
// root as a square root and a division; positions, normals and matrices given in double are
// kept as floats; the modelview's inverse is Mesa's float invert_matrix_3d). The reference
// evaluates generate_texcoord's formulas on Bounded values (running_error.hpp): the value is
// the exact one, the error a first-order bound, per coordinate, through the texture matrix.
// Where a division's divisor may be 0 (SPHERE_MAP at r = (0, 0, -1), or close enough that the
// float error reaches it) the error is infinite: GL's result is unspecified there (texgen.hpp
// above), and the value is finite (0.5, the map's centre), never NaN.
struct BoundedTexcoord {
    glm::dvec4 value{0.0};
    glm::dvec4 error{0.0};
};
BoundedTexcoord generate_texcoord_bounded(const TexGen &gen, glm::dvec4 current,
                                          glm::dvec4 object_vertex, const glm::dmat4 &modelview,
                                          glm::dvec3 object_normal, bool normalize,
                                          const glm::dmat4 &texture_matrix);

// The texture matrix (GL 2.1 section 2.11.2): the generated (s, t, r, q) times the top of the
// unit's GL_TEXTURE stack, M v with v a column. The rasterizer interpolates the result and
// divides s, t, r by q per fragment.
glm::dvec4 apply_texture_matrix(const glm::dmat4 &texture_matrix, glm::dvec4 texcoord);

} // namespace gt::ref
