#include "blend.hpp"

#include "gl_tokens.hpp"
#include "precision.hpp"
#include "raster.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace gt::ref {

double blend_factor(int factor, int c, const Color &src, const Color &dst) {
    switch (factor) {
    case GL_ZERO:
        return 0.0;
    case GL_ONE:
        return 1.0;
    case GL_SRC_COLOR:
        return src[c] / 255.0;
    case GL_ONE_MINUS_SRC_COLOR:
        return 1.0 - src[c] / 255.0;
    case GL_DST_COLOR:
        return dst[c] / 255.0;
    case GL_ONE_MINUS_DST_COLOR:
        return 1.0 - dst[c] / 255.0;
    case GL_SRC_ALPHA:
        return src.a / 255.0;
    case GL_ONE_MINUS_SRC_ALPHA:
        return 1.0 - src.a / 255.0;
    case GL_DST_ALPHA:
        return dst.a / 255.0;
    case GL_ONE_MINUS_DST_ALPHA:
        return 1.0 - dst.a / 255.0;
    default:
        throw std::invalid_argument("reference: blend factor " + token_name(factor) +
                                    " is not supported");
    }
}

Color blend(const FragmentOps &ops, const Color &src, const Color &dst) {
    Color out;
    for (int c = 0; c < 4; ++c)
        out[c] = std::clamp(src[c] * blend_factor(ops.src_factor, c, src, dst) +
                                dst[c] * blend_factor(ops.dst_factor, c, src, dst),
                            0.0, 255.0);
    return out;
}

namespace {
// The bytes a variable in [lo, hi] (integers) may take, or, for a wide range, the points
// where a function at most quadratic in it (Cs * SRC_COLOR) has its extremes: the ends and
// the integers beside the vertex 127.5. At most 9 points, in a fixed array: blend_range runs
// per fragment and pixel, where a heap allocation would cost more than the arithmetic.
struct SamplePoints {
    double v[9];
    int n = 0;
    const double *begin() const { return v; }
    const double *end() const { return v + n; }
};
SamplePoints sample_points(double lo, double hi) {
    SamplePoints p;
    if (hi - lo <= 8) {
        for (double b = lo; b <= hi; ++b)
            p.v[p.n++] = b;
    } else {
        p.v[p.n++] = lo, p.v[p.n++] = hi;
        for (double b : {127.0, 128.0})
            if (b > lo && b < hi) p.v[p.n++] = b;
    }
    return p;
}
SamplePoints one_point(double v) {
    SamplePoints p;
    p.v[p.n++] = v;
    return p;
}
bool uses(int factor, int a, int b) {
    return factor == a || factor == b;
}
// A factor that, for colour channels, depends on the alphas only (not on src[c] or dst[c]).
bool fixed_by_alphas(int factor) {
    return factor == GL_ZERO || factor == GL_ONE || factor == GL_SRC_ALPHA ||
           factor == GL_ONE_MINUS_SRC_ALPHA || factor == GL_DST_ALPHA ||
           factor == GL_ONE_MINUS_DST_ALPHA;
}
bool integral(double v) {
    return v == std::floor(v);
}
} // namespace

