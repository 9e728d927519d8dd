// Mesa 22.3.6's glGenerateMipmap on llvmpipe and softpipe (mipmap.hpp): util_gen_mipmap's blit,
// each driver's arithmetic for its bilinear (trilinear) sample, texel-exact. llvmpipe's steps
// are llvmpipe_arithmetic.hpp's, shared with the llvmpipe profile; softpipe's float steps are
// here. No multiply-add may be fused except llvmpipe's own (fmuladd).
#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#endif

#include "mipmap.hpp"

#include "llvmpipe_arithmetic.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

namespace gt::ref {
namespace {

// ---- glGenerateMipmap -----------------------------------------------------------------------
// util_gen_mipmap -> pipe->blit -> util_blitter_blit_generic: per destination slice a quad
// covering the level, vertices at its corners (window x 0 and w, y 0 and h, no y flip) with
// texture coordinates 0 and 1, drawn as a triangle fan (0,0) (w,0) (w,h) (0,h); a 3D slice k
// samples the constant r = (k * (d_src / d_dst) + 0.5 / d_dst * d_src) / d_src.

// One axis of a bilinear sample: the two source texels (clamped to the edge) and the weight of
// the second.
struct Tap {
    int i0, i1;
    int weight8;  // llvmpipe: 0..255
    float weight; // softpipe
};

int clamp_index(int i, int size) {
    return std::clamp(i, 0, size - 1);
}

float blit_r(int k, int src_depth, int dst_depth) {
    const float step = static_cast<float>(src_depth) / static_cast<float>(dst_depth);
    const float centre_offset = static_cast<float>(0.5 / dst_depth * src_depth);
    const float layer = static_cast<float>(k) * step + centre_offset;
    return layer / static_cast<float>(src_depth);
}

// llvmpipe (lp_bld_sample_aos.c, AoS 8-bit path): the 8.8 position of coord * float(size * 256)
// (llvmpipe_arithmetic.hpp), both texels clamped to the edge.
Tap llvmpipe_tap(float coord, int src_size) {
    const llvmpipe::FixedCoordinate c =
        llvmpipe::fixed_coordinate(coord * static_cast<float>(src_size * 256));
    return {clamp_index(c.texel, src_size), clamp_index(c.texel + 1, src_size), c.weight, 0.0f};
}

using llvmpipe::Plane;

// One attribute's plane over a triangle of the blit's fan: (x, y) positions and its values.
Plane llvmpipe_plane(const glm::vec4 v0, const glm::vec4 v1, const glm::vec4 v2, int attr) {
    const glm::vec2 position[3] = {{v0.x, v0.y}, {v1.x, v1.y}, {v2.x, v2.y}};
    const float value[3] = {v0[attr], v1[attr], v2[attr]};
    return llvmpipe::plane_from_triangle(position, value);
}

// The two triangles of the fan after llvmpipe's setup: both are clockwise in window space, so
// lp_setup_tri swaps their first two vertices: (w,0) (0,0) (w,h) and (w,h) (0,0) (0,h). A pixel
// centre on the shared diagonal belongs to the first (top-left fill rule); all measured.
struct LlvmpipeQuad {
    Plane s[2], t[2];
    int w, h;
};

LlvmpipeQuad llvmpipe_quad(int w, int h) {
    const float fw = static_cast<float>(w), fh = static_cast<float>(h);
    // (x, y, s, t) at the quad's corners.
    const glm::vec4 c00{0, 0, 0, 0}, c10{fw, 0, 1, 0}, c11{fw, fh, 1, 1}, c01{0, fh, 0, 1};
    return {{llvmpipe_plane(c10, c00, c11, 2), llvmpipe_plane(c11, c00, c01, 2)},
            {llvmpipe_plane(c10, c00, c11, 3), llvmpipe_plane(c11, c00, c01, 3)},
            w,
            h};
}

// lp_bld_interp.c: the plane at the pixel's integer position (Plane::at, two fmuladds).
glm::vec2 llvmpipe_coordinate(const LlvmpipeQuad &q, int i, int j) {
    const int tri =
        static_cast<long>(2 * j + 1) * q.w <= static_cast<long>(2 * i + 1) * q.h ? 0 : 1;
    return {q.s[tri].at(i, j), q.t[tri].at(i, j)};
}

// softpipe's texture coordinate at destination texel i of the blit quad (sp_setup.c
// tri_linear_coeff; tgsi eval_linear_coef per 2x2 quad): for the axis along which s varies
// ds/dx = -other * (1 / (-dst * other)) in float, a0 = 0.5 * ds/dx (pixel centres at +0.5), the
// quad's top-left texel gets a0 + ds/dx * x, its neighbour that plus ds/dx. Both triangles of
// the quad give the same coefficients.
float softpipe_coordinate(int i, int dst_size, int other_size) {
    const float area = -(static_cast<float>(dst_size) * static_cast<float>(other_size));
    const float one_over_area = 1.0f / area;
    const float dsdx = -static_cast<float>(other_size) * one_over_area;
    const float a0 = 0.5f * dsdx;
    const float quad = a0 + dsdx * static_cast<float>(i & ~1);
    return (i & 1) ? quad + dsdx : quad;
}

// sp_tex_sample.c wrap_linear_clamp_to_edge.
Tap softpipe_tap(float s, int src_size) {
    const float size = static_cast<float>(src_size);
    const float u = std::clamp(s * size, 0.0f, size) - 0.5f;
    const int i0 = static_cast<int>(std::floor(u));
    return {clamp_index(i0, src_size), clamp_index(i0 + 1, src_size), 0, u - std::floor(u)};
}

// softpipe's lerp (sp_tex_sample.c): v0 + w (v1 - v0), not fused (llvmpipe's fuses).
float softpipe_lerp(float w, float v0, float v1) {
    return v0 + w * (v1 - v0);
}

// util_format's float_to_ubyte: f * 255/256 + 32768 puts round-to-nearest-even(f * 255) in the
// low mantissa bits.
std::uint8_t float_to_ubyte(float f) {
    if (!(f > 0.0f)) return 0;
    if (f >= 1.0f) return 255;
    float biased = f * (255.0f / 256.0f) + 32768.0f;
    std::uint32_t bits = 0;
    std::memcpy(&bits, &biased, sizeof bits);
    return static_cast<std::uint8_t>(bits & 0xff);
}

float unorm8_to_float(int x) {
    return static_cast<float>(x) * (1.0f / 255.0f);
}

Texel sample_llvmpipe(const Level &src, const Tap &tx, const Tap &ty, const Tap &tz) {
    Texel out;
    for (int c = 0; c < 4; ++c) {
        auto row = [&](int j, int k) {
            return llvmpipe::lerp8(tx.weight8, src.at(tx.i0, j, k)[c], src.at(tx.i1, j, k)[c]);
        };
        auto slice = [&](int k) {
            return llvmpipe::lerp8(ty.weight8, row(ty.i0, k), row(ty.i1, k));
        };
        out[c] = static_cast<std::uint8_t>(llvmpipe::lerp8(tz.weight8, slice(tz.i0), slice(tz.i1)));
    }
    return out;
}

// softpipe's texture tile cache (sp_tex_tile_cache.[ch]): 16 entries holding 32x32-texel tiles
// of one slice, entry (x/32 + 9 * (y/32) + z + face + 7 * level) % 16. img_filter_3d_linear
// first takes pointers to its 8 texels, in the order (x0,y0,z0) (x1,y0,z0) (x0,y1,z0)
// (x1,y1,z0), then the same at z1, and reads them afterwards. A fetch that maps another tile to
// an entry overwrites the tile an earlier pointer points into, and that pointer then reads the
// new tile at the same offset. Entries of one sample are p + {0, 1, 9, 10} for z0 and one more
// for z1, so this happens exactly when x0 and x1 lie in different tiles: (x1's tile, z0) and
// (x0's tile, z1) share an entry and the z0 texels at x1 read x = 32 * (x0 / 32) of slice z1.
// 1D, 2D and cube samples (4 texels, one slice) never collide. Measured on 35x18x18 and others.
struct TexelAt {
    int x, y, z;
};

void softpipe_cached_texels(TexelAt (&texels)[8]) {
    struct Tile {
        int tx, ty, z;
    } entries[16] = {};
    int entry_of[8];
    for (int f = 0; f < 8; ++f) {
        const Tile tile{texels[f].x / 32, texels[f].y / 32, texels[f].z};
        const int e = (tile.tx + 9 * tile.ty + tile.z) % 16; // face, level: same for all 8
        entries[e] = tile;
        entry_of[f] = e;
    }
    for (int f = 0; f < 8; ++f) {
        const Tile &tile = entries[entry_of[f]];
        texels[f] = {tile.tx * 32 + texels[f].x % 32, tile.ty * 32 + texels[f].y % 32, tile.z};
    }
}

Texel sample_softpipe(const Level &src, const Tap &tx, const Tap &ty, const Tap &tz) {
    TexelAt at[8] = {{tx.i0, ty.i0, tz.i0}, {tx.i1, ty.i0, tz.i0}, {tx.i0, ty.i1, tz.i0},
                     {tx.i1, ty.i1, tz.i0}, {tx.i0, ty.i0, tz.i1}, {tx.i1, ty.i0, tz.i1},
                     {tx.i0, ty.i1, tz.i1}, {tx.i1, ty.i1, tz.i1}};
    softpipe_cached_texels(at);
    Texel out;
    for (int c = 0; c < 4; ++c) {
        float v[8];
        for (int f = 0; f < 8; ++f)
            v[f] = unorm8_to_float(src.at(at[f].x, at[f].y, at[f].z)[c]);
        // lerp_3d: x, then y, then z.
        const float z0 = softpipe_lerp(ty.weight, softpipe_lerp(tx.weight, v[0], v[1]),
                                       softpipe_lerp(tx.weight, v[2], v[3]));
        const float z1 = softpipe_lerp(ty.weight, softpipe_lerp(tx.weight, v[4], v[5]),
                                       softpipe_lerp(tx.weight, v[6], v[7]));
        out[c] = float_to_ubyte(softpipe_lerp(tz.weight, z0, z1));
    }
    return out;
}

} // namespace

// ---- public: glGenerateMipmap ---------------------------------------------------------------

Level generate_mipmap_level(const Level &src, MipmapGenerator generator) {
    Level out;
    out.width = std::max(1, src.width / 2);
    out.height = std::max(1, src.height / 2);
    out.depth = std::max(1, src.depth / 2);
    out.texels.resize(static_cast<size_t>(out.width) * out.height * out.depth);
    // A constant channel (A of RGB, RGB of ALPHA) stays constant: every lerp of equal values
    // returns that value in both drivers, so all four channels can be filtered alike.
    const LlvmpipeQuad quad = llvmpipe_quad(out.width, out.height);
    for (int k = 0; k < out.depth; ++k) {
        const float r = blit_r(k, src.depth, out.depth);
        for (int j = 0; j < out.height; ++j)
            for (int i = 0; i < out.width; ++i) {
                if (generator == MipmapGenerator::llvmpipe) {
                    const glm::vec2 st = llvmpipe_coordinate(quad, i, j);
                    out.at(i, j, k) =
                        sample_llvmpipe(src, llvmpipe_tap(st.x, src.width),
                                        llvmpipe_tap(st.y, src.height), llvmpipe_tap(r, src.depth));
                } else {
                    const float s = softpipe_coordinate(i, out.width, out.height);
                    const float t = softpipe_coordinate(j, out.height, out.width);
                    out.at(i, j, k) =
                        sample_softpipe(src, softpipe_tap(s, src.width),
                                        softpipe_tap(t, src.height), softpipe_tap(r, src.depth));
                }
            }
    }
    return out;
}

void generate_mipmaps(Texture &tex, MipmapGenerator generator, int base_level) {
    for (auto &levels : tex.faces) {
        if (base_level < 0 || base_level >= static_cast<int>(levels.size()))
            throw std::invalid_argument("generate_mipmaps: no base level " +
                                        std::to_string(base_level));
        levels.resize(static_cast<size_t>(base_level) + 1);
        while (levels.back().width > 1 || levels.back().height > 1 || levels.back().depth > 1)
            levels.push_back(generate_mipmap_level(levels.back(), generator));
    }
}

} // namespace gt::ref
