// llvmpipe's arithmetic steps (llvmpipe_arithmetic.hpp). Nothing here may be contracted into a
// fused multiply-add except fmuladd itself (the project builds with -ffp-contract=off).
#include "llvmpipe_arithmetic.hpp"

#include "cpu.hpp"

#include <cmath>

namespace gt::ref::llvmpipe {

FixedCoordinate fixed_coordinate(float u_times_256) {
    const int c = static_cast<int>(std::nearbyint(u_times_256)) - 128;
    return {c >> 8, c & 255};
}

int lerp8(int weight, int a, int b) {
    const int product = (weight * ((b - a) * 128) + 16384) >> 15; // pmulhrsw
    return (a + (product & 255)) & 255;                           // both masked to 8 bits
}

float fmuladd(float a, float b, float c) {
    return cpu_has_fma() ? std::fma(a, b, c) : a * b + c;
}

float lerp_float(float w, float a, float b) {
    return fmuladd(w, b - a, a);
}

float Plane::at(int x, int y) const {
    return fmuladd(dady, static_cast<float>(y), fmuladd(dadx, static_cast<float>(x), a0));
}

Plane plane_from_triangle(const glm::vec2 position[3], const float value[3]) {
    const glm::vec2 &v0 = position[0], &v1 = position[1], &v2 = position[2];
    const float x0_center = v0.x - 0.5f, y0_center = v0.y - 0.5f;
    const float dx01 = v0.x - v1.x, dy01 = v0.y - v1.y;
    const float dx20 = v2.x - v0.x, dy20 = v2.y - v0.y;
    const float e = dx01 * dy20, f = dy01 * dx20;
    const float ooa = 1.0f / (e - f);
    const float dx20_ooa = dx20 * ooa, dy20_ooa = dy20 * ooa;
    const float dx01_ooa = dx01 * ooa, dy01_ooa = dy01 * ooa;
    const float da01 = value[0] - value[1], da20 = value[2] - value[0];
    const float dadx = da01 * dy20_ooa - da20 * dy01_ooa;
    const float dady = da20 * dx01_ooa - da01 * dx20_ooa;
    const float at_v0 = dadx * x0_center + dady * y0_center;
    return {value[0] - at_v0, dadx, dady};
}

} // namespace gt::ref::llvmpipe
