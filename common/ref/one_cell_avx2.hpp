// The one-cell LINEAR kernel in 2D (filter_level_range's shortcut, sampling.cpp) and the parts
// the fused 2D lookup range (filter.cpp) shares with it: the weights, and (where
// GT_REF_AVX2_KERNELS) the kernel with the four channels in one AVX2 register, to be called
// only where cpu_has_avx2(), and the store of a range in halves. Internal to common/ref.
#pragma once

#include "cpu.hpp"
#include "sampling.hpp"
#include "wrap.hpp"

namespace gt::ref::detail {

// Per box side (0: lo, 1: hi) and axis, the cell corner weights 1 - f and f.
inline void side_weights(const double lo[2], const double hi[2], glm::ivec3 i0, double wx[2][2],
                         double wy[2][2]) {
    for (int side = 0; side < 2; ++side) {
        const double fx = (side ? hi[0] : lo[0]) - static_cast<double>(i0.x);
        const double fy = (side ? hi[1] : lo[1]) - static_cast<double>(i0.y);
        wx[side][0] = 1 - fx;
        wx[side][1] = fx;
        wy[side][0] = 1 - fy;
        wy[side][1] = fy;
    }
}

} // namespace gt::ref::detail

#if GT_REF_AVX2_KERNELS
#include <immintrin.h>

#include <cstdint>
#include <cstring>

namespace gt::ref::detail {

// The box [lo, hi] lies inside cell i0 on both axes (no texel edge inside): the candidate
// search's candidates are its 4 corners. Each corner's value is weigh_cell's sum with the
// same operations in the same order, no FMA (the same roundings): the weight (1 - f or f on x)
// * (1 - f or f on y) of each cell corner, and ((((0 + W0 c0) + W1 c1) + W2 c2) + W3 c3); the
// texels are fetch's (wrap and border), converted exactly to double. least and most: the
// per-channel min and max over the 4 corners (no NaN reaches here, and no sum is -0).
__attribute__((target("avx2"))) inline void
one_cell_linear_2d(const Level &level, const Sampler &smp, glm::ivec3 i0, const double lo[2],
                   const double hi[2], __m256d &least, __m256d &most) {
    // fetch's wrapped indices, each column and row once (corner c reads column c & 1, row
    // c >> 1), then the texel at both or the border where either is kBorderTexel.
    const int column[2] = {wrap_index(smp.wrap_s, i0.x, level.width, true),
                           wrap_index(smp.wrap_s, i0.x + 1, level.width, true)};
    const int row[2] = {wrap_index(smp.wrap_t, i0.y, level.height, true),
                        wrap_index(smp.wrap_t, i0.y + 1, level.height, true)};
    __m256d texel[4];
    for (int corner = 0; corner < 4; ++corner) {
        const int i = column[corner & 1], j = row[corner >> 1];
        if (i == kBorderTexel || j == kBorderTexel) {
            texel[corner] = _mm256_setr_pd(smp.border.r, smp.border.g, smp.border.b, smp.border.a);
        } else {
            std::uint32_t bytes;
            std::memcpy(&bytes, &level.at(i, j), sizeof bytes);
            texel[corner] =
                _mm256_cvtepi32_pd(_mm_cvtepu8_epi32(_mm_cvtsi32_si128(static_cast<int>(bytes))));
        }
    }
    double wx[2][2], wy[2][2]; // [box side][cell corner bit]
    side_weights(lo, hi, i0, wx, wy);
    __m256d value[4];
    for (int box = 0; box < 4; ++box) {
        const double *x = wx[box & 1], *y = wy[box >> 1];
        __m256d sum = _mm256_add_pd(_mm256_setzero_pd(),
                                    _mm256_mul_pd(_mm256_set1_pd(x[0] * y[0]), texel[0]));
        sum = _mm256_add_pd(sum, _mm256_mul_pd(_mm256_set1_pd(x[1] * y[0]), texel[1]));
        sum = _mm256_add_pd(sum, _mm256_mul_pd(_mm256_set1_pd(x[0] * y[1]), texel[2]));
        value[box] = _mm256_add_pd(sum, _mm256_mul_pd(_mm256_set1_pd(x[1] * y[1]), texel[3]));
    }
    least = _mm256_min_pd(_mm256_min_pd(value[0], value[1]), _mm256_min_pd(value[2], value[3]));
    most = _mm256_max_pd(_mm256_max_pd(value[0], value[1]), _mm256_max_pd(value[2], value[3]));
}

// A ColorRange's halves to and from registers. Stored in 128-bit halves: callers read a Color
// as two 128-bit halves, and a half of a 256-bit store does not always forward to such a load.
__attribute__((target("avx2"))) inline void store_range(ColorRange &r, __m256d least,
                                                        __m256d most) {
    _mm_storeu_pd(&r.lo[0], _mm256_castpd256_pd128(least));
    _mm_storeu_pd(&r.lo[2], _mm256_extractf128_pd(least, 1));
    _mm_storeu_pd(&r.hi[0], _mm256_castpd256_pd128(most));
    _mm_storeu_pd(&r.hi[2], _mm256_extractf128_pd(most, 1));
}

} // namespace gt::ref::detail
#endif