ColorRange blend_range(const FragmentOps &ops, const ColorRange &s, const ColorRange &d) {
    // softpipe blends in float32: a few roundings of half an ulp of 255 each; we allow 4.
    const double float_slack = 4 * kFloatColorLatitudeMax;
    // Channel c depends on src[c], dst[c], and on src.a and dst.a only where a factor reads
    // them (for alpha, src.a and dst.a are src[c] and dst[c]): the other alpha is held at its
    // low end, which no factor then reads.
    const int sf = ops.src_factor, df = ops.dst_factor;
    const bool src_alpha = uses(sf, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) ||
                           uses(df, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    const bool dst_alpha = uses(sf, GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA) ||
                           uses(df, GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA);
    const SamplePoints sas = src_alpha ? sample_points(s.lo.a, s.hi.a) : one_point(s.lo.a);
    const SamplePoints das = dst_alpha ? sample_points(d.lo.a, d.hi.a) : one_point(d.lo.a);
    ColorRange out{Color(HUGE_VAL), Color(-HUGE_VAL)};
    const double base = kFramebufferRounding + float_slack;
    for (int c = 0; c < 4; ++c) {
        const SamplePoints svs = sample_points(s.lo[c], s.hi[c]);
        const SamplePoints dvs = sample_points(d.lo[c], d.hi[c]);
        if (c < 3 && fixed_by_alphas(sf) && fixed_by_alphas(df)) {
            // For given alphas each product is a constant factor times one byte, p1 = sv S and
            // p2 = dv D with S, D >= 0: v = clamp(p1 + p2) grows with sv and dv, and whether
            // p1 (p2) is fractional depends on sv (dv) alone. So over all pairs, the lowest
            // v - slack is the lower of v at the lowest pair minus the slack there and v at
            // the lowest fractional sv and dv minus the larger slack (the highest alike):
            // exactly what trying every pair gives, in |svs| + |dvs| steps instead of their
            // product.
            for (double sa : sas)
                for (double da : das) {
                    Color src(0.0), dst(0.0);
                    src.a = sa, dst.a = da;
                    const double S = blend_factor(sf, c, src, dst),
                                 D = blend_factor(df, c, src, dst);
                    double s_lo = HUGE_VAL, s_hi = -HUGE_VAL, d_lo = HUGE_VAL, d_hi = -HUGE_VAL;
                    double sf_lo = HUGE_VAL, sf_hi = -HUGE_VAL, df_lo = HUGE_VAL, df_hi = -HUGE_VAL;
                    for (double sv : svs) {
                        s_lo = std::min(s_lo, sv), s_hi = std::max(s_hi, sv);
                        if (!integral(sv * S))
                            sf_lo = std::min(sf_lo, sv), sf_hi = std::max(sf_hi, sv);
                    }
                    for (double dv : dvs) {
                        d_lo = std::min(d_lo, dv), d_hi = std::max(d_hi, dv);
                        if (!integral(dv * D))
                            df_lo = std::min(df_lo, dv), df_hi = std::max(df_hi, dv);
                    }
                    auto value = [&](double sv, double dv) {
                        return std::clamp(sv * S + dv * D, 0.0, 255.0);
                    };
                    auto slack = [&](double sv, double dv) {
                        return base +
                               (!integral(sv * S) && !integral(dv * D) ? kBlendArithmetic : 0.0);
                    };
                    out.lo[c] = std::min(out.lo[c], value(s_lo, d_lo) - slack(s_lo, d_lo));
                    out.hi[c] = std::max(out.hi[c], value(s_hi, d_hi) + slack(s_hi, d_hi));
                    if (sf_lo <= sf_hi && df_lo <= df_hi) { // some pair with both fractional
                        out.lo[c] =
                            std::min(out.lo[c], value(sf_lo, df_lo) - base - kBlendArithmetic);
                        out.hi[c] =
                            std::max(out.hi[c], value(sf_hi, df_hi) + base + kBlendArithmetic);
                    }
                }
            continue;
        }
        for (double sv : svs)
            for (double sa : c == 3 ? one_point(sv) : sas)
                for (double dv : dvs)
                    for (double da : c == 3 ? one_point(dv) : das) {
                        Color src(0.0), dst(0.0);
                        src[c] = sv, src.a = sa, dst[c] = dv, dst.a = da;
                        const double p1 = sv * blend_factor(sf, c, src, dst);
                        const double p2 = dv * blend_factor(df, c, src, dst);
                        const double v = std::clamp(p1 + p2, 0.0, 255.0);
                        // Two rounded products: one rounding more than the final one.
                        const double slack =
                            kFramebufferRounding + float_slack +
                            (!integral(p1) && !integral(p2) ? kBlendArithmetic : 0.0);
                        out.lo[c] = std::min(out.lo[c], v - slack);
                        out.hi[c] = std::max(out.hi[c], v + slack);
                    }
    }
    return out;
}

ColorRange fixed_point_bytes(const ColorRange &v, double float_roundings) {
    ColorRange b;
    for (int c = 0; c < 4; ++c) {
        const double lo = std::clamp(v.lo[c], 0.0, 255.0), hi = std::clamp(v.hi[c], 0.0, 255.0);
        b.lo[c] = std::ceil(lo - kFramebufferRounding - float_roundings * float_color_latitude(lo));
        b.hi[c] =
            std::floor(hi + kFramebufferRounding + float_roundings * float_color_latitude(hi));
        b.lo[c] = std::clamp(b.lo[c], 0.0, 255.0);
        b.hi[c] = std::clamp(b.hi[c], 0.0, 255.0);
    }
    return b;
}

namespace {
bool compare(int func, double a, double ref) {
    switch (func) {
    case GL_NEVER:
        return false;
    case GL_LESS:
        return a < ref;
    case GL_EQUAL:
        return a == ref;
    case GL_LEQUAL:
        return a <= ref;
    case GL_GREATER:
        return a > ref;
    case GL_NOTEQUAL:
        return a != ref;
    case GL_GEQUAL:
        return a >= ref;
    case GL_ALWAYS:
        return true;
    default:
        throw std::invalid_argument("reference: alpha function " + token_name(func) +
                                    " is not a comparison");
    }
}
// glAlphaFunc's ref as the bytes it may become (clamped to [0, 1], then 2.14.9).
void ref_bytes(const FragmentOps &ops, double &lo, double &hi) {
    const double r = std::clamp(ops.alpha_ref, 0.0, 1.0) * 255.0;
    const ColorRange b = fixed_point_bytes({Color(r), Color(r)});
    lo = b.lo.a, hi = b.hi.a;
}
} // namespace

void alpha_test_outcomes(const FragmentOps &ops, double alo, double ahi, bool &may_pass,
                         bool &may_fail) {
    if (!ops.alpha_test) {
        may_pass = true, may_fail = false;
        return;
    }
    double rlo = 0, rhi = 0;
    ref_bytes(ops, rlo, rhi);
    may_pass = may_fail = false;
    for (double a = alo; a <= ahi; ++a)
        for (double r = rlo; r <= rhi; ++r)
            (compare(ops.alpha_func, a, r) ? may_pass : may_fail) = true;
}

bool alpha_test_ideal(const FragmentOps &ops, double alpha) {
    if (!ops.alpha_test) return true;
    return compare(ops.alpha_func, std::round(alpha),
                   std::round(std::clamp(ops.alpha_ref, 0.0, 1.0) * 255.0));
}

DrawPixelsLayer::DrawPixelsLayer(double xrp, double yrp, double zoom_x, double zoom_y, int width,
                                 int height, int type, const void *pixels, int row_length,
                                 int skip_pixels, int skip_rows)
    : xrp_(xrp), yrp_(yrp), zx_(zoom_x), zy_(zoom_y), width_(width), height_(height), type_(type) {
    if (!(zoom_x > 0) || !(zoom_y > 0))
        throw std::invalid_argument("reference: glPixelZoom must be positive here");
    if (type != GL_BYTE && type != GL_UNSIGNED_BYTE)
        throw std::invalid_argument("reference: glDrawPixels type " + token_name(type) +
                                    " is not GL_BYTE or GL_UNSIGNED_BYTE");
    if (width <= 0 || height <= 0 || !pixels)
        throw std::invalid_argument("reference: glDrawPixels needs a non-empty image");
    const int row = row_length > 0 ? row_length : width;
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) {
            const size_t at = (static_cast<size_t>(j + skip_rows) * row + i + skip_pixels) * 4;
            Color ideal, lo, hi;
            for (int c = 0; c < 4; ++c) {
                if (type == GL_UNSIGNED_BYTE) {
                    const double v = static_cast<const unsigned char *>(pixels)[at + c];
                    ideal[c] = lo[c] = hi[c] = v; // c / 255, exact in 8-bit units
                } else {
                    const int b = static_cast<const signed char *>(pixels)[at + c];
                    // GL 4.2+ max(c / 127, -1) and GL 2.1 (2c + 1) / 255, then the clamp to
                    // [0, 1] of the pixel path's final colour.
                    const double later = std::clamp(std::max(b / 127.0, -1.0), 0.0, 1.0) * 255,
                                 gl21 = std::clamp((2.0 * b + 1) / 255.0, 0.0, 1.0) * 255;
                    ideal[c] = later;
                    lo[c] = std::min(later, gl21);
                    hi[c] = std::max(later, gl21);
                }
                lo[c] -= kDrawPixelsFloatRoundings * float_color_latitude(lo[c]);
                hi[c] += kDrawPixelsFloatRoundings * float_color_latitude(hi[c]);
            }
            ideal_.push_back(ideal);
            group_.push_back({lo, hi});
        }
}

