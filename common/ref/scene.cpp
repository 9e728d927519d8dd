#include "scene.hpp"

#include "anisotropic.hpp"
#include "cube_map.hpp"
#include "filter.hpp"
#include "gl_tokens.hpp"
#include "lod.hpp"
#include "precision.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gt::ref {

UnitCoordinates unit_coordinates(const Fragment &f, int unit) {
    const int a = texcoord_attribute(unit);
    const glm::dvec3 n(f.value[a], f.value[a + 1], f.value[a + 2]);
    const double q = f.value[a + 3];
    UnitCoordinates c;
    c.str = n / q;
    // d(N/q) = (dN - (N/q) dq) / q (GL divides by q per fragment, GL 2.1 section 3.8.8).
    c.d_dx = (glm::dvec3(f.ddx[a], f.ddx[a + 1], f.ddx[a + 2]) - c.str * f.ddx[a + 3]) / q;
    c.d_dy = (glm::dvec3(f.ddy[a], f.ddy[a + 1], f.ddy[a + 2]) - c.str * f.ddy[a + 3]) / q;
    const glm::dvec3 dn(f.slack[a], f.slack[a + 1], f.slack[a + 2]);
    c.error = quotient_error(c.str, dn, f.slack[a + 3], q);
    for (int k = 0; k < 4; ++k)
        c.quad[k] = glm::dvec3(f.quad[k][a], f.quad[k][a + 1], f.quad[k][a + 2]) / f.quad[k][a + 3];
    return c;
}

namespace {
glm::ivec3 base_size(const Texture &tex, const Sampler &smp, int face = 0) {
    const Level &l = tex.level(smp.base_level, face);
    return {l.width, l.height, l.depth};
}

// One cube face's (s, t, 0) and the texel derivatives there from r's (exact or finite).
struct FaceLookup {
    glm::dvec3 st;
    TexelDerivatives d[5];
    int count;
    glm::dvec3 error;
};
FaceLookup face_lookup(const SceneUnit &u, int face, const UnitCoordinates &c) {
    const glm::ivec3 size = base_size(*u.texture, u.sampler, face);
    FaceLookup f;
    const CubeFaceCoord fc = cube_face_coord(face, c.str);
    f.st = {fc.s, fc.t, 0};
    // The derivatives of r, exact or the quad's finite differences of r, through the face
    // mapping's Jacobian at this pixel (cube_map.hpp), as llvmpipe's cube lookup does. Finite
    // differences of the face coordinates themselves would be meaningless across a face edge.
    TexelDerivatives dr[5];
    f.count = quad_derivative_candidates(c.d_dx, c.d_dy, c.quad.data(), 3, {1, 1, 1}, dr);
    for (int k = 0; k < f.count; ++k) {
        const CubeFaceDerivatives d = cube_face_derivatives(face, c.str, dr[k].dx, dr[k].dy);
        f.d[k] = texel_derivatives({d.d_dx, 0}, {d.d_dy, 0}, 2, size);
    }
    // s = (sc / |ma| + 1) / 2: an error e in each component moves s by at most
    // (e + |s c| e / |ma|) / (2 |ma|) (first order; the errors are tiny).
    const double ma = std::abs(fc.ma), e = std::max({c.error.x, c.error.y, c.error.z});
    const double es = (e + std::abs(fc.sc) * e / ma) / (2 * ma);
    const double et = (e + std::abs(fc.tc) * e / ma) / (2 * ma);
    f.error = {es, et, 0};
    return f;
}
} // namespace

namespace {
void check_anisotropic_target(const SceneUnit &u) {
    if (u.sampler.max_anisotropy > 1 &&
        (u.texture->dimensions() != 2 || u.texture->target == GL_TEXTURE_CUBE_MAP))
        throw std::invalid_argument("reference: anisotropic filtering is modelled for 2D "
                                    "textures only");
}
} // namespace

