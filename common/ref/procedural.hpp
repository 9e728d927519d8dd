// Procedural textures in a fragment program: Perlin's improved noise (Perlin 2002) and the
// marble, wood and clouds of shaders/procedural.frag, evaluated exactly (the ideal colour) and
// with running error analysis (running_error.hpp): the latitude a program computing it in
// GLSL's floats may take at each pixel.
//
// The precision model is GLSL 1.20 section 4.1.4's: floats need not round as IEEE single
// precision does, but must meet GL's guideline, GL 2.1 section 2.1.1, results "accurate to
// about 1 part in 10^5". So every add, subtract, multiply, divide and square root rounds with
// relative error kGlslRelative, as do the interpolated texture coordinates and the arguments of
// floor and sin (sin(x) is taken as sin of x rounded once more, 1e-5 |x|, which covers an
// argument reduction by a float 2 pi, plus 1e-5 absolute on the result, 1 part in 10^5 of its
// range). Input errors travel through each operation by its derivative (first order plus the
// product term: rigorous for the operations modelled), so the bound at a pixel is the noise's
// local slope times how far its argument may be off, plus the roundings along the way.
//
// Where a coordinate's interval contains an integer, the implementation may pick either
// lattice cell: both are evaluated and the bound covers both (the noise is continuous, so the
// two agree at the cell wall up to their errors). Where fract's argument (wood) may lie on
// either side of an integer, the value may be near 0 or near 1: the bound takes all of [0, 1].
// The lattice texture is read with GL_NEAREST at (i + 1/2) / 256, within 1e-4 texel of a texel
// centre for the indices used (< 2^12): exactly the texel. The gradient decode
// floor(2 c + 1/2) - 1 of c in {0, 128/255, 1} is 1/2 away from any integer: exact.
#pragma once

#include "running_error.hpp"

#include <array>
#include <cstdint>

namespace gt::ref {

constexpr double kGlslRelative = 1e-5;
// Interpolated texture coordinates: Mesa evaluates a0 + x dadx + y dady per pixel; each of
// its 4 roundings is at most kGlslRelative of the magnitudes involved, each at most the
// largest |s| on the quad plus its change across the viewport.
constexpr int kInterpolationRoundings = 4;

struct PerlinLattice {
    std::array<std::uint8_t, 256> permutation{}; // P
    std::array<std::uint8_t, 256> gradient{};    // G, 0..11 into kPerlinGradients
};
extern const int kPerlinGradients[12][3];

enum class ProceduralPattern { marble = 0, wood = 1, clouds = 2 };

struct ProceduralParams {
    PerlinLattice lattice;
    ProceduralPattern pattern = ProceduralPattern::marble;
    int octaves = 1;
    double scale = 1;                              // p = (s scale, t scale, z)
    double z = 0.5;                                // the slice
    std::array<std::array<double, 3>, 2> colors{}; // from, to (the floats the shader has)
};

// noise(x, y, z) exactly (double).
double perlin_noise(const PerlinLattice &lattice, double x, double y, double z);
// The same as a program computing it with relative error delta per operation would, bounded:
// x, y, z may be off by their .e.
Bounded perlin_noise(const PerlinLattice &lattice, Bounded x, Bounded y, Bounded z, double delta);
// The same evaluated in IEEE float32, operation by operation as procedural.frag writes it
// (the tests check the bound against it).
float perlin_noise_float(const PerlinLattice &lattice, float x, float y, float z);

// The pattern's v at texture coordinates (s, t): exactly, bounded (s, t off by their .e), and
// in float32.
double procedural_value(const ProceduralParams &p, double s, double t);
Bounded procedural_value(const ProceduralParams &p, Bounded s, Bounded t, double delta);
float procedural_value_float(const ProceduralParams &p, float s, float t);

// The colour (8-bit units) and per channel how far it may be off (before the framebuffer's
// rounding), for texture coordinates (s, t) off by st_error.
struct ProceduralColor {
    std::array<double, 3> rgb{};
    std::array<double, 3> error{};
};
ProceduralColor procedural_color(const ProceduralParams &p, double s, double t, double st_error,
                                 double delta);

} // namespace gt::ref
