// llvmpipe's (Mesa 22.3.6, LLVM 15) fixed-point and float steps, one copy for the two models
// built from them: the llvmpipe profile (llvmpipe_profile.hpp: texture lookups) and llvmpipe's
// glGenerateMipmap blit (mipmap_generate.cpp). Each rounds exactly as llvmpipe's code does.
#pragma once

#include <glm/glm.hpp>

namespace gt::ref::llvmpipe {

// u * 256 (u in texels, as a float product) to 8.8 fixed point (lp_bld_sample_aos.c): c =
// lrint(u * 256) - 128 (cvtps2dq, round to nearest even; "subtract 0.5"), the texel left of
// the sample c >> 8 (arithmetic shift: floor), its weight to the right c & 255.
struct FixedCoordinate {
    int texel;
    int weight;
};
FixedCoordinate fixed_coordinate(float u_times_256);

// The 8-bit lerp a + ((w * (b - a) * 128 + 16384) >> 15) (lp_build_lerp in lp_bld_arit.c:
// pmulhrsw on the weight and the delta shifted left by 7), w in [0, 255]; exact to the byte.
int lerp8(int weight, int a, int b);

// LLVM's fmuladd (lp_build_fmuladd): one fused multiply-add on a CPU with FMA (cpu.hpp: llvmpipe
// compiles for the CPU it runs on, the one running this), a multiply then an add otherwise.
float fmuladd(float a, float b, float c);

// lp_build_lerp on floats (the SoA path): lp_build_mad(w, b - a, a), an fmuladd.
float lerp_float(float w, float a, float b);

// One attribute as llvmpipe interpolates it: a0 is its value at window (0.5, 0.5), and pixel
// (x, y) gets fmuladd(dady, y, fmuladd(dadx, x, a0)) in float (lp_bld_interp.c).
struct Plane {
    float a0 = 0, dadx = 0, dady = 0;
    float at(int x, int y) const;
};

// The plane llvmpipe's setup (lp_state_setup.c init_args, calc_coef4) computes in float through
// value[k] at window position[k], one rounding per operation, anchored at vertex 0.
Plane plane_from_triangle(const glm::vec2 position[3], const float value[3]);

} // namespace gt::ref::llvmpipe