Color unit_texel(const SceneUnit &u, const UnitCoordinates &c) {
    check_anisotropic_target(u);
    const Texture &tex = *u.texture;
    if (tex.target == GL_TEXTURE_CUBE_MAP) {
        const CubeFaceCoord fc = select_cube_face(c.str);
        const CubeFaceDerivatives d = cube_face_derivatives(fc.face, c.str, c.d_dx, c.d_dy);
        const double rho = rho_exact(
            texel_derivatives({d.d_dx, 0}, {d.d_dy, 0}, 2, base_size(tex, u.sampler, fc.face)));
        return sample_lod(tex, u.sampler, fc.face, {fc.s, fc.t, 0},
                          lambda_from_rho(rho, u.sampler));
    }
    if (u.sampler.max_anisotropy > 1) {
        return sample_anisotropic(tex, u.sampler, c.str,
                                  texel_derivatives(c.d_dx, c.d_dy, 2, base_size(tex, u.sampler)));
    }
    const int dims = tex.dimensions();
    const double rho =
        rho_exact(texel_derivatives(c.d_dx, c.d_dy, dims, base_size(tex, u.sampler)));
    return sample_lod(tex, u.sampler, 0, c.str, lambda_from_rho(rho, u.sampler));
}

ColorRange unit_texel_range(const SceneUnit &u, const UnitCoordinates &c) {
    check_anisotropic_target(u);
    const Texture &tex = *u.texture;
    if (tex.target == GL_TEXTURE_CUBE_MAP) {
        ColorRange r{Color(HUGE_VAL), Color(-HUGE_VAL)};
        for (int face : cube_faces_within(c.str, c.error)) {
            const FaceLookup f = face_lookup(u, face, c);
            const LodRange lod = lambda_range(f.d, f.count, u.sampler);
            include(
                r, sample_lod_range_unrounded(tex, u.sampler, face, f.st, lod.lo, lod.hi, f.error));
        }
        return r;
    }
    const int dims = tex.dimensions();
    const glm::ivec3 size = base_size(tex, u.sampler);
    TexelDerivatives d[5];
    const int n = quad_derivative_candidates(c.d_dx, c.d_dy, c.quad.data(), dims, size, d);
    if (u.sampler.max_anisotropy > 1) // its criterion includes the framebuffer's rounding,
        return widened(sample_anisotropic_range(tex, u.sampler, c.str, d, n, c.error),
                       -kFramebufferRounding); // which the scene adds after the texenv
    const LodRange lod = lambda_range(d, n, u.sampler);
    return sample_lod_range_unrounded(tex, u.sampler, 0, c.str, lod.lo, lod.hi, c.error);
}

Scene::Scene(const Viewport &viewport, const Color &clear_color)
    : viewport_(viewport), clear_(clear_color),
      cover_(static_cast<size_t>(viewport.width) * viewport.height), slot_(cover_.size(), -1) {}

