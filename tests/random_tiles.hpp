// Random state shared by the tests and benchmarks that draw random textures and samplers (the
// differential, anisotropic and stress tests, the llvmpipe profile bench): fixed-seed
// generators, one definition each.
#pragma once

#include "ref/projective.hpp"
#include "ref/sampling.hpp"

#include <memory>
#include <random>

namespace gt::random_tiles {

// The six min filters and two mag filters; the formats that read back as their expanded
// texels under GL_REPLACE (ALPHA's color is the fragment's, left to the texenv tests).
extern const int kMinFilters[6];
extern const int kMagFilters[2];
extern const int kReplaceFormats[4];

double uniform(std::mt19937 &rng, double lo, double hi);
// One of values, uniformly.
template <class T, size_t N> T pick(std::mt19937 &rng, const T (&values)[N]) {
    return values[rng() % N];
}

// A 2D texture in format (GL_RGB, ...) with independent random texels on every level down to
// 1x1, floor-halving sizes, so a wrong level choice shows.
std::shared_ptr<ref::Texture> random_mip_texture(std::mt19937 &rng, int format, int width,
                                                 int height);

// Texcoords around a random center in [-3, 3]^2 for tile [x0, x0 + size)^2: lambda from -4
// (magnified 16x) to 6 on a base level of base_width x base_height, rotated, stretched up to
// 4:1, and projective: q = 1 at the tile center with a gradient up to 0.08 per pixel, so q
// stays in [0.09, 1.91] over a 16-pixel tile (1 -+ 0.08 * 8 * sqrt(2)): up to 20x across it.
ref::ProjectiveMap projective_map(std::mt19937 &rng, int base_width, int base_height, int x0,
                                  int y0, int size);

// The LOD state of a sampler, each part with its own chance: LOD bias (1 in 3), MIN/MAX_LOD
// (1 in 4), BASE/MAX_LEVEL (1 in 4) within level_count levels.
struct LodParts {
    bool bias, lod_clamp, level_range;
};
LodParts random_lod_parts(std::mt19937 &rng);
void set_lod_state(std::mt19937 &rng, const LodParts &parts, int level_count, ref::Sampler &s);

} // namespace gt::random_tiles
