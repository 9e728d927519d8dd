// The coordinate latitudes (precision.hpp kPlaneEvaluation, kDivision) against llvmpipe's own
// arithmetic: the llvmpipe profile's texcoord setup and interpolation, bit-exact to llvmpipe's
// (llvmpipe_profile.hpp, measured), must land within ProjectiveMap::coordinate_error of the
// exact coordinate at every pixel of random tiles, near and far from the origin. The largest
// fraction of the latitude used is printed: how much of it llvmpipe needs (docs/reference.md,
// "How tight the bounds are"; softpipe's setup, sp_setup.c, is not modelled).
#include "random_tiles.hpp"
#include "ref/llvmpipe_profile.hpp"
#include "ref/projective.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

using namespace gt::ref;

TEST(CoordinateLatitude, CoversLlvmpipesSetupAndInterpolation) {
    std::mt19937 rng(41);
    double worst = 0;
    long pixels = 0;
    for (int offset_log2 : {0, 4, 8, 12, 16}) {
        for (int n = 0; n < 300; ++n) {
            const int size = 1 << (rng() % 7), x0 = 16 * static_cast<int>(rng() % 32),
                      y0 = 16 * static_cast<int>(rng() % 32);
            llvmpipe::QuadPrimitive quad;
            quad.map = gt::random_tiles::projective_map(rng, size, size, x0, y0, 16);
            // Far from the origin: s and t offset by 2^k (times q, the map being projective).
            const double off = std::ldexp(1.0, offset_log2) * (rng() % 2 ? 1 : -1);
            quad.map.s += off * quad.map.q;
            quad.map.t -= off * quad.map.q;
            quad.x0 = x0;
            quad.y0 = y0;
            for (int y = y0; y < y0 + 16; ++y)
                for (int x = x0; x < x0 + 16; ++x, ++pixels) {
                    const glm::vec2 st = llvmpipe::planes_at(quad, x, y).st(x, y);
                    const glm::dvec3 exact = quad.map.at(x + 0.5, y + 0.5);
                    const glm::dvec3 e = quad.map.coordinate_error(x + 0.5, y + 0.5);
                    const double used =
                        std::max(std::abs(st.x - exact.x) / e.x, std::abs(st.y - exact.y) / e.y);
                    ASSERT_LE(used, 1.0) << "pixel (" << x << ", " << y << ") offset " << off;
                    worst = std::max(worst, used);
                }
        }
    }
    std::printf("%ld pixels: llvmpipe's texcoords use at most %.3f of the coordinate "
                "latitude\n",
                pixels, worst);
}