namespace {
// shaders/bump.frag (scene.hpp, Shading::bump_diffuse), exactly.
Color bump_diffuse(const Color &primary, const Color &normal, const Color &base) {
    const glm::dvec3 n = glm::dvec3(normal) / 127.5 - 1.0, l = glm::dvec3(primary) / 127.5 - 1.0;
    const double d = std::max(glm::dot(n, glm::normalize(l)), 0.0);
    return {d * base.r, d * base.g, d * base.b, base.a};
}

ColorRange bump_diffuse_range(const ColorRange &primary, const ColorRange &normal,
                              const ColorRange &base) {
    const glm::dvec3 n0 = (glm::dvec3(normal.lo) + glm::dvec3(normal.hi)) / 255.0 - 1.0;
    const glm::dvec3 l0 = (glm::dvec3(primary.lo) + glm::dvec3(primary.hi)) / 255.0 - 1.0;
    const glm::dvec3 dn = (glm::dvec3(normal.hi) - glm::dvec3(normal.lo)) / 255.0;
    const glm::dvec3 dl = (glm::dvec3(primary.hi) - glm::dvec3(primary.lo)) / 255.0;
    const double len = glm::length(l0);
    if (len <= glm::length(dl)) return {Color(0.0), Color(255.0)}; // l may be 0: unbounded
    const double d0 = glm::dot(n0, l0 / len);
    const double slack = glm::length(dn) + 2 * glm::length(n0) * glm::length(dl) / len;
    const double lo = std::max(d0 - slack, 0.0), hi = std::max(d0 + slack, 0.0);
    ColorRange r;
    for (int k = 0; k < 3; ++k) { // d * B over the box: d, B >= 0, so the corners lo, hi
        r.lo[k] = lo * std::max(base.lo[k], 0.0) - kShaderFloatArithmetic;
        r.hi[k] = hi * base.hi[k] + kShaderFloatArithmetic;
    }
    r.lo.a = base.lo.a - kShaderFloatArithmetic;
    r.hi.a = base.hi.a + kShaderFloatArithmetic;
    for (int k = 0; k < 4; ++k) {
        r.lo[k] = std::clamp(r.lo[k], 0.0, 255.0);
        r.hi[k] = std::clamp(r.hi[k], 0.0, 255.0);
    }
    return r;
}

// A scene unit as the texture environment's chain sees it (texel filled in per fragment).
TexUnit chain_unit(const SceneUnit &u) {
    TexUnit c;
    c.enabled = u.enabled;
    c.env = u.env;
    if (u.enabled && u.texture) c.base_format = u.texture->base_format;
    return c;
}
} // namespace

int Scene::state_slot(const SceneState &state) {
    TexUnit units[kSceneUnits];
    for (int k = 0; k < kSceneUnits; ++k) {
        const SceneUnit &u = state.units[k];
        if (u.enabled) {
            if (!u.texture) throw std::invalid_argument("scene: an enabled unit has no texture");
            check_complete(*u.texture, u.sampler);
        }
        units[k] = chain_unit(u);
    }
    // Refused here, where the state is described, rather than at the first pixel it reaches:
    // a GL_TEXTUREn source on a disabled unit has no defined result (texenv.hpp).
    if (state.shading == Shading::texenv) check_texenv_chain(units, kSceneUnits);
    else if (!state.units[0].enabled || !state.units[1].enabled)
        throw std::invalid_argument("scene: the bump shader reads units 0 and 1");
    states_.push_back(state);
    return static_cast<int>(states_.size() - 1);
}

void Scene::add(const std::vector<Hit> &hits, int decompositions) {
    // Per pixel of this primitive: the candidate triangles of every decomposition, and whether
    // each decomposition covers it for sure (a non-edge fragment).
    struct Pending {
        int sources[Cover::kMax];
        int count = 0;
        int sure = 0; // bit d: decomposition d covers the pixel for sure
        int ideal = -2;
        bool overflow = false;
    };
    std::vector<std::pair<int, Pending>> pixels;
    std::vector<int> &slot = slot_;
    for (const Hit &h : hits) {
        if (slot[h.pixel] < 0) {
            slot[h.pixel] = static_cast<int>(pixels.size());
            pixels.push_back({h.pixel, Pending{}});
        }
        Pending &p = pixels[slot[h.pixel]].second;
        const int decomposition = h.first_decomposition ? 0 : 1;
        if (!h.edge) p.sure |= 1 << decomposition;
        if (h.inside && h.first_decomposition) p.ideal = h.primitive;
        if (std::find(p.sources, p.sources + p.count, h.primitive) == p.sources + p.count) {
            if (p.count == Cover::kMax)
                p.overflow = true;
            else
                p.sources[p.count++] = h.primitive;
        }
    }
    const int all = (1 << decompositions) - 1;
    for (auto &[pixel, p] : pixels) {
        Cover &c = cover_[pixel];
        if (p.sure == all) { // this primitive covers the pixel whatever the snapping
            c.count = 0;
            c.overflow = false;
        }
        for (int k = 0; k < p.count; ++k) {
            if (std::find(c.sources, c.sources + c.count, p.sources[k]) != c.sources + c.count)
                continue;
            if (c.count == Cover::kMax)
                c.overflow = true;
            else
                c.sources[c.count++] = p.sources[k];
        }
        c.overflow = c.overflow || p.overflow;
        if (p.ideal != -2) c.ideal = p.ideal;
        slot[pixel] = -1; // ready for the next primitive
    }
}