bool DrawPixelsLayer::ideal(int x, int y, Color &color, double &depth) const {
    depth = 0.0; // the raster position's z; these demos draw pixels without depth test
    const int i = static_cast<int>(std::floor((x + 0.5 - xrp_) / zx_)),
              j = static_cast<int>(std::floor((y + 0.5 - yrp_) / zy_));
    if (i < 0 || j < 0 || i >= width_ || j >= height_) return false;
    color = ideal_[static_cast<size_t>(j) * width_ + i];
    return true;
}

void DrawPixelsLayer::candidates(int x, int y, std::vector<CanvasFragment> &out,
                                 bool &may_be_absent) const {
    const double s = kSnapPerAxis;
    const int i0 = static_cast<int>(std::floor((x + 0.5 - xrp_ - s) / zx_)),
              i1 = static_cast<int>(std::floor((x + 0.5 - xrp_ + s) / zx_)),
              j0 = static_cast<int>(std::floor((y + 0.5 - yrp_ - s) / zy_)),
              j1 = static_cast<int>(std::floor((y + 0.5 - yrp_ + s) / zy_));
    may_be_absent = false;
    for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
            if (i < 0 || j < 0 || i >= width_ || j >= height_)
                may_be_absent = true;
            else
                out.push_back({group_[static_cast<size_t>(j) * width_ + i], 0.0});
        }
}

