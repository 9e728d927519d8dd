// Texture coordinate generation and the texture matrix (GL 2.1 sections 2.11.2, 2.11.3 and
// 2.12.4; GL 4.6 compatibility section 12.1.4). See texgen.hpp.
#include "texgen.hpp"

#include "gl_tokens.hpp"
#include "lighting.hpp"
#include "running_error.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace gt::ref {

namespace {

void check_coord(int coord) {
    if (coord < 0 || coord > 3)
        throw std::invalid_argument("texgen coordinate index " + std::to_string(coord));
}

// Which modes glTexGen accepts for which coordinate (Mesa texgen.c checks the same).
bool mode_allowed(int coord, int mode) {
    switch (mode) {
    case GL_OBJECT_LINEAR:
    case GL_EYE_LINEAR:
        return true;
    case GL_SPHERE_MAP:
        return coord <= 1;
    case GL_REFLECTION_MAP:
    case GL_NORMAL_MAP:
        return coord <= 2;
    default:
        return false;
    }
}

glm::dmat3 upper_3x3(const glm::dmat4 &m) {
    return glm::dmat3(m);
}

} // namespace

void set_texgen_mode(TexGen &gen, int coord, int mode) {
    check_coord(coord);
    if (!mode_allowed(coord, mode))
        throw std::invalid_argument("texgen mode " + std::to_string(mode) + " for coordinate " +
                                    std::to_string(coord));
    gen.mode[coord] = mode;
}

glm::dvec4 eye_plane_as_stored(glm::dvec4 plane, const glm::dmat4 &modelview) {
    return plane * glm::inverse(modelview); // row vector times M^-1
}

void set_eye_plane(TexGen &gen, int coord, glm::dvec4 plane, const glm::dmat4 &modelview) {
    check_coord(coord);
    gen.eye_plane[coord] = eye_plane_as_stored(plane, modelview);
    // Mesa stores p times its float inverse of M (texgen.c, m_matrix.c).
    constexpr double d = kFloat32Rounding;
    const BVec4 p{as_float(plane.x, d), as_float(plane.y, d), as_float(plane.z, d),
                  as_float(plane.w, d)};
    const BVec4 stored = row_times(p, affine_inverse(as_float(modelview, d), d), d);
    for (int k = 0; k < 4; ++k)
        gen.eye_plane_error[coord][k] = stored[k].e;
}

glm::dvec3 eye_normal(const glm::dmat4 &modelview, glm::dvec3 object_normal,
                      NormalScaling scaling) {
    const glm::dmat3 inverse_mu = glm::inverse(upper_3x3(modelview));
    glm::dvec3 n = object_normal * inverse_mu; // row vector n times Mu^-1
    if (scaling == NormalScaling::rescale) {
        // Third row of Mu^-1: glm indexes [column][row].
        const glm::dvec3 row3(inverse_mu[0][2], inverse_mu[1][2], inverse_mu[2][2]);
        n /= glm::length(row3);
    } else if (scaling == NormalScaling::normalize) {
        n = glm::normalize(n);
    }
    return n;
}

glm::dvec3 reflection_vector(glm::dvec3 eye_position, glm::dvec3 eye_normal) {
    const glm::dvec3 u = glm::normalize(eye_position);
    return u - 2.0 * eye_normal * glm::dot(eye_normal, u);
}

glm::dvec2 sphere_map_from_reflection(glm::dvec3 r) {
    const double m = 2.0 * std::sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0));
    if (m == 0.0) {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        return {nan, nan}; // unspecified in GL, see texgen.hpp
    }
    return {r.x / m + 0.5, r.y / m + 0.5};
}

glm::dvec2 sphere_map(glm::dvec3 eye_position, glm::dvec3 eye_normal) {
    return sphere_map_from_reflection(reflection_vector(eye_position, eye_normal));
}

glm::dvec4 generate_texcoord(const TexGen &gen, glm::dvec4 current, glm::dvec4 object_vertex,
                             const glm::dmat4 &modelview, glm::dvec3 object_normal,
                             NormalScaling scaling) {
    const glm::dvec4 eye_vertex = modelview * object_vertex;
    const glm::dvec3 n = eye_normal(modelview, object_normal, scaling);
    const glm::dvec3 r = reflection_vector(glm::dvec3(eye_vertex), n);
    const glm::dvec2 sphere = sphere_map_from_reflection(r);
    glm::dvec4 out = current;
    for (int i = 0; i < 4; ++i) {
        if (!gen.enabled[i]) continue;
        if (!mode_allowed(i, gen.mode[i])) // the state was set without set_texgen_mode
            throw std::invalid_argument("texgen mode " + std::to_string(gen.mode[i]) +
                                        " for coordinate " + std::to_string(i));
        switch (gen.mode[i]) {
        case GL_OBJECT_LINEAR:
            out[i] = glm::dot(gen.object_plane[i], object_vertex);
            break;
        case GL_EYE_LINEAR:
            out[i] = glm::dot(gen.eye_plane[i], eye_vertex);
            break;
        case GL_SPHERE_MAP:
            out[i] = sphere[i]; // i is 0 or 1 (mode_allowed)
            break;
        case GL_REFLECTION_MAP:
            out[i] = r[i];
            break;
        default: // GL_NORMAL_MAP, i is 0, 1 or 2 (mode_allowed)
            out[i] = n[i];
            break;
        }
    }
    return out;
}