void Scene::add_triangle(const RasterVertex v[3], const SceneState &state) {
    const int s = state_slot(state);
    const int attributes = texcoord_attribute(kSceneUnits);
    const int shape = static_cast<int>(shape_is_quad_.size());
    shape_is_quad_.push_back(false);
    primitives_.push_back({RasterTriangle(v, attributes, viewport_, state.interpolation), s, shape});
    const int id = static_cast<int>(primitives_.size() - 1);
    std::vector<Hit> hits;
    rasterize_triangle(v, attributes, viewport_, state.interpolation, [&](const Fragment &f) {
        const int pixel = (f.y - viewport_.y) * viewport_.width + (f.x - viewport_.x);
        hits.push_back({pixel, id, f.edge, f.inside, true});
    });
    add(hits, 1);
}

void Scene::add_quad(const RasterVertex v[4], const SceneState &state) {
    const int s = state_slot(state);
    const int attributes = texcoord_attribute(kSceneUnits);
    // Both conforming splits (raster.hpp: llvmpipe v0-v2, softpipe v1-v3), as four triangles.
    const int corners[4][3] = {{0, 1, 2}, {0, 2, 3}, {0, 1, 3}, {1, 2, 3}};
    const int first = static_cast<int>(primitives_.size());
    const int shape = static_cast<int>(shape_is_quad_.size());
    shape_is_quad_.push_back(true);
    for (const auto &k : corners) {
        const RasterVertex t[3] = {v[k[0]], v[k[1]], v[k[2]]};
        primitives_.push_back(
            {RasterTriangle(t, attributes, viewport_, state.interpolation), s, shape});
    }
    std::vector<Hit> hits;
    for (int d = 0; d < 2; ++d) {
        rasterize_quad(
            v, d == 0 ? QuadDiagonal::v0_v2 : QuadDiagonal::v1_v3, attributes, viewport_,
            state.interpolation, [&](const Fragment &f) {
                const int pixel = (f.y - viewport_.y) * viewport_.width + (f.x - viewport_.x);
                // A seam pixel is emitted by both triangles, both non-edge: covered
                // for sure, by either.
                hits.push_back({pixel, first + 2 * d + f.triangle, f.edge, f.inside, d == 0});
            });
    }
    add(hits, 2);
}

Color Scene::primitive_color(int primitive, int x, int y) const {
    if (primitive < 0) return clear_;
    const Primitive &p = primitives_[primitive];
    const Fragment f = p.triangle.fragment(x, y);
    const SceneState &state = states_[p.state];
    const Color primary(f.value[0], f.value[1], f.value[2], f.value[3]);
    TexUnit units[kSceneUnits];
    for (int k = 0; k < kSceneUnits; ++k) {
        const SceneUnit &u = state.units[k];
        units[k] = chain_unit(u);
        if (u.enabled) units[k].texel = unit_texel(u, unit_coordinates(f, k));
    }
    if (state.shading == Shading::bump_diffuse)
        return bump_diffuse(primary, units[0].texel, units[1].texel);
    return texenv_chain(units, kSceneUnits, primary);
}

namespace {
// A float colour's latitude as it becomes a byte (precision.hpp), as an interval around it.
ColorRange float_color_range(const Color &c) {
    ColorRange r{c, c};
    for (int k = 0; k < 4; ++k) {
        r.lo[k] -= float_color_latitude(c[k]);
        r.hi[k] += float_color_latitude(c[k]);
    }
    return r;
}
} // namespace