std::string DrawPixelsLayer::describe(int x, int y) const {
    char s[160];
    const int i = static_cast<int>(std::floor((x + 0.5 - xrp_) / zx_)),
              j = static_cast<int>(std::floor((y + 0.5 - yrp_) / zy_));
    std::snprintf(s, sizeof s, "glDrawPixels %dx%d %s at (%g, %g), zoom (%g, %g), pixel (%d, %d)",
                  width_, height_, token_name(type_).c_str(), xrp_, yrp_, zx_, zy_, i, j);
    return s;
}

bool depth_passes(int func, double z, double stored) {
    switch (func) {
    case GL_NEVER:
        return false;
    case GL_LESS:
        return z < stored;
    case GL_EQUAL:
        return z == stored;
    case GL_LEQUAL:
        return z <= stored;
    case GL_GREATER:
        return z > stored;
    case GL_NOTEQUAL:
        return z != stored;
    case GL_GEQUAL:
        return z >= stored;
    case GL_ALWAYS:
        return true;
    default:
        throw std::invalid_argument("reference: depth function " + token_name(func) +
                                    " is not a comparison");
    }
}

Color Canvas::ideal(int x, int y) const {
    Color cur = clear_;
    double stored = 1.0; // glClearDepth's default
    for (const auto &layer : layers_) {
        Color src;
        double z = 0;
        if (!layer->ideal(x, y, src, z)) continue;
        const FragmentOps &o = layer->ops;
        // Source and destination are fixed-point (4.1.8): the correctly rounded bytes.
        src = glm::round(glm::clamp(src, 0.0, 255.0));
        if (!alpha_test_ideal(o, src.a)) continue;
        if (o.depth_test && !depth_passes(o.depth_func, z, stored)) continue;
        const Color dst = glm::round(glm::clamp(cur, 0.0, 255.0));
        const double keep = cur.a;
        cur = o.blend ? blend(o, src, dst) : src;
        if (!o.write_alpha) cur.a = keep;
        if (o.depth_test && o.depth_mask) stored = z;
    }
    return cur;
}

