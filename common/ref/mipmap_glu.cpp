// GLU 9.0.2's gluBuild{1,2,3}DMipmaps (libutil/mipmap.c) for GL_UNSIGNED_BYTE, texel-exact,
// and the client images they work on (mipmap.hpp). GLU's arithmetic is transcribed operation
// by operation, in the same float/double types, because its truncations make every rounding
// visible in the bytes: no multiply-add here may be fused (GCC fuses by default where the
// target has FMA, e.g. aarch64).
#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#endif

#include "mipmap.hpp"

#include "gl_tokens.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <stdexcept>
#include <string>

namespace gt::ref {
namespace {

// ---- client images --------------------------------------------------------------------------

ClientImage blank_image(int width, int height, int depth, int components) {
    ClientImage img;
    img.width = width;
    img.height = height;
    img.depth = depth;
    img.components = components;
    img.bytes.assign(static_cast<size_t>(width) * height * depth * components, 0);
    return img;
}

// A byte of GLU's working buffer at a byte offset. GLU's box filter can address one texel past
// a row's (or the image's) end, always with weight 0 (see scale_box); such reads give 0
// here, which adds the same +0 to the sum.
int byte_at(const ClientImage &img, long offset) {
    return offset >= 0 && static_cast<size_t>(offset) < img.bytes.size()
               ? img.bytes[static_cast<size_t>(offset)]
               : 0;
}

// ---- GLU 2D: scale_internal_ubyte -----------------------------------------------------------

// The box [low, high) along one axis in GLU's split form: integer part and fraction, the
// fraction in (0, 1] at the high end (GLU carries only when it exceeds 1).
struct BoxEdge {
    int low_int = 0;
    float low_float = 0;
    int high_int = 0;
    float high_float = 0;
};

void advance(BoxEdge &e, int conv_int, float conv_float) {
    e.low_int = e.high_int;
    e.low_float = e.high_float;
    e.high_int += conv_int;
    e.high_float += conv_float;
    if (e.high_float > 1) {
        e.high_float -= 1.0;
        e.high_int++;
    }
}

// One output texel of scale_internal_ubyte: the four cases and the interior sum, in GLU's
// order of float operations. `left`/`right` walk the box's first and last column and, as in
// GLU, advance by one texel per row as well (they step by components inside the loop): only
// visible when a box spans three or more rows, which nearestPower never produces.
void scale_box(const ClientImage &in, const BoxEdge &x, const BoxEdge &y, float *totals) {
    const int comps = in.components;
    const long group = comps;
    const long ysize = static_cast<long>(in.width) * group;
    const long xindex = x.low_int * group;
    auto add = [&](long at, float weight) {
        for (int k = 0; k < comps; ++k)
            totals[k] += byte_at(in, at + k) * weight;
    };
    if (y.high_int > y.low_int && x.high_int > x.low_int) {
        float y_percent = 1 - y.low_float;
        long temp = xindex + y.low_int * ysize;
        float percent = y_percent * (1 - x.low_float);
        add(temp, percent);
        long left = temp;
        for (int l = x.low_int + 1; l < x.high_int; ++l) {
            temp += group;
            add(temp, y_percent);
        }
        temp += group;
        long right = temp;
        percent = y_percent * x.high_float;
        add(temp, percent);

        y_percent = y.high_float;
        percent = y_percent * (1 - x.low_float);
        temp = xindex + y.high_int * ysize;
        add(temp, percent);
        for (int l = x.low_int + 1; l < x.high_int; ++l) {
            temp += group;
            add(temp, y_percent);
        }
        temp += group;
        percent = y_percent * x.high_float;
        add(temp, percent);

        for (int m = y.low_int + 1; m < y.high_int; ++m) {
            left += ysize;
            right += ysize;
            for (int k = 0; k < comps; ++k, ++left, ++right)
                totals[k] +=
                    byte_at(in, left) * (1 - x.low_float) + byte_at(in, right) * x.high_float;
        }
    } else if (y.high_int > y.low_int) {
        const float x_percent = x.high_float - x.low_float;
        float percent = (1 - y.low_float) * x_percent;
        long temp = xindex + y.low_int * ysize;
        add(temp, percent);
        for (int m = y.low_int + 1; m < y.high_int; ++m) {
            temp += ysize;
            add(temp, x_percent);
        }
        percent = x_percent * y.high_float;
        temp += ysize;
        add(temp, percent);
    } else if (x.high_int > x.low_int) {
        const float y_percent = y.high_float - y.low_float;
        float percent = (1 - x.low_float) * y_percent;
        long temp = xindex + y.low_int * ysize;
        add(temp, percent);
        for (int l = x.low_int + 1; l < x.high_int; ++l) {
            temp += group;
            add(temp, y_percent);
        }
        temp += group;
        percent = y_percent * x.high_float;
        add(temp, percent);
    } else {
        const float percent = (y.high_float - y.low_float) * (x.high_float - x.low_float);
        add(xindex + y.low_int * ysize, percent);
    }
    // The texels wholly inside the box.
    long temp0 = xindex + group + (y.low_int + 1) * ysize;
    for (int m = y.low_int + 1; m < y.high_int; ++m) {
        long temp = temp0;
        for (int l = x.low_int + 1; l < x.high_int; ++l) {
            for (int k = 0; k < comps; ++k)
                totals[k] += byte_at(in, temp + k);
            temp += group;
        }
        temp0 += ysize;
    }
}

// ---- GLU 16-bit path (1D chains, 3D resampling) ---------------------------------------------

// fill_image / fillImage3D for GL_UNSIGNED_BYTE: each byte * 257.
std::vector<std::uint16_t> widen_to_16(const ClientImage &img) {
    std::vector<std::uint16_t> out(img.bytes.size());
    for (size_t k = 0; k < out.size(); ++k)
        out[k] = static_cast<std::uint16_t>(img.bytes[k] * 257);
    return out;
}

// One axis of GLU's float box (scale_internal / scaleInternal3D): the box around output texel
// `index`, conv = in/out. `i + 0.5` is a double in GLU, so the centre is rounded from double.
struct FloatBox {
    float low, high;
};

FloatBox float_box(int index, int size_in, int size_out) {
    const float conv = static_cast<float>(size_in) / size_out;
    const float half_conv = conv / 2;
    const float centre = static_cast<float>(conv * (index + 0.5));
    if (size_in > size_out) return {centre - half_conv, centre + half_conv};
    return {static_cast<float>(centre - 0.5), static_cast<float>(centre + 0.5)};
}

// The pieces [x, min(high, floor(x) + 1)) of a float box, with GLU's wrap-around indexing
// ((xint + size) % size: enlarging reaches one texel past each end and repeats).
template <typename Visit> void for_each_piece(FloatBox box, int size, Visit visit) {
    float x = box.low;
    int xint = static_cast<int>(std::floor(x));
    while (x < box.high) {
        const int index = (xint + size) % size;
        const float percent = box.high < xint + 1 ? box.high - x : xint + 1 - x;
        visit(index, percent);
        xint++;
        x = static_cast<float>(xint);
    }
}

// scale_internal (2D, 16-bit) with height 1 as gluBuild1DMipmaps uses it for every level, and
// scaleInternal3D: totals in float, (totals + 0.5) / volume in double, truncated.
std::vector<std::uint16_t> scale_16(const std::vector<std::uint16_t> &in, int comps,
                                    glm::ivec3 size_in, glm::ivec3 size_out) {
    std::vector<std::uint16_t> out(static_cast<size_t>(size_out.x) * size_out.y * size_out.z *
                                   comps);
    for (int d = 0; d < size_out.z; ++d)
        for (int i = 0; i < size_out.y; ++i)
            for (int j = 0; j < size_out.x; ++j) {
                float totals[4] = {0, 0, 0, 0};
                float volume = 0.0;
                const FloatBox bz = float_box(d, size_in.z, size_out.z);
                const FloatBox by = float_box(i, size_in.y, size_out.y);
                const FloatBox bx = float_box(j, size_in.x, size_out.x);
                for_each_piece(bz, size_in.z, [&](int zindex, float zpercent) {
                    for_each_piece(by, size_in.y, [&](int yindex, float ypercent) {
                        for_each_piece(bx, size_in.x, [&](int xindex, float xpercent) {
                            // 2D GLU multiplies xpercent * ypercent; 3D multiplies by zpercent
                            // as well, which is * 1 (exact) whenever depth is 1.
                            const float percent = xpercent * ypercent * zpercent;
                            volume += percent;
                            const size_t at =
                                ((static_cast<size_t>(zindex) * size_in.y + yindex) * size_in.x +
                                 xindex) *
                                comps;
                            for (int k = 0; k < comps; ++k)
                                totals[k] += in[at + k] * percent;
                        });
                    });
                });
                const size_t at =
                    ((static_cast<size_t>(d) * size_out.y + i) * size_out.x + j) * comps;
                for (int k = 0; k < comps; ++k)
                    out[at + k] = static_cast<std::uint16_t>((totals[k] + 0.5) / volume);
            }
    return out;
}

// Mesa's texstore from GL_UNSIGNED_SHORT to an 8-bit format (_mesa_unorm_to_unorm(x, 16, 8)):
// round to nearest.
std::uint8_t unorm16_to_unorm8(std::uint16_t x) {
    return static_cast<std::uint8_t>((static_cast<unsigned>(x) * 255u + 32767u) / 65535u);
}

Level level_from_16(const std::vector<std::uint16_t> &v, glm::ivec3 size, int base_format) {
    std::vector<std::uint8_t> bytes(v.size());
    for (size_t k = 0; k < v.size(); ++k)
        bytes[k] = unorm16_to_unorm8(v[k]);
    return make_level(size.x, size.y, size.z, base_format, bytes.data());
}

Level level_from_client(const ClientImage &img, int base_format) {
    return make_level(img.width, img.height, img.depth, base_format, img.bytes.data());
}

// ---- GLU chains -----------------------------------------------------------------------------

int log2_exact(int power_of_two) {
    int n = 0;
    while ((1 << n) < power_of_two)
        ++n;
    return n;
}

// gluBuild1DMipmapLevelsCore: every level resampled in 16 bits from the previous one.
std::vector<Level> glu_chain_1d(const ClientImage &user, int base_format) {
    const int comps = user.components;
    std::vector<std::uint16_t> image = widen_to_16(user);
    int image_width = user.width;
    int width = glu_power_of_two_size(user.width).x;
    std::vector<Level> levels;
    for (int level = 0, last = log2_exact(width); level <= last; ++level) {
        if (image_width != width) {
            image = scale_16(image, comps, {image_width, 1, 1}, {width, 1, 1});
            image_width = width;
        }
        levels.push_back(level_from_16(image, {image_width, 1, 1}, base_format));
        if (width > 1) width /= 2;
    }
    return levels;
}

// gluBuild2DMipmapLevelsCore for GL_UNSIGNED_BYTE.
std::vector<Level> glu_chain_2d(const ClientImage &user, int base_format) {
    const glm::ivec3 pot = glu_power_of_two_size(user.width, user.height);
    ClientImage image = user.width == pot.x && user.height == pot.y
                            ? user
                            : glu_scale_image_ubyte(user, pot.x, pot.y);
    std::vector<Level> levels{level_from_client(image, base_format)};
    for (int l = 1, last = std::max(log2_exact(pot.x), log2_exact(pot.y)); l <= last; ++l) {
        image = glu_halve_image_ubyte(image);
        levels.push_back(level_from_client(image, base_format));
    }
    return levels;
}

// halveImage3D / halveImageSlice for GL_UNSIGNED_BYTE on one of GLU's buffers, with GLU's
// pointer walk and the row and image strides GLU passes (which need not match the level, see
// glu_chain_3d). Writes the next level densely from out[0]. Sums in double, truncated.
// `defined`: how many leading bytes of `in` GLU has written; a read past them sets
// *read_undefined (GLU reads malloc'd memory it never wrote, or past the buffer; 0 here).
void glu_halve_3d_walk(int comps, int width, int height, int depth, const ClientImage &in,
                       size_t defined, long row_size, long image_size, ClientImage &out,
                       bool *read_undefined) {
    const long group = comps;
    const int half_w = width / 2, half_h = height / 2, half_d = depth / 2;
    const long row_pad = row_size - width * group;
    const long image_pad = image_size - static_cast<long>(width) * height * group;
    long src = 0;
    size_t o = 0;
    auto mean = [&](std::initializer_list<long> offsets) {
        double total = 0.0;
        for (long off : offsets) {
            if (src + off < 0 || static_cast<size_t>(src + off) >= defined) *read_undefined = true;
            total += byte_at(in, src + off);
        }
        out.bytes[o++] = static_cast<std::uint8_t>(total / static_cast<double>(offsets.size()));
        ++src;
    };
    if (width == 1 && height == 1) { // a 1-texel column: pairs of slices
        for (int ii = 0; ii < half_d; ++ii) {
            for (int cc = 0; cc < comps; ++cc)
                mean({0, image_size});
            src += row_size;
        }
    } else if (height == 1) { // a horizontal slice: 2 x 1 x 2 boxes
        for (int ii = 0; ii < half_d; ++ii) {
            for (int jj = 0; jj < half_w; ++jj) {
                for (int cc = 0; cc < comps; ++cc)
                    mean({0, group, image_size, image_size + group});
                src += group;
            }
            src += row_pad;
            src += row_size;
        }
    } else if (width == 1) { // a vertical slice: 1 x 2 x 2 boxes
        for (int ii = 0; ii < half_d; ++ii) {
            for (int jj = 0; jj < half_h; ++jj) {
                for (int cc = 0; cc < comps; ++cc)
                    mean({0, row_size, image_size, image_size + row_size});
                src += row_pad;
                src += row_size;
            }
            src += image_pad;
            src += image_size;
        }
    } else { // 2 x 2 x 2 boxes
        for (int dd = 0; dd < half_d; ++dd) {
            for (int ii = 0; ii < half_h; ++ii) {
                for (int jj = 0; jj < half_w; ++jj) {
                    for (int cc = 0; cc < comps; ++cc)
                        mean({0, group, row_size, row_size + group, image_size, image_size + group,
                              image_size + row_size, image_size + row_size + group});
                    src += group;
                }
                src += row_pad;
                src += row_size;
            }
            src += image_pad;
            src += image_size;
        }
    }
}

ClientImage first_bytes(const ClientImage &buffer, glm::ivec3 size, int comps) {
    ClientImage img = blank_image(size.x, size.y, size.z, comps);
    std::copy(buffer.bytes.begin(), buffer.bytes.begin() + static_cast<long>(img.bytes.size()),
              img.bytes.begin());
    return img;
}

// gluBuild3DMipmapLevelsCore for GL_UNSIGNED_BYTE, simulated with GLU's two work buffers:
// gluScaleImage3D (16 bits, then >> 8 in emptyImage3D) for a non-power-of-two image, then
// halveImage3D while the depth is > 1 and halveImage_ubyte once it is 1. GLU ping-pongs two
// buffers sized for level 0 (resampled) or level 1, and after each level updates the image
// stride only while the height still halves (`if (newHeight > 1) { newHeight /= 2; imageSize =
// rowSize * newHeight; }`): once the height is 1 the stride stays at an older, larger slice
// size, so a slice halving reads slice 2k + 2^m instead of 2k + 1, partly from texels an earlier
// level left in the buffer. GL stores exactly that, so the reference does too.
std::vector<Level> glu_chain_3d(const ClientImage &user, int base_format, bool *read_undefined) {
    const int comps = user.components;
    const glm::ivec3 size{user.width, user.height, user.depth};
    const glm::ivec3 pot = glu_power_of_two_size(size.x, size.y, size.z);
    const glm::ivec3 level1 = glm::max(pot / 2, glm::ivec3(1));
    const int last = std::max({log2_exact(pot.x), log2_exact(pot.y), log2_exact(pot.z)});
    auto bytes_of = [comps](glm::ivec3 v) { return static_cast<size_t>(v.x) * v.y * v.z * comps; };
    std::vector<Level> levels;
    ClientImage src, dst;
    size_t src_defined = 0, dst_defined = 0;
    glm::ivec3 cur = pot;
    if (size == pot) {
        levels.push_back(level_from_client(user, base_format));
        if (last == 0) return levels;
        dst = blank_image(level1.x, level1.y, level1.z, comps);
        if (size.z > 1)
            glu_halve_3d_walk(comps, size.x, size.y, size.z, user, user.bytes.size(),
                              size.x * comps, static_cast<long>(size.x) * size.y * comps, dst,
                              read_undefined);
        else
            dst = glu_halve_image_ubyte(user);
        cur = level1;
        src = dst;
        src_defined = bytes_of(cur);
        levels.push_back(level_from_client(first_bytes(src, cur, comps), base_format));
        dst = blank_image(level1.x, level1.y, level1.z, comps); // malloc'd, not written yet
    } else {
        const std::vector<std::uint16_t> wide = scale_16(widen_to_16(user), comps, size, pot);
        src = blank_image(pot.x, pot.y, pot.z, comps);
        for (size_t k = 0; k < wide.size(); ++k)
            src.bytes[k] = static_cast<std::uint8_t>(wide[k] >> 8);
        src_defined = src.bytes.size();
        levels.push_back(level_from_client(src, base_format));
        dst = blank_image(level1.x, level1.y, level1.z, comps);
    }
    long row_size = static_cast<long>(cur.x) * comps;
    long image_size = row_size * cur.y;
    for (int l = static_cast<int>(levels.size()); l <= last; ++l) {
        const glm::ivec3 next = glm::max(cur / 2, glm::ivec3(1));
        if (cur.z > 1) {
            glu_halve_3d_walk(comps, cur.x, cur.y, cur.z, src, src_defined, row_size, image_size,
                              dst, read_undefined);
        } else {
            const ClientImage half = glu_halve_image_ubyte(first_bytes(src, cur, comps));
            std::copy(half.bytes.begin(), half.bytes.end(), dst.bytes.begin());
        }
        dst_defined = std::max(dst_defined, bytes_of(next));
        std::swap(src, dst);
        std::swap(src_defined, dst_defined);
        if (cur.x > 1) {
            cur.x /= 2;
            row_size /= 2;
        }
        if (cur.y > 1) {
            cur.y /= 2;
            image_size = row_size * cur.y;
        }
        if (cur.z > 1) cur.z /= 2;
        levels.push_back(level_from_client(first_bytes(src, cur, comps), base_format));
    }
    return levels;
}

} // namespace

// ---- public: client images ------------------------------------------------------------------

ClientImage make_client_image(int width, int height, int depth, int components,
                              const std::uint8_t *data) {
    ClientImage img = blank_image(width, height, depth, components);
    std::copy(data, data + img.bytes.size(), img.bytes.begin());
    return img;
}

ClientImage client_image_of(const Level &level, int base_format) {
    const int n = format_components(base_format);
    ClientImage img = blank_image(level.width, level.height, level.depth, n);
    for (size_t t = 0; t < level.texels.size(); ++t) {
        const Texel &v = level.texels[t];
        std::uint8_t *out = &img.bytes[t * n];
        switch (base_format) {
        case GL_LUMINANCE:
            out[0] = v.r;
            break;
        case GL_ALPHA:
            out[0] = v.a;
            break;
        case GL_LUMINANCE_ALPHA:
            out[0] = v.r;
            out[1] = v.a;
            break;
        default:
            for (int c = 0; c < n; ++c)
                out[c] = v[c];
        }
    }
    return img;
}

// ---- public: GLU ----------------------------------------------------------------------------

int glu_nearest_power(int value) {
    if (value <= 0) throw std::invalid_argument("glu_nearest_power: value must be positive");
    int power = 1;
    for (unsigned v = static_cast<unsigned>(value);; v >>= 1, power *= 2) {
        if (v == 1) return power;
        if (v == 3) return power * 4;
    }
}

glm::ivec3 glu_power_of_two_size(int width, int height, int depth) {
    return {glu_nearest_power(width), glu_nearest_power(height), glu_nearest_power(depth)};
}

ClientImage glu_scale_image_ubyte(const ClientImage &in, int width_out, int height_out) {
    if (in.width == width_out * 2 && in.height == height_out * 2) return glu_halve_image_ubyte(in);
    ClientImage out = blank_image(width_out, height_out, 1, in.components);
    const float convy = static_cast<float>(in.height) / height_out;
    const float convx = static_cast<float>(in.width) / width_out;
    const int convy_int = static_cast<int>(std::floor(convy));
    const float convy_float = convy - convy_int;
    const int convx_int = static_cast<int>(std::floor(convx));
    const float convx_float = convx - convx_int;
    const float area = convx * convy;
    BoxEdge y{0, 0, convy_int, convy_float};
    for (int i = 0; i < height_out; ++i) {
        // GLU's clamp "to be sure we don't read beyond input buffer": when the heights divide
        // evenly the last row's box ends at (height, 0), becomes (height - 1, 0) and gets no
        // weight at all, so that output row is 0 (measured: 7x1 -> 8x1 is black).
        if (y.high_int >= in.height) y.high_int = in.height - 1;
        BoxEdge x{0, 0, convx_int, convx_float};
        for (int j = 0; j < width_out; ++j) {
            float totals[4] = {0, 0, 0, 0};
            scale_box(in, x, y, totals);
            for (int k = 0; k < in.components; ++k)
                out.bytes[(static_cast<size_t>(i) * width_out + j) * in.components + k] =
                    static_cast<std::uint8_t>(static_cast<int>(totals[k] / area));
            advance(x, convx_int, convx_float);
        }
        advance(y, convy_int, convy_float);
    }
    return out;
}

ClientImage glu_halve_image_ubyte(const ClientImage &in) {
    if (in.width == 1 && in.height == 1)
        throw std::invalid_argument("glu_halve_image_ubyte: 1x1 has no next level");
    const int comps = in.components;
    const long group = comps, ysize = static_cast<long>(in.width) * comps;
    if (in.width == 1 || in.height == 1) { // halve1Dimage_ubyte: pairs along the long side
        const long step = in.height == 1 ? group : ysize;
        const int n = std::max(in.width, in.height) / 2;
        ClientImage out = blank_image(in.height == 1 ? n : 1, in.height == 1 ? 1 : n, 1, comps);
        for (int p = 0; p < n; ++p)
            for (int k = 0; k < comps; ++k) {
                const long at = 2 * p * step + k;
                out.bytes[static_cast<size_t>(p) * comps + k] =
                    static_cast<std::uint8_t>((byte_at(in, at) + byte_at(in, at + step)) / 2);
            }
        return out;
    }
    ClientImage out = blank_image(in.width / 2, in.height / 2, 1, comps);
    // GLU's pointer walk: after a row of pairs it skips the second row of the pair.
    long t = 0;
    size_t s = 0;
    for (int i = 0; i < out.height; ++i) {
        for (int j = 0; j < out.width; ++j) {
            for (int k = 0; k < comps; ++k, ++t)
                out.bytes[s++] = static_cast<std::uint8_t>(
                    (byte_at(in, t) + byte_at(in, t + group) + byte_at(in, t + ysize) +
                     byte_at(in, t + ysize + group) + 2) /
                    4);
            t += group;
        }
        t += ysize - static_cast<long>(in.width) * group; // padBytes: 0 when tightly packed
        t += ysize;
    }
    return out;
}

ClientImage glu_halve_image_3d_ubyte(const ClientImage &in) {
    if (in.depth < 2) throw std::invalid_argument("glu_halve_image_3d_ubyte: depth must be > 1");
    ClientImage out = blank_image(std::max(1, in.width / 2), std::max(1, in.height / 2),
                                  in.depth / 2, in.components);
    const long row_size = static_cast<long>(in.width) * in.components;
    bool read_undefined = false; // cannot happen with consistent strides
    glu_halve_3d_walk(in.components, in.width, in.height, in.depth, in, in.bytes.size(), row_size,
                      row_size * in.height, out, &read_undefined);
    return out;
}

Texture glu_build_mipmaps(int target, int base_format, int width, int height, int depth,
                          const std::uint8_t *client_data) {
    const int comps = format_components(base_format);
    Texture tex;
    tex.target = target;
    tex.base_format = base_format;
    switch (target) {
    case GL_TEXTURE_1D:
        tex.faces.push_back(
            glu_chain_1d(make_client_image(width, 1, 1, comps, client_data), base_format));
        break;
    case GL_TEXTURE_2D:
        tex.faces.push_back(
            glu_chain_2d(make_client_image(width, height, 1, comps, client_data), base_format));
        break;
    case GL_TEXTURE_3D: {
        bool read_undefined = false;
        tex.faces.push_back(
            glu_chain_3d(make_client_image(width, height, depth, comps, client_data), base_format,
                         &read_undefined));
        break;
    }
    case GL_TEXTURE_CUBE_MAP: {
        const size_t face_bytes = static_cast<size_t>(width) * height * comps;
        for (int f = 0; f < 6; ++f)
            tex.faces.push_back(glu_chain_2d(
                make_client_image(width, height, 1, comps, client_data + f * face_bytes),
                base_format));
        break;
    }
    default:
        throw std::invalid_argument("glu_build_mipmaps: target 0x" + std::to_string(target) +
                                    " is not 1D, 2D, 3D or a cube map");
    }
    return tex;
}

bool glu_build_3d_reads_unwritten_memory(int width, int height, int depth) {
    const ClientImage zeros = blank_image(width, height, depth, 1);
    bool read_undefined = false;
    glu_chain_3d(zeros, GL_LUMINANCE, &read_undefined);
    return read_undefined;
}

} // namespace gt::ref