ColorRange Scene::primitive_range(int primitive, int x, int y) const {
    if (primitive < 0) return float_color_range(clear_); // glClearColor's floats
    const Primitive &p = primitives_[primitive];
    const Fragment f = p.triangle.fragment(x, y);
    const SceneState &state = states_[p.state];
    const Color primary(f.value[0], f.value[1], f.value[2], f.value[3]);
    for (int k = 0; k < kSceneUnits; ++k) {
        const glm::dvec4 &e = state.texcoord_error[k];
        if (state.units[k].enabled && !std::isfinite(e.x + e.y + e.z + e.w))
            return {Color(0.0), Color(255.0)}; // unspecified coordinates (scene.hpp)
    }
    Color primary_slack(f.slack[0], f.slack[1], f.slack[2], f.slack[3]);
    primary_slack += state.color_error;
    // glColor's double becomes a float at the vertex (half a float32 ulp of v / 255, in bytes),
    // and the float colour a byte at the end (float_color_latitude of v).
    for (int k = 0; k < 4; ++k)
        primary_slack[k] += float_color_latitude(primary[k]) +
                            255.0 * float_color_latitude(primary[k] / 255.0);
    // Colors are clamped to [0, 255] before texturing (GL 2.1 section 2.14.6).
    const ColorRange primary_range{glm::clamp(primary - primary_slack, 0.0, 255.0),
                                   glm::clamp(primary + primary_slack, 0.0, 255.0)};
    TexUnitRange units[kSceneUnits];
    for (int k = 0; k < kSceneUnits; ++k) {
        const SceneUnit &u = state.units[k];
        const TexUnit c = chain_unit(u);
        units[k] = {c.enabled, c.base_format, c.env, {Color(0.0), Color(0.0)}};
        if (!u.enabled) continue;
        Fragment g = f; // the vertices' own error joins the interpolation's slack
        for (int i = 0; i < 4; ++i)
            g.slack[texcoord_attribute(k) + i] += state.texcoord_error[k][i];
        units[k].texel = unit_texel_range(u, unit_coordinates(g, k));
    }
    if (state.shading == Shading::bump_diffuse)
        return bump_diffuse_range(primary_range, units[0].texel, units[1].texel);
    return texenv_chain_range(units, kSceneUnits, primary_range);
}

Color Scene::ideal(int x, int y) const {
    const Cover &c =
        cover_[static_cast<size_t>(y - viewport_.y) * viewport_.width + (x - viewport_.x)];
    Color v = primitive_color(c.ideal, x, y);
    for (int k = 0; k < 4; ++k)
        if (!mask_[k]) v[k] = clear_[k];
    return v;
}

std::string Scene::describe_primitive(int primitive, int x, int y) const {
    if (primitive < 0) return "clear colour " + describe_color(clear_);
    const Primitive &p = primitives_[primitive];
    const Fragment f = p.triangle.fragment(x, y);
    const SceneState &state = states_[p.state];
    std::string d = (shape_is_quad_[p.shape] ? "quad " : "triangle ") + std::to_string(p.shape) +
                    ": glColor " + describe_color(Color(f.value[0], f.value[1], f.value[2],
                                                        f.value[3]));
    for (int k = 0; k < kSceneUnits; ++k) {
        const SceneUnit &u = state.units[k];
        if (!u.enabled) continue;
        d += ", texture unit " + std::to_string(k) + " (" + describe_texture(*u.texture, u.sampler) +
             "), texture environment " + describe_texenv(u.env);
    }
    return d;
}

