#include "filter.hpp"

#include "gl_tokens.hpp"
#include "precision.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

namespace gt::ref {

bool is_mipmapped(int min_filter) {
    return min_filter != GL_NEAREST && min_filter != GL_LINEAR;
}
int level_filter(int min_filter) {
    return (min_filter == GL_LINEAR || min_filter == GL_LINEAR_MIPMAP_NEAREST ||
            min_filter == GL_LINEAR_MIPMAP_LINEAR)
               ? GL_LINEAR
               : GL_NEAREST;
}
bool linear_between_levels(int min_filter) {
    return min_filter == GL_NEAREST_MIPMAP_LINEAR || min_filter == GL_LINEAR_MIPMAP_LINEAR;
}

namespace {
glm::ivec3 level_size(const Level &l) {
    return {l.width, l.height, l.depth};
}
std::string size_text(glm::ivec3 s, int dims) {
    std::string t = std::to_string(s.x);
    for (int a = 1; a < dims; ++a)
        t += "x" + std::to_string(a == 1 ? s.y : s.z);
    return t;
}
} // namespace

Color border_as_texel(int base_format, const Color &b) {
    switch (base_format) {
    case GL_LUMINANCE:
        return {b.r, b.r, b.r, 255};
    case GL_LUMINANCE_ALPHA:
        return {b.r, b.r, b.r, b.a};
    case GL_ALPHA:
        return {0, 0, 0, b.a};
    case GL_INTENSITY:
        return {b.r, b.r, b.r, b.r};
    case GL_RGB:
        return {b.r, b.g, b.b, 255};
    default:
        return b;
    }
}

Sampler with_texel_border(const Texture &tex, Sampler smp) {
    smp.border = border_as_texel(tex.base_format, smp.border);
    return smp;
}

namespace {
// with_texel_border's sampler without the copy where the border is already the texel's (every
// GL_RGBA texture): smp itself, else scratch holding the copy. The same values either way
// (bit for bit: compared as bytes). The bounds take it per pixel, and copying a sampler whose
// border was just written in unaligned halves stalls the loads that copy it.
const Sampler &texel_border_sampler(const Texture &tex, const Sampler &smp, Sampler &scratch) {
    const Color b = border_as_texel(tex.base_format, smp.border);
    if (std::memcmp(&b, &smp.border, sizeof b) == 0) return smp;
    scratch = smp;
    scratch.border = b;
    return scratch;
}
} // namespace

int last_mip_level(const Texture &tex, const Sampler &smp) {
    const glm::ivec3 size = level_size(tex.level(smp.base_level));
    const int largest = std::max({size.x, size.y, size.z});
    int p = smp.base_level;
    for (int s = largest; s > 1; s /= 2)
        ++p; // floor(log2(largest))
    return std::min(p, smp.max_level);
}

void check_complete(const Texture &tex, const Sampler &smp) {
    const bool known_min =
        smp.min_filter == GL_NEAREST || smp.min_filter == GL_LINEAR ||
        smp.min_filter == GL_NEAREST_MIPMAP_NEAREST || smp.min_filter == GL_LINEAR_MIPMAP_NEAREST ||
        smp.min_filter == GL_NEAREST_MIPMAP_LINEAR || smp.min_filter == GL_LINEAR_MIPMAP_LINEAR;
    if (!known_min)
        throw std::invalid_argument("reference: min filter " + token_name(smp.min_filter) +
                                    " is not one of the six of GL_TEXTURE_MIN_FILTER");
    if (smp.mag_filter != GL_NEAREST && smp.mag_filter != GL_LINEAR)
        throw std::invalid_argument("reference: mag filter " + token_name(smp.mag_filter) +
                                    " is not GL_NEAREST or GL_LINEAR");
    if (smp.min_lod > smp.max_lod)
        throw std::invalid_argument("reference: GL_TEXTURE_MIN_LOD " + std::to_string(smp.min_lod) +
                                    " > GL_TEXTURE_MAX_LOD " + std::to_string(smp.max_lod) +
                                    ": GL leaves lambda undefined");
    // GL 2.1 section 3.8.10. GL itself draws an incomplete texture as if texturing were
    // disabled on its unit; the reference refuses it instead, naming the level: a demo that
    // meant to texture must not pass by drawing untextured geometry.
    bool base_image = smp.base_level >= 0 && smp.base_level < tex.level_count();
    for (const auto &face : tex.faces)
        base_image = base_image && face[smp.base_level].has_image();
    if (!base_image)
        throw std::invalid_argument("texture incomplete: no image at base level " +
                                    std::to_string(smp.base_level));
    if (!is_mipmapped(smp.min_filter)) return;
    const int dims = tex.dimensions();
    const glm::ivec3 base = level_size(tex.level(smp.base_level));
    for (int l = smp.base_level + 1; l <= last_mip_level(tex, smp); ++l) {
        const int shift = l - smp.base_level;
        const glm::ivec3 want = glm::max(glm::ivec3(1), base >> shift);
        if (l >= tex.level_count())
            throw std::invalid_argument(
                "texture incomplete: min filter " + token_name(smp.min_filter) + " needs level " +
                std::to_string(l) + " (" + size_text(want, dims) + "), the texture has " +
                std::to_string(tex.level_count()) + " levels");
        for (const auto &face : tex.faces)
            if (!face[l].has_image())
                throw std::invalid_argument("texture incomplete: min filter " +
                                            token_name(smp.min_filter) + " needs level " +
                                            std::to_string(l) + " (" + size_text(want, dims) +
                                            "), which has no image");
        for (const auto &face : tex.faces)
            if (level_size(face[l]) != want)
                throw std::invalid_argument("texture incomplete: level " + std::to_string(l) +
                                            " is " + size_text(level_size(face[l]), dims) +
                                            ", mipmapping needs " + size_text(want, dims));
    }
}

// Nearest level for x = level_base + lambda: ceil(x + 1/2) - 1 (GL 2.1 eq. 3.19), clamped to
// [level_base, q]. round_up picks the other rounding at exact .5, which the spec allows too.
static int nearest_level(double x, int base, int q, bool round_up) {
    const double d = round_up ? std::floor(x + 0.5) : std::ceil(x + 0.5) - 1;
    return static_cast<int>(std::clamp(d, static_cast<double>(base), static_cast<double>(q)));
}

LevelChoice choose_levels(const Texture &tex, const Sampler &smp, double lambda) {
    const int base = smp.base_level;
    if (lambda <= magnification_switch(smp)) return {smp.mag_filter, base, base, 0};
    const int filter = level_filter(smp.min_filter);
    if (!is_mipmapped(smp.min_filter)) return {filter, base, base, 0};
    const int q = last_mip_level(tex, smp);
    const double x = base + lambda;
    if (!linear_between_levels(smp.min_filter)) {
        const int d = nearest_level(x, base, q, false);
        return {filter, d, d, 0};
    }
    if (x >= q) return {filter, q, q, 0};
    const int d1 = static_cast<int>(std::floor(x));
    return {filter, d1, d1 + 1, x - d1};
}

namespace {
// A NaN coordinate or lambda: a cube map's r = 0 (every face ties, table 3.21 divides by 0) or
// a sphere map's singular reflection (texgen.hpp). GL 2.1 section 2.1.1 leaves a division by
// zero's result unspecified; Mesa turns it into some texel position. So any texel of any level
// the min and mag filters may read, or the border colour, conforms: their hull.
bool undefined_lookup(glm::dvec3 str, int dims, double lambda_lo, double lambda_hi) {
    bool nan = std::isnan(lambda_lo) || std::isnan(lambda_hi);
    for (int a = 0; a < dims; ++a)
        nan = nan || std::isnan(str[a]);
    return nan;
}
ColorRange hull_of_levels(const Texture &tex, const Sampler &smp, int face) {
    const int last = is_mipmapped(smp.min_filter) ? last_mip_level(tex, smp) : smp.base_level;
    ColorRange r{Color(HUGE_VAL), Color(-HUGE_VAL)};
    for (int l = smp.base_level; l <= last; ++l)
        for (const Texel &t : tex.level(l, face).texels)
            include(r, Color(t));
    const int wraps[3] = {smp.wrap_s, smp.wrap_t, smp.wrap_r};
    for (int a = 0; a < tex.dimensions(); ++a)
        if (wraps[a] == GL_CLAMP_TO_BORDER || wraps[a] == GL_CLAMP) {
            ColorRange b{smp.border, smp.border};
            for (int k = 0; k < 4; ++k) {
                b.lo[k] -= float_color_latitude(smp.border[k]);
                b.hi[k] += float_color_latitude(smp.border[k]);
            }
            include(r, b);
        }
    return r;
}
} // namespace

Color sample_lod(const Texture &tex, const Sampler &sampler, int face, glm::dvec3 str,
                 double lambda) {
    const Sampler smp = with_texel_border(tex, sampler);
    if (undefined_lookup(str, tex.dimensions(), lambda, lambda)) {
        // No value is the spec's: the middle of the conforming ones keeps the verifier's fast
        // path (a byte within 0.5 of the ideal passes) sound.
        const ColorRange h = hull_of_levels(tex, smp, face);
        return (h.lo + h.hi) * 0.5;
    }
    const LevelChoice c = choose_levels(tex, smp, lambda);
    const int dims = tex.dimensions();
    const Color a = filter_level(tex.level(c.level_a, face), smp, dims, c.filter, str);
    if (c.weight_b == 0) return a;
    const Color b = filter_level(tex.level(c.level_b, face), smp, dims, c.filter, str);
    return (1 - c.weight_b) * a + c.weight_b * b;
}

ColorRange sample_lod_range_unrounded(const Texture &tex, const Sampler &sampler, int face,
                                      glm::dvec3 str, double lambda_lo, double lambda_hi,
                                      glm::dvec3 coord_error) {
    Sampler scratch;
    const Sampler &smp = texel_border_sampler(tex, sampler, scratch);
    const int dims = tex.dimensions(), base = smp.base_level;
    if (undefined_lookup(str, dims, lambda_lo, lambda_hi)) return hull_of_levels(tex, smp, face);
    const double c = magnification_switch(smp);
    ColorRange r{Color(HUGE_VAL), Color(-HUGE_VAL)};
    // Each (level, filter) once: the mag filter's level is often the first min level, and each
    // pair of levels shares one with the next pair. A copy of a computed value: the same bits.
    constexpr int kCached = 32;
    ColorRange cached[2][kCached];
    bool have[2][kCached] = {};
    auto level_range = [&](int level, int filter) {
        const int f = filter == GL_LINEAR;
        if (level < 0 || level >= kCached)
            return filter_level_range(tex.level(level, face), smp, dims, filter, str, coord_error);
        if (!have[f][level]) {
            cached[f][level] =
                filter_level_range(tex.level(level, face), smp, dims, filter, str, coord_error);
            have[f][level] = true;
        }
        return cached[f][level];
    };
    if (lambda_lo <= c) {
        include(r, widened(level_range(base, smp.mag_filter), filter_arithmetic(smp.mag_filter)));
    }
    // GL 2.1 switches to the min filter above c, 0.5 for LINEAR with NEAREST_MIPMAP_*; Mesa's
    // samplers (llvmpipe and softpipe, measured by the differential test) switch above 0 for
    // every pair. Either switch point is accepted: the min filter may apply above 0.
    const double min_switch = 0.0;
    if (lambda_hi <= min_switch) return r;
    const double lo = std::max(lambda_lo, min_switch); // minified: lambda in (0, lambda_hi]
    const int filter = level_filter(smp.min_filter);
    const double arithmetic = filter_arithmetic(filter);
    if (!is_mipmapped(smp.min_filter)) {
        include(r, widened(level_range(base, filter), arithmetic));
        return r;
    }
    const int q = last_mip_level(tex, smp);
    const double x_lo = base + lo, x_hi = base + lambda_hi;
    if (!linear_between_levels(smp.min_filter)) {
        const int d_lo = nearest_level(x_lo, base, q, false);
        const int d_hi = nearest_level(x_hi, base, q, true);
        for (int d = d_lo; d <= d_hi; ++d)
            include(r, widened(level_range(d, filter), arithmetic));
        return r;
    }
    // Between levels d and d + 1 the result is (1 - tau) a + tau b with tau = x - d: linear in
    // tau, a and b, so over tau in [tau0, tau1] its extremes lie at the ends with a and b at
    // their extremes. tau itself may be off by kLodPrecision, already inside [x_lo, x_hi].
    const double slack = arithmetic + kMipLerpArithmetic;
    for (int d = static_cast<int>(std::floor(x_lo)); d <= static_cast<int>(std::floor(x_hi)); ++d) {
        if (d >= q) {
            include(r, widened(level_range(q, filter), arithmetic));
            break;
        }
        const double tau0 = std::clamp(x_lo - d, 0.0, 1.0), tau1 = std::clamp(x_hi - d, 0.0, 1.0);
        const ColorRange a = level_range(d, filter), b = level_range(d + 1, filter);
        ColorRange seg{glm::min((1 - tau0) * a.lo + tau0 * b.lo, (1 - tau1) * a.lo + tau1 * b.lo),
                       glm::max((1 - tau0) * a.hi + tau0 * b.hi, (1 - tau1) * a.hi + tau1 * b.hi)};
        include(r, widened(seg, slack));
    }
    return r;
}

ColorRange sample_lod_range(const Texture &tex, const Sampler &smp, int face, glm::dvec3 str,
                            double lambda_lo, double lambda_hi, glm::dvec3 coord_error) {
    return widened(
        sample_lod_range_unrounded(tex, smp, face, str, lambda_lo, lambda_hi, coord_error),
        kFramebufferRounding);
}

} // namespace gt::ref