glm::dvec4 generate_texcoord(const TexGen &gen, glm::dvec4 current, glm::dvec4 object_vertex,
                             const glm::dmat4 &modelview, glm::dvec3 object_normal,
                             bool normalize) {
    return generate_texcoord(gen, current, object_vertex, modelview, object_normal,
                             normalize ? NormalScaling::normalize : NormalScaling::none);
}

BoundedTexcoord generate_texcoord_bounded(const TexGen &gen, glm::dvec4 current,
                                          glm::dvec4 object_vertex, const glm::dmat4 &modelview,
                                          glm::dvec3 object_normal, bool normalize,
                                          const glm::dmat4 &texture_matrix) {
    constexpr double d = kFloat32Rounding;
    auto f4 = [&](glm::dvec4 v) {
        return BVec4{as_float(v.x, d), as_float(v.y, d), as_float(v.z, d), as_float(v.w, d)};
    };
    const BMat4 mv = as_float(modelview, d);
    const BVec4 vertex = f4(object_vertex);
    const BVec4 eye = transform(mv, vertex, d);
    const BMat4 inv = affine_inverse(mv, d);
    const BVec3 n_obj{as_float(object_normal.x, d), as_float(object_normal.y, d),
                      as_float(object_normal.z, d)};
    BVec3 n;
    for (int c = 0; c < 3; ++c)
        n[c] = dot(n_obj, BVec3{inv[c][0], inv[c][1], inv[c][2]}, d);
    if (normalize) n = normalized(n, d);
    const BVec3 u = normalized(BVec3{eye[0], eye[1], eye[2]}, d);
    const Bounded nu = dot(n, u, d);
    const Bounded two_nu = mul(exact(2), nu, d);
    const BVec3 r = sub(u, scale(n, two_nu, d), d);
    // m = 2 sqrt(rx^2 + ry^2 + (rz + 1)^2); s = rx / m + 1/2, t = ry / m + 1/2.
    const BVec3 r1{r[0], r[1], add(r[2], exact(1), d)};
    const Bounded m = mul(exact(2), sqrt_of(dot(r1, r1, d), d), d);
    const Bounded sphere[2] = {add(div(r[0], m, d), exact(0.5), d),
                               add(div(r[1], m, d), exact(0.5), d)};
    BVec4 out = f4(current);
    for (int i = 0; i < 4; ++i) {
        if (!gen.enabled[i]) continue;
        if (!mode_allowed(i, gen.mode[i]))
            throw std::invalid_argument("texgen mode " + std::to_string(gen.mode[i]) +
                                        " for coordinate " + std::to_string(i));
        switch (gen.mode[i]) {
        case GL_OBJECT_LINEAR:
            out[i] = dot(f4(gen.object_plane[i]), vertex, d);
            break;
        case GL_EYE_LINEAR: {
            BVec4 plane = f4(gen.eye_plane[i]);
            for (int k = 0; k < 4; ++k)
                plane[k].e += gen.eye_plane_error[i][k];
            out[i] = dot(plane, eye, d);
            break;
        }
        case GL_SPHERE_MAP:
            out[i] = sphere[i];
            break;
        case GL_REFLECTION_MAP:
            out[i] = r[i];
            break;
        default:
            out[i] = n[i];
            break;
        }
    }
    const BVec4 t = transform(as_float(texture_matrix, d), out, d);
    BoundedTexcoord b;
    for (int i = 0; i < 4; ++i) {
        b.value[i] = t[i].v;
        b.error[i] = t[i].e;
        if (!std::isfinite(b.value[i]) || !std::isfinite(b.error[i])) {
            b.value[i] = 0.5; // unspecified: a finite stand-in, never NaN
            b.error[i] = std::numeric_limits<double>::infinity();
        }
    }
    return b;
}

glm::dvec4 apply_texture_matrix(const glm::dmat4 &texture_matrix, glm::dvec4 texcoord) {
    return texture_matrix * texcoord;
}

} // namespace gt::ref