std::string Scene::describe(int x, int y) const {
    const Cover &c =
        cover_[static_cast<size_t>(y - viewport_.y) * viewport_.width + (x - viewport_.x)];
    if (c.overflow) return "more primitives than the reference follows (any value)";
    // The ideal's source first, then each other shape that may cover the pixel once.
    std::string d = describe_primitive(c.ideal, x, y);
    std::vector<int> shapes{c.ideal < 0 ? -1 : primitives_[c.ideal].shape};
    for (int k = 0; k < c.count; ++k) {
        const int p = c.sources[k];
        const int shape = p < 0 ? -1 : primitives_[p].shape;
        if (std::find(shapes.begin(), shapes.end(), shape) != shapes.end()) continue;
        shapes.push_back(shape);
        d += "; or " + describe_primitive(p, x, y);
    }
    return d;
}

ColorRange Scene::bounds(int x, int y) const {
    const Cover &c =
        cover_[static_cast<size_t>(y - viewport_.y) * viewport_.width + (x - viewport_.x)];
    ColorRange r{Color(HUGE_VAL), Color(-HUGE_VAL)};
    if (c.overflow) {
        r = {Color(-kFramebufferRounding), Color(255.0 + kFramebufferRounding)};
    } else {
        for (int k = 0; k < c.count; ++k)
            include(r, primitive_range(c.sources[k], x, y));
        r = widened(r, kFramebufferRounding);
    }
    const ColorRange cleared = widened(float_color_range(clear_), kFramebufferRounding);
    for (int k = 0; k < 4; ++k)
        if (!mask_[k]) r.lo[k] = cleared.lo[k], r.hi[k] = cleared.hi[k];
    return r;
}

} // namespace gt::ref

