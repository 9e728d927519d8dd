// The C API of gt_ref.h for scenes, texture environments, matrices and the sphere map.
#include "c_api.hpp"
#include "gl_tokens.hpp"
#include "lighting.hpp"
#include "scene.hpp"
#include "texgen.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

struct gt_ref_scene {
    gt_expect *expect;
    std::shared_ptr<gt::ref::Scene> scene;
    gt::ref::SceneState state;
    glm::dmat4 clip_from_object; // projection * modelview
    glm::dmat4 projection;
    glm::dmat4 modelview{1.0};
    // gt_ref_scene_position_latitude: how far GL's float positions may be from the given ones,
    // in object units, each of x, y, z.
    double position_error = 0.0;
    // gt_ref_scene_second_pass: the first pass and how this one is blended over it.
    std::shared_ptr<const gt::ref::Scene> first;
    int sfactor = 0, dfactor = 0, same_as = -1;
};

using gt::ref::record_errors;

namespace {

gt::ref::RasterVertex to_raster(const gt_ref_scene &s, const gt_ref_vertex &v) {
    gt::ref::RasterVertex r;
    r.clip = s.clip_from_object * glm::make_vec4(v.position);
    for (int c = 0; c < 4; ++c) {
        r.attr[gt::ref::kColorAttribute + c] = v.color[c] * 255.0;
        for (int u = 0; u < gt::ref::kSceneUnits; ++u)
            r.attr[gt::ref::texcoord_attribute(u) + c] = v.texcoord[u][c];
    }
    return r;
}

glm::dmat4 load(const double m[16]) {
    return glm::make_mat4(m);
}

// The window-space distance (pixels) a vertex may lie from its given position: snapping, plus
// the primitive's position_error e (object units, each of x, y, z) carried through the projection.
// An object offset d with |d_i| <= e moves clip coordinates by C d, |C d|_j <= e sum_i |C_ji|
// (i = x, y, z: the offset has no w). A window coordinate is (x_c / w_c + 1) W / 2, and
//   x_c' / w_c' - x_c / w_c = (dx_c - (x_c / w_c) dw_c) / w_c'
// exactly, with w_c' >= w_c - |dw_c|: so each axis moves at most
//   W / 2 (|dx_c| + |x_c / w_c| |dw_c|) / (w_c - |dw_c|).
double vertex_latitude(const gt_ref_scene &s, double position_error, const gt::ref::RasterVertex *r,
                       int count) {
    if (position_error == 0.0) return gt::ref::kSnapDistance;
    const glm::dmat4 &c = s.clip_from_object;
    double bound[4];
    for (int j = 0; j < 4; ++j) // row j of C over the columns x, y, z
        bound[j] = position_error * (std::abs(c[0][j]) + std::abs(c[1][j]) + std::abs(c[2][j]));
    const double half_w = s.expect->impl.width() / 2.0, half_h = s.expect->impl.height() / 2.0;
    double worst = 0.0;
    for (int k = 0; k < count; ++k) {
        const glm::dvec4 &p = r[k].clip;
        const double w = p.w - bound[3];
        if (!(w > 0.0)) return std::numeric_limits<double>::infinity();
        const double dx = half_w * (bound[0] + std::abs(p.x / p.w) * bound[3]) / w;
        const double dy = half_h * (bound[1] + std::abs(p.y / p.w) * bound[3]) / w;
        worst = std::max(worst, std::sqrt(dx * dx + dy * dy));
    }
    return gt::ref::kSnapDistance + worst;
}
void store(double m[16], const glm::dmat4 &a) {
    const double *p = glm::value_ptr(a);
    for (int k = 0; k < 16; ++k)
        m[k] = p[k];
}
} // namespace

