// GL 2.1 section 2.14.1 per vertex, on Bounded values (running_error.hpp): see lighting.hpp.
#include "lighting.hpp"

#include "gl_tokens.hpp"
#include "running_error.hpp"

#include <stdexcept>
#include <string>

namespace gt::ref {

namespace {
constexpr double d = kFloat32Rounding;

BVec4 as_float4(const glm::dvec4 &v) {
    return {as_float(v.x, d), as_float(v.y, d), as_float(v.z, d), as_float(v.w, d)};
}
BVec3 xyz(const BVec4 &v) {
    return {v[0], v[1], v[2]};
}
// A material colour times a light colour: GL folds these products per channel (Mesa does so
// on the CPU in float, or in the program: one rounding either way).
Bounded product(double a, double b) {
    return mul(as_float(a, d), as_float(b, d), d);
}
} // namespace

void set_light_position(Light &light, const glm::dvec4 &p, const glm::dmat4 &modelview) {
    const BVec4 stored = transform(as_float(modelview, d), as_float4(p), d);
    for (int k = 0; k < 4; ++k) {
        light.position[k] = stored[k].v;
        light.position_error[k] = stored[k].e;
    }
}

LitVertex light_vertex(const Lighting &l, const glm::dmat4 &modelview, const glm::dvec4 &object,
                       const glm::dvec3 &normal, const glm::dvec4 &color) {
    Material m = l.material;
    switch (l.color_material) {
    case 0:
        break;
    case GL_AMBIENT_AND_DIFFUSE:
        m.ambient = m.diffuse = color;
        break;
    case GL_AMBIENT:
        m.ambient = color;
        break;
    case GL_DIFFUSE:
        m.diffuse = color;
        break;
    case GL_SPECULAR:
        m.specular = color;
        break;
    case GL_EMISSION:
        m.emission = color;
        break;
    default:
        throw std::invalid_argument("lighting: GL_COLOR_MATERIAL mode " +
                                    token_name(l.color_material));
    }
    if (m.shininess < 0 || m.shininess > 128)
        throw std::invalid_argument("lighting: GL_SHININESS " + std::to_string(m.shininess) +
                                    " is not in [0, 128]");

    // Eye-space position and normal (GL 2.1 sections 2.11, 2.11.3): the normal times the
    // inverse of the modelview's upper 3x3, as Mesa inverts it in float.
    const BMat4 mv = as_float(modelview, d);
    const BVec3 eye = xyz(transform(mv, as_float4(object), d));
    const BMat4 inv = affine_inverse(mv, d);
    const BVec3 n_obj{as_float(normal.x, d), as_float(normal.y, d), as_float(normal.z, d)};
    BVec3 n;
    for (int c = 0; c < 3; ++c) // row vector n times Mu^-1: column c of the inverse
        n[c] = dot(n_obj, BVec3{inv[c][0], inv[c][1], inv[c][2]}, d);
    if (l.normalize) n = normalized(n, d);

    // e_cm + a_cm a_cs, then each light; alpha is d_cm's alpha.
    std::array<Bounded, 3> sum;
    for (int c = 0; c < 3; ++c)
        sum[c] = add(as_float(m.emission[c], d), product(m.ambient[c], l.model_ambient[c]), d);
    for (const Light &light : l.lights) {
        BVec4 p = as_float4(light.position);
        for (int k = 0; k < 4; ++k)
            p[k].e += light.position_error[k];
        BVec3 vp;
        Bounded attenuation = exact(1);
        if (light.position.w != 0) {
            // The light's point p / w minus the vertex; GL divides by w only if it is not 1.
            BVec3 point = xyz(p);
            if (light.position.w != 1) point = scale(point, div(exact(1), p[3], d), d);
            const BVec3 to_light = sub(point, eye, d);
            const Bounded dist = sqrt_of(dot(to_light, to_light, d), d);
            const Bounded k =
                add(add(as_float(light.constant_attenuation, d),
                        mul(as_float(light.linear_attenuation, d), dist, d), d),
                    mul(as_float(light.quadratic_attenuation, d), mul(dist, dist, d), d), d);
            attenuation = div(exact(1), k, d);
            vp = normalized(to_light, d);
        } else {
            vp = normalized(xyz(p), d);
        }
        BVec3 to_eye{exact(0), exact(0), exact(1)};
        if (l.local_viewer)
            to_eye = normalized(
                BVec3{{{-eye[0].v, eye[0].e}, {-eye[1].v, eye[1].e}, {-eye[2].v, eye[2].e}}}, d);
        const BVec3 h = normalized(add(vp, to_eye, d), d);
        const Bounded n_vp = dot(n, vp, d);
        const Bounded diffuse = max0(n_vp);
        // f_i: the specular term is on where n . VP > 0; within n . VP's error of 0 it may be
        // either, so its value joins the error there.
        Bounded spec = exact(0);
        const bool maybe_on = n_vp.v + n_vp.e > 0, maybe_off = n_vp.v - n_vp.e <= 0;
        if (maybe_on) {
            const Bounded n_h = max0(dot(n, h, d));
            // GL: 0^0 = 1 (a shininess of 0 makes the term the full specular colour).
            spec = m.shininess == 0 ? exact(1) : pow_of(n_h, m.shininess, kSpecPowRelative);
            if (maybe_off) spec = {n_vp.v > 0 ? spec.v : 0.0, spec.v + spec.e};
        }
        for (int c = 0; c < 3; ++c) {
            Bounded term = product(m.ambient[c], light.ambient[c]);
            term = add(term, mul(diffuse, product(m.diffuse[c], light.diffuse[c]), d), d);
            term = add(term, mul(spec, product(m.specular[c], light.specular[c]), d), d);
            sum[c] = add(sum[c], mul(attenuation, term, d), d);
        }
    }
    LitVertex out;
    for (int c = 0; c < 3; ++c) {
        const Bounded v = clamp01(sum[c]);
        out.color[c] = v.v;
        out.error[c] = v.e;
    }
    out.color.a = std::clamp(m.diffuse.a, 0.0, 1.0);
    out.error.a = std::abs(m.diffuse.a) * d;
    return out;
}

} // namespace gt::ref
