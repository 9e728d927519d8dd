#include "quad_layer.hpp"

#include "filter.hpp"
#include "precision.hpp"
#include "texenv.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace gt::ref {

namespace {
constexpr int kQuadAttributes = 8; // colour, unit 0's (s, t, r, q)
constexpr int kCorner[2][3] = {{0, 1, 2}, {0, 2, 3}};
// Each triangle's edges on the quad's outline, as the vertex they lie opposite (its diagonal
// 0-2 is the other one).
constexpr int kOuter[2][2] = {{0, 2}, {0, 1}};
} // namespace

QuadLayer::QuadLayer(const RasterVertex v[4], const Viewport &viewport, const SceneUnit &unit)
    : unit_(unit) {
    if (unit_.enabled) {
        if (!unit_.texture) throw std::invalid_argument("quad: an enabled unit has no texture");
        check_complete(*unit_.texture, unit_.sampler);
    }
    for (int t = 0; t < 2; ++t) {
        const RasterVertex tv[3] = {v[kCorner[t][0]], v[kCorner[t][1]], v[kCorner[t][2]]};
        tris_[t].emplace(tv, kQuadAttributes, viewport, Interpolation::perspective);
    }
    lo_ = glm::dvec2(HUGE_VAL), hi_ = glm::dvec2(-HUGE_VAL);
    for (int k = 0; k < 4; ++k) {
        z_[k] = 0.5 * v[k].clip.z / v[k].clip.w + 0.5;
        const glm::dvec2 w = window_position(v[k].clip, viewport);
        lo_ = glm::min(lo_, w), hi_ = glm::max(hi_, w);
    }
}

double QuadLayer::depth(int t, glm::dvec2 p) const {
    double z = 0;
    for (int k = 0; k < 3; ++k)
        z += tris_[t]->barycentric(k, p) * z_[kCorner[t][k]];
    return z;
}

double QuadLayer::outline_distance(glm::dvec2 p) const {
    double d = HUGE_VAL;
    for (int t = 0; t < 2; ++t)
        for (int k : kOuter[t])
            d = std::min(d, tris_[t]->edge_distance(k, p));
    return d;
}

Color QuadLayer::shade(const Fragment &f) const {
    const Color primary(f.value[0], f.value[1], f.value[2], f.value[3]);
    if (!unit_.enabled) return primary;
    const Color texel = unit_texel(unit_, unit_coordinates(f, 0));
    return apply_texenv(unit_.env, unit_.texture->base_format, primary, texel, primary, &texel, 1);
}

ColorRange QuadLayer::shade_range(const Fragment &f) const {
    const Color primary(f.value[0], f.value[1], f.value[2], f.value[3]);
    Color slack(f.slack[0], f.slack[1], f.slack[2], f.slack[3]);
    for (int k = 0; k < 4; ++k) // glColor's float, as the scene grants it
        slack[k] += float_color_latitude(primary[k]) + 255.0 * float_color_latitude(primary[k] / 255.0);
    const ColorRange p{glm::clamp(primary - slack, 0.0, 255.0),
                       glm::clamp(primary + slack, 0.0, 255.0)};
    if (!unit_.enabled) return p;
    const ColorRange texel = unit_texel_range(unit_, unit_coordinates(f, 0));
    return apply_texenv_range(unit_.env, unit_.texture->base_format, p, texel, p, &texel, 1);
}

bool QuadLayer::ideal(int x, int y, Color &color, double &z) const {
    const glm::dvec2 p(x + 0.5, y + 0.5);
    if (p.x < lo_.x - 1 || p.y < lo_.y - 1 || p.x > hi_.x + 1 || p.y > hi_.y + 1) return false;
    for (int t = 0; t < 2; ++t)
        if (!tris_[t]->degenerate() && tris_[t]->covers(p)) {
            color = shade(tris_[t]->fragment(x, y));
            z = depth(t, p);
            return true;
        }
    return false;
}

void QuadLayer::candidates(int x, int y, std::vector<CanvasFragment> &out,
                           bool &may_be_absent) const {
    const glm::dvec2 p(x + 0.5, y + 0.5);
    may_be_absent = true;
    if (p.x < lo_.x - 1 || p.y < lo_.y - 1 || p.x > hi_.x + 1 || p.y > hi_.y + 1) return;
    bool covered = false;
    for (int t = 0; t < 2; ++t) {
        const RasterTriangle &tri = *tris_[t];
        if (tri.degenerate()) continue;
        const bool in = tri.covers(p);
        covered = covered || in;
        double near = HUGE_VAL;
        for (int k = 0; k < 3; ++k)
            near = std::min(near, tri.edge_distance(k, p));
        if (!in && near > kSnapDistance) continue;
        out.push_back({shade_range(tri.fragment(x, y)), depth(t, p)});
    }
    // Snapping may move the outline across a centre within kSnapDistance of it.
    may_be_absent = !covered || outline_distance(p) <= kSnapDistance;
}

std::string QuadLayer::describe(int x, int y) const {
    (void)x, (void)y;
    std::string d = "quad";
    if (unit_.enabled)
        d += " textured " + describe_texture(*unit_.texture, unit_.sampler) + ", " +
             describe_texenv(unit_.env);
    return d;
}

} // namespace gt::ref