extern "C" {

gt_ref_texenv gt_ref_texenv_defaults(void) {
    const gt::ref::TexEnv d;
    gt_ref_texenv e{};
    e.mode = d.mode;
    for (int c = 0; c < 4; ++c)
        e.color[c] = static_cast<float>(d.env_color[c] / 255.0);
    e.combine_rgb = d.combine_rgb;
    e.combine_alpha = d.combine_alpha;
    for (int k = 0; k < 3; ++k) {
        e.source_rgb[k] = d.source_rgb[k];
        e.operand_rgb[k] = d.operand_rgb[k];
        e.source_alpha[k] = d.source_alpha[k];
        e.operand_alpha[k] = d.operand_alpha[k];
    }
    e.rgb_scale = static_cast<float>(d.rgb_scale);
    e.alpha_scale = static_cast<float>(d.alpha_scale);
    return e;
}

gt_ref_scene *gt_ref_scene_begin(gt_expect *expect, const float clear_color[4],
                                 const double projection[16], const double modelview[16]) {
    auto *s =
        new gt_ref_scene{expect,           nullptr,         {},  load(projection) * load(modelview),
                         load(projection), load(modelview), 0.0, nullptr};
    record_errors(expect, [&] {
        const gt::ref::Color clear(clear_color[0] * 255.0, clear_color[1] * 255.0,
                                   clear_color[2] * 255.0, clear_color[3] * 255.0);
        s->scene = std::make_shared<gt::ref::Scene>(
            gt::ref::Viewport{0, 0, expect->impl.width(), expect->impl.height()}, clear);
    });
    return s;
}

namespace {
gt::ref::SceneUnit &scene_unit(gt_ref_scene *s, int unit) {
    if (unit < 0 || unit >= gt::ref::kSceneUnits)
        throw std::invalid_argument("reference: texture unit " + std::to_string(unit) +
                                    " is not 0.." + std::to_string(gt::ref::kSceneUnits - 1));
    return s->state.units[unit];
}
} // namespace

void gt_ref_scene_disable_unit(gt_ref_scene *s, int unit) {
    record_errors(s->expect, [&] { scene_unit(s, unit).enabled = false; });
}

void gt_ref_scene_unit(gt_ref_scene *s, int unit, const gt_ref_texture *texture,
                       const gt_ref_sampler *sampler, const gt_ref_texenv *env) {
    record_errors(s->expect, [&] {
        gt::ref::SceneUnit &u = scene_unit(s, unit);
        const auto &tex = gt::ref::texture_of(texture);
        u.enabled = true;
        if (!sampler || !env) throw std::invalid_argument("reference: unit needs sampler and env");
        u.texture = tex;
        u.sampler = gt::ref::to_sampler(*sampler);
        u.env.mode = env->mode;
        for (int c = 0; c < 4; ++c)
            u.env.env_color[c] = env->color[c] * 255.0;
        u.env.combine_rgb = env->combine_rgb;
        u.env.combine_alpha = env->combine_alpha;
        for (int k = 0; k < 3; ++k) {
            u.env.source_rgb[k] = env->source_rgb[k];
            u.env.operand_rgb[k] = env->operand_rgb[k];
            u.env.source_alpha[k] = env->source_alpha[k];
            u.env.operand_alpha[k] = env->operand_alpha[k];
        }
        u.env.rgb_scale = env->rgb_scale;
        u.env.alpha_scale = env->alpha_scale;
    });
}

void gt_ref_scene_affine(gt_ref_scene *s, int affine) {
    s->state.interpolation =
        affine ? gt::ref::Interpolation::affine : gt::ref::Interpolation::perspective;
}

namespace {
// The scene's latitudes raised to the largest of the primitive's vertices' own.
struct PrimitiveLatitude {
    gt::ref::SceneState state;
    double position_error;
};
PrimitiveLatitude primitive_latitude(const gt_ref_scene &s, const gt_ref_vertex *v, int count) {
    PrimitiveLatitude p{s.state, s.position_error};
    for (int k = 0; k < count; ++k) {
        if (!(v[k].position_error >= 0.0) || !std::isfinite(v[k].position_error))
            throw std::invalid_argument("reference: a position latitude must be finite, >= 0");
        p.position_error = std::max(p.position_error, v[k].position_error);
        for (int c = 0; c < 4; ++c) {
            if (!(v[k].color_error[c] >= 0.0))
                throw std::invalid_argument("reference: a colour latitude must be >= 0");
            p.state.color_error[c] = std::max(p.state.color_error[c], v[k].color_error[c] * 255.0);
        }
        for (int u = 0; u < gt::ref::kSceneUnits; ++u) {
            if (!(v[k].texcoord_error[u] >= 0.0))
                throw std::invalid_argument("reference: a texcoord latitude must be >= 0");
            p.state.texcoord_error[u] =
                glm::max(p.state.texcoord_error[u], glm::dvec4(v[k].texcoord_error[u]));
        }
    }
    return p;
}
} // namespace

void gt_ref_scene_triangle(gt_ref_scene *s, const gt_ref_vertex v[3]) {
    record_errors(s->expect, [&] {
        if (!s->scene) return; // begin failed and said why
        const PrimitiveLatitude p = primitive_latitude(*s, v, 3);
        const gt::ref::RasterVertex r[3] = {to_raster(*s, v[0]), to_raster(*s, v[1]),
                                            to_raster(*s, v[2])};
        s->scene->add_triangle(r, p.state, vertex_latitude(*s, p.position_error, r, 3));
    });
}

void gt_ref_scene_quad(gt_ref_scene *s, const gt_ref_vertex v[4]) {
    record_errors(s->expect, [&] {
        if (!s->scene) return;
        const PrimitiveLatitude p = primitive_latitude(*s, v, 4);
        const gt::ref::RasterVertex r[4] = {to_raster(*s, v[0]), to_raster(*s, v[1]),
                                            to_raster(*s, v[2]), to_raster(*s, v[3])};
        s->scene->add_quad(r, p.state, vertex_latitude(*s, p.position_error, r, 4));
    });
}

void gt_ref_scene_end(gt_ref_scene *s) {
    record_errors(s->expect, [&] {
        if (!s->scene) return;
        std::shared_ptr<const gt::ref::PixelModel> model = s->scene;
        if (s->first)
            model = std::make_shared<gt::ref::BlendedScene>(s->first, s->scene, s->sfactor,
                                                            s->dfactor, s->same_as);
        s->expect->impl.set_model(0, 0, s->expect->impl.width(), s->expect->impl.height(), model);
    });
    delete s;
}

void gt_ref_matrix_identity(double m[16]) {
    store(m, glm::dmat4(1.0));
}
void gt_ref_matrix_frustum(double m[16], double left, double right, double bottom, double top,
                           double near_plane, double far_plane) {
    store(m, load(m) * glm::frustum(left, right, bottom, top, near_plane, far_plane));
}
void gt_ref_matrix_ortho(double m[16], double left, double right, double bottom, double top,
                         double near_plane, double far_plane) {
    store(m, load(m) * glm::ortho(left, right, bottom, top, near_plane, far_plane));
}
void gt_ref_matrix_translate(double m[16], double x, double y, double z) {
    store(m, glm::translate(load(m), glm::dvec3(x, y, z)));
}
void gt_ref_matrix_rotate(double m[16], double degrees, double x, double y, double z) {
    store(m, glm::rotate(load(m), glm::radians(degrees), glm::normalize(glm::dvec3(x, y, z))));
}
void gt_ref_matrix_scale(double m[16], double x, double y, double z) {
    store(m, glm::scale(load(m), glm::dvec3(x, y, z)));
}

void gt_ref_matrix_multiply(double m[16], const double n[16]) {
    store(m, load(m) * load(n));
}
void gt_ref_matrix_transform(const double m[16], const double v[4], double out[4]) {
    const glm::dvec4 r = load(m) * glm::make_vec4(v);
    for (int c = 0; c < 4; ++c)
        out[c] = r[c];
}

gt_ref_vertex gt_ref_vertex_at(double x, double y, double z, double w) {
    gt_ref_vertex v{};
    const double position[4] = {x, y, z, w};
    for (int c = 0; c < 4; ++c) {
        v.position[c] = position[c];
        v.color[c] = 1.0;
    }
    for (auto &texcoord : v.texcoord)
        texcoord[3] = 1.0;
    return v;
}

void gt_ref_sphere_map(const double eye_position[3], const double eye_normal[3], double st[2]) {
    const glm::dvec2 r =
        gt::ref::sphere_map(glm::make_vec3(eye_position), glm::make_vec3(eye_normal));
    st[0] = r.x;
    st[1] = r.y;
}

void gt_ref_scene_color_mask(gt_ref_scene *s, int red, int green, int blue, int alpha) {
    record_errors(s->expect, [&] {
        if (s->scene) s->scene->set_color_mask({red != 0, green != 0, blue != 0, alpha != 0});
    });
}

void gt_ref_scene_second_pass(gt_ref_scene *s, gt_ref_scene *first, int sfactor, int dfactor,
                              int same_as) {
    record_errors(s->expect, [&] {
        if (!first || first == s || first->first)
            throw std::invalid_argument("reference: a second pass needs a first pass scene");
        s->first = first->scene; // null if its begin failed: that error is recorded
        if (!first->scene) throw std::invalid_argument("reference: the first pass has no scene");
        s->sfactor = sfactor;
        s->dfactor = dfactor;
        s->same_as = same_as;
    });
    delete first; // its primitives live on in s->first
}

void gt_ref_scene_bump_shader(gt_ref_scene *s, int on) {
    s->state.shading = on ? gt::ref::Shading::bump_diffuse : gt::ref::Shading::texenv;
}

void gt_ref_scene_modelview(gt_ref_scene *s, const double modelview[16]) {
    s->modelview = load(modelview);
    s->clip_from_object = s->projection * s->modelview;
}

void gt_ref_scene_projection(gt_ref_scene *s, const double projection[16]) {
    s->projection = load(projection);
    s->clip_from_object = s->projection * s->modelview;
}

void gt_ref_scene_position_latitude(gt_ref_scene *s, double error) {
    record_errors(s->expect, [&] {
        if (!(error >= 0.0) || !std::isfinite(error))
            throw std::invalid_argument("reference: a position latitude must be finite, >= 0");
        s->position_error = error;
    });
}

void gt_ref_scene_color_latitude(gt_ref_scene *s, const double error[4]) {
    for (int c = 0; c < 4; ++c)
        s->state.color_error[c] = error[c] * 255.0;
}

void gt_ref_scene_texcoord_latitude(gt_ref_scene *s, int unit, double error) {
    record_errors(s->expect, [&] {
        scene_unit(s, unit); // checks the index
        s->state.texcoord_error[unit] = glm::dvec4(error);
    });
}

gt_ref_lighting gt_ref_lighting_defaults(void) {
    const gt::ref::Lighting d;
    const gt::ref::Light light;
    gt_ref_lighting l{};
    auto put = [](float out[4], const glm::dvec4 &v) {
        for (int c = 0; c < 4; ++c)
            out[c] = static_cast<float>(v[c]);
    };
    for (gt_ref_light &g : l.lights) {
        for (int c = 0; c < 4; ++c) {
            g.position[c] = light.position[c];
            g.position_error[c] = 0;
        }
        put(g.ambient, light.ambient);
        put(g.diffuse, light.diffuse);
        put(g.specular, light.specular);
        g.constant_attenuation = static_cast<float>(light.constant_attenuation);
        g.linear_attenuation = static_cast<float>(light.linear_attenuation);
        g.quadratic_attenuation = static_cast<float>(light.quadratic_attenuation);
    }
    l.light_count = 1;
    put(l.emission, d.material.emission);
    put(l.ambient, d.material.ambient);
    put(l.diffuse, d.material.diffuse);
    put(l.specular, d.material.specular);
    l.shininess = static_cast<float>(d.material.shininess);
    put(l.model_ambient, d.model_ambient);
    l.local_viewer = d.local_viewer;
    l.color_material = d.color_material;
    l.normalize = d.normalize;
    return l;
}

void gt_ref_light_position(gt_ref_light *light, const double position[4],
                           const double modelview[16]) {
    gt::ref::Light l;
    gt::ref::set_light_position(l, glm::make_vec4(position), load(modelview));
    for (int c = 0; c < 4; ++c) {
        light->position[c] = l.position[c];
        light->position_error[c] = l.position_error[c];
    }
}

void gt_ref_light_vertex(gt_expect *expect, const gt_ref_lighting *lighting,
                         const double modelview[16], const double position[4],
                         const double normal[3], const double color[4], double rgba[4],
                         double error[4]) {
    for (int c = 0; c < 4; ++c) {
        rgba[c] = 0;
        error[c] = std::numeric_limits<double>::infinity(); // until computed
    }
    record_errors(expect, [&] {
        auto vec = [](const float v[4]) { return glm::dvec4(v[0], v[1], v[2], v[3]); };
        gt::ref::Lighting l;
        if (lighting->light_count < 0 || lighting->light_count > 2)
            throw std::invalid_argument("reference: light_count " +
                                        std::to_string(lighting->light_count) + " is not 0..2");
        for (int k = 0; k < lighting->light_count; ++k) {
            const gt_ref_light &g = lighting->lights[k];
            gt::ref::Light light;
            light.position = glm::make_vec4(g.position);
            light.position_error = glm::make_vec4(g.position_error);
            light.ambient = vec(g.ambient);
            light.diffuse = vec(g.diffuse);
            light.specular = vec(g.specular);
            light.constant_attenuation = g.constant_attenuation;
            light.linear_attenuation = g.linear_attenuation;
            light.quadratic_attenuation = g.quadratic_attenuation;
            l.lights.push_back(light);
        }
        l.material.emission = vec(lighting->emission);
        l.material.ambient = vec(lighting->ambient);
        l.material.diffuse = vec(lighting->diffuse);
        l.material.specular = vec(lighting->specular);
        l.material.shininess = lighting->shininess;
        l.model_ambient = vec(lighting->model_ambient);
        l.local_viewer = lighting->local_viewer != 0;
        l.color_material = lighting->color_material;
        l.normalize = lighting->normalize != 0;
        const gt::ref::LitVertex v =
            gt::ref::light_vertex(l, load(modelview), glm::make_vec4(position),
                                  glm::make_vec3(normal), glm::make_vec4(color));
        for (int c = 0; c < 4; ++c) {
            rgba[c] = v.color[c];
            error[c] = v.error[c];
        }
    });
}

void gt_ref_vertex_light(gt_expect *expect, const gt_ref_lighting *lighting,
                         const double modelview[16], const double normal[3], const double color[4],
                         gt_ref_vertex *v) {
    gt_ref_light_vertex(expect, lighting, modelview, v->position, normal, color, v->color,
                        v->color_error);
}

gt_ref_texgen gt_ref_texgen_defaults(void) {
    const gt::ref::TexGen d;
    gt_ref_texgen g{};
    for (int k = 0; k < 4; ++k) {
        g.enabled[k] = d.enabled[k];
        g.mode[k] = d.mode[k];
        for (int c = 0; c < 4; ++c) {
            g.object_plane[k][c] = d.object_plane[k][c];
            g.eye_plane[k][c] = d.eye_plane[k][c];
            g.eye_plane_error[k][c] = 0;
        }
    }
    return g;
}

void gt_ref_texgen_eye_plane(gt_ref_texgen *texgen, int coord, const double plane[4],
                             const double modelview[16]) {
    if (coord < 0 || coord > 3) return; // gt_ref_texgen_vertex reports the bad state
    gt::ref::TexGen g;
    gt::ref::set_eye_plane(g, coord, glm::make_vec4(plane), load(modelview));
    for (int c = 0; c < 4; ++c) {
        texgen->eye_plane[coord][c] = g.eye_plane[coord][c];
        texgen->eye_plane_error[coord][c] = g.eye_plane_error[coord][c];
    }
}

double gt_ref_texgen_vertex(gt_expect *expect, const gt_ref_texgen *texgen,
                            const double modelview[16], const double texture_matrix[16],
                            const double position[4], const double normal[3], int normalize,
                            const double current[4], double out[4]) {
    double worst = std::numeric_limits<double>::infinity();
    for (int c = 0; c < 4; ++c)
        out[c] = current[c];
    record_errors(expect, [&] {
        gt::ref::TexGen g;
        for (int k = 0; k < 4; ++k) {
            g.enabled[k] = texgen->enabled[k] != 0;
            g.mode[k] = texgen->mode[k];
            g.object_plane[k] = glm::make_vec4(texgen->object_plane[k]);
            g.eye_plane[k] = glm::make_vec4(texgen->eye_plane[k]);
            g.eye_plane_error[k] = glm::make_vec4(texgen->eye_plane_error[k]);
        }
        const glm::dmat4 tm = texture_matrix ? load(texture_matrix) : glm::dmat4(1.0);
        const gt::ref::BoundedTexcoord b = gt::ref::generate_texcoord_bounded(
            g, glm::make_vec4(current), glm::make_vec4(position), load(modelview),
            glm::make_vec3(normal), normalize != 0, tm);
        worst = 0;
        for (int c = 0; c < 4; ++c) {
            out[c] = b.value[c];
            worst = std::max(worst, b.error[c]);
        }
    });
    return worst;
}

void gt_ref_vertex_texgen(gt_expect *expect, const gt_ref_texgen *texgen,
                          const double modelview[16], const double texture_matrix[16],
                          const double normal[3], int normalize, int unit, gt_ref_vertex *v) {
    if (unit < 0 || unit >= gt::ref::kSceneUnits) {
        record_errors(expect, [&] {
            throw std::invalid_argument("reference: texture unit " + std::to_string(unit) +
                                        " is not 0.." + std::to_string(gt::ref::kSceneUnits - 1));
        });
        return;
    }
    const double current[4] = {v->texcoord[unit][0], v->texcoord[unit][1], v->texcoord[unit][2],
                               v->texcoord[unit][3]};
    v->texcoord_error[unit] =
        gt_ref_texgen_vertex(expect, texgen, modelview, texture_matrix, v->position, normal,
                             normalize, current, v->texcoord[unit]);
}

} // extern "C"