namespace {
// One state a pixel may be in: the bytes its colour may hold, and its depth.
struct Alternative {
    ColorRange bytes;
    double depth;
};
void add_alternative(std::vector<Alternative> &v, const ColorRange &bytes, double depth) {
    for (Alternative &a : v)
        if (a.depth == depth) {
            include(a.bytes, bytes);
            return;
        }
    v.push_back({bytes, depth});
}
ColorRange to_bytes(ColorRange r) {
    for (int c = 0; c < 4; ++c) {
        r.lo[c] = std::clamp(std::ceil(r.lo[c]), 0.0, 255.0);
        r.hi[c] = std::clamp(std::floor(r.hi[c]), 0.0, 255.0);
    }
    return r;
}
} // namespace

ColorRange Canvas::bounds(int x, int y) const {
    std::vector<Alternative> state{{fixed_point_bytes({clear_, clear_}), 1.0}}, next;
    std::vector<CanvasFragment> frags;
    for (const auto &layer : layers_) {
        frags.clear();
        bool absent = false;
        layer->candidates(x, y, frags, absent);
        if (frags.empty()) continue;
        const FragmentOps &o = layer->ops;
        next.clear();
        for (const Alternative &alt : state) {
            if (absent) add_alternative(next, alt.bytes, alt.depth);
            for (const CanvasFragment &f : frags) {
                const ColorRange src = fixed_point_bytes(f.color);
                bool may_pass = false, may_fail = false;
                alpha_test_outcomes(o, src.lo.a, src.hi.a, may_pass, may_fail);
                if (o.depth_test && may_pass) {
                    const bool pass = depth_passes(o.depth_func, f.depth, alt.depth);
                    // Near the stored depth the comparison may come out either way.
                    const bool either = std::abs(f.depth - alt.depth) <= kDepthLatitude &&
                                        o.depth_func != GL_ALWAYS && o.depth_func != GL_NEVER;
                    if (!pass && !either) may_pass = false;
                    if (!pass || either) may_fail = true;
                }
                if (may_fail) add_alternative(next, alt.bytes, alt.depth);
                if (!may_pass) continue;
                ColorRange out = to_bytes(o.blend ? blend_range(o, src, alt.bytes) : src);
                if (!o.write_alpha) out.lo.a = alt.bytes.lo.a, out.hi.a = alt.bytes.hi.a;
                add_alternative(next, out, o.depth_test && o.depth_mask ? f.depth : alt.depth);
            }
        }
        state.swap(next);
    }
    ColorRange r = state.front().bytes;
    for (const Alternative &a : state)
        include(r, a.bytes);
    return r;
}

std::string Canvas::describe(int x, int y) const {
    std::string d = "clear colour " + describe_color(clear_);
    for (const auto &layer : layers_) {
        std::vector<CanvasFragment> frags;
        bool absent = false;
        layer->candidates(x, y, frags, absent);
        if (frags.empty()) continue;
        const FragmentOps &o = layer->ops;
        d += ", then " + layer->describe(x, y);
        if (o.alpha_test) {
            char a[64];
            std::snprintf(a, sizeof a, " alpha test %s %g", token_name(o.alpha_func).c_str(),
                          o.alpha_ref);
            d += a;
        }
        if (o.depth_test)
            d += " depth test " + token_name(o.depth_func) + (o.depth_mask ? "" : ", mask off");
        if (o.blend) d += " blended " + token_name(o.src_factor) + ", " + token_name(o.dst_factor);
    }
    return d;
}

} // namespace gt::ref