namespace gt::ref {

bool Scene::candidates(int x, int y, std::vector<Candidate> &out) const {
    out.clear();
    const Cover &c =
        cover_[static_cast<size_t>(y - viewport_.y) * viewport_.width + (x - viewport_.x)];
    if (c.overflow) return false;
    for (int k = 0; k < c.count; ++k) {
        const int p = c.sources[k];
        out.push_back({p < 0 ? -1 : primitives_[p].shape,
                       widened(primitive_range(p, x, y), kFramebufferRounding)});
    }
    return true;
}

int Scene::ideal_shape(int x, int y) const {
    const Cover &c =
        cover_[static_cast<size_t>(y - viewport_.y) * viewport_.width + (x - viewport_.x)];
    return c.ideal < 0 ? -1 : primitives_[c.ideal].shape;
}

namespace {
bool source_factor_modelled(int f) {
    return f == GL_ZERO || f == GL_ONE || f == GL_DST_COLOR || f == GL_ONE_MINUS_DST_COLOR ||
           f == GL_DST_ALPHA || f == GL_ONE_MINUS_DST_ALPHA;
}
bool destination_factor_modelled(int f) {
    return f == GL_ZERO || f == GL_ONE || f == GL_SRC_COLOR || f == GL_ONE_MINUS_SRC_COLOR ||
           f == GL_SRC_ALPHA || f == GL_ONE_MINUS_SRC_ALPHA;
}
// A factor in [0, 255] for channel value c and alpha a of the colour it reads.
double factor(int f, double c, double a) {
    switch (f) {
    case GL_ZERO: return 0;
    case GL_ONE: return 255;
    case GL_SRC_COLOR: case GL_DST_COLOR: return c;
    case GL_ONE_MINUS_SRC_COLOR: case GL_ONE_MINUS_DST_COLOR: return 255 - c;
    case GL_SRC_ALPHA: case GL_DST_ALPHA: return a;
    default: return 255 - a; // GL_ONE_MINUS_SRC_ALPHA, GL_ONE_MINUS_DST_ALPHA
    }
}
// Channel k of src * sfactor + dst * dfactor, 8-bit units, clamped.
double blend(int sf, int df, int k, const Color &src, const Color &dst) {
    const double v =
        (src[k] * factor(sf, dst[k], dst.a) + dst[k] * factor(df, src[k], src.a)) / 255.0;
    return std::clamp(v, 0.0, 255.0);
}
} // namespace

BlendedScene::BlendedScene(std::shared_ptr<const Scene> first, std::shared_ptr<const Scene> second,
                           int sfactor, int dfactor, int same_as)
    : first_(std::move(first)), second_(std::move(second)), sfactor_(sfactor), dfactor_(dfactor),
      same_as_(same_as) {
    if (!source_factor_modelled(sfactor) || !destination_factor_modelled(dfactor))
        throw std::invalid_argument("reference: glBlendFunc(" + token_name(sfactor) + ", " +
                                    token_name(dfactor) + ") is not modelled");
}

Color BlendedScene::ideal(int x, int y) const {
    Color v = first_->ideal(x, y);
    if (first_->ideal_shape(x, y) == same_as_) {
        // The first pass stored bytes: the correctly rounded ones.
        const Color dst = glm::roundEven(glm::clamp(v, 0.0, 255.0)), src = second_->ideal(x, y);
        for (int k = 0; k < 4; ++k)
            v[k] = blend(sfactor_, dfactor_, k, src, dst);
    }
    for (int k = 0; k < 4; ++k)
        if (!second_->color_mask()[k]) v[k] = first_->clear_color()[k];
    return v;
}

ColorRange BlendedScene::bounds(int x, int y) const {
    std::vector<Scene::Candidate> candidates;
    ColorRange r{Color(HUGE_VAL), Color(-HUGE_VAL)};
    if (!first_->candidates(x, y, candidates)) {
        r = {Color(-kFramebufferRounding), Color(255 + kFramebufferRounding)};
    } else {
        const ColorRange src = second_->bounds(x, y);
        const int products = (sfactor_ != GL_ZERO && sfactor_ != GL_ONE) +
                             (dfactor_ != GL_ZERO && dfactor_ != GL_ONE);
        const double slack = products * kTexEnvProductRounding + kFramebufferRounding;
        for (const Scene::Candidate &c : candidates) {
            if (c.shape != same_as_) { // the depth test fails there: the first pass stays
                include(r, c.range);
                continue;
            }
            // The stored bytes the first pass may have left, and every corner of the box.
            ColorRange dst;
            for (int k = 0; k < 4; ++k) {
                dst.lo[k] = std::ceil(std::max(c.range.lo[k], 0.0) - 1e-9);
                dst.hi[k] = std::floor(std::min(c.range.hi[k], 255.0) + 1e-9);
            }
            ColorRange b{Color(HUGE_VAL), Color(-HUGE_VAL)};
            for (int corner = 0; corner < 16; ++corner) {
                Color s, d;
                for (int k = 0; k < 4; ++k) {
                    s[k] = std::clamp(corner & 1 ? src.hi[k] : src.lo[k], 0.0, 255.0);
                    d[k] = corner & 4 ? dst.hi[k] : dst.lo[k];
                }
                // Alpha has its own corner bits (2, 8) so colour and alpha vary independently.
                s.a = std::clamp(corner & 2 ? src.hi.a : src.lo.a, 0.0, 255.0);
                d.a = corner & 8 ? dst.hi.a : dst.lo.a;
                for (int k = 0; k < 4; ++k) {
                    const double v = blend(sfactor_, dfactor_, k, s, d);
                    b.lo[k] = std::min(b.lo[k], v);
                    b.hi[k] = std::max(b.hi[k], v);
                }
            }
            include(r, widened(b, slack));
        }
    }
    const ColorRange cleared =
        widened(float_color_range(first_->clear_color()), kFramebufferRounding);
    for (int k = 0; k < 4; ++k)
        if (!second_->color_mask()[k]) r.lo[k] = cleared.lo[k], r.hi[k] = cleared.hi[k];
    return r;
}

std::string BlendedScene::describe(int x, int y) const {
    return "first pass: " + first_->describe(x, y) + "; then, where it shows shape " +
           std::to_string(same_as_) + " (glDepthFunc(GL_EQUAL)), blended with glBlendFunc(" +
           token_name(sfactor_) + ", " + token_name(dfactor_) + "): " + second_->describe(x, y);
}

} // namespace gt::ref
