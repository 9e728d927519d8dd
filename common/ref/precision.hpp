// The latitude the reference grants an implementation, each number with its reason.
#pragma once

#include <cmath>

namespace gt::ref {

// Sub-texel precision of texture coordinates and filter weights, in texels. GL leaves it to the
// implementation; we assume at least 8 fractional bits, truncated or rounded, so a coordinate
// may land anywhere within 2^-8 texel of the exact one. llvmpipe forms c = lrint(u*size*256)
// (error 2^-9), softpipe uses float (error ~1e-6 texel at these sizes); float interpolation of
// the texcoord itself adds < 1e-4 texel for the coordinates the demos use.
constexpr double kSubTexel = 1.0 / 256.0;

// Framebuffer conversion: an exact value v may become any byte within 0.5 of it (GL 2.1
// section 2.14.9, conversion to fixed point rounds to nearest).
constexpr double kFramebufferRounding = 0.5;

// A float colour becoming a byte (glClearColor, glColor4f, GL_TEXTURE_ENV_COLOR,
// GL_TEXTURE_BORDER_COLOR): GL keeps it as a float (GL 2.1 section 2.1.1) and rounds the float
// it computes for x * 255 to the nearest byte (2.14.9). Both Mesa drivers form fl32(x * 255)
// and round that half to even: util's float_to_ubyte (fl32(x * 255/256) + 2^15, whose low
// mantissa bits are the byte: the same float scaled by 2^-8) for clears, and llvmpipe's
// lp_build_conv (x * 255, cvtps2dq) / softpipe's tile packing for fragments; measured equal
// to lrintf(x * 255.0f) for every value gl_float_color_tests sweeps. fl32(v) lies within half
// a float32 ulp of the exact v = 255 x, 2^(e - 24) for v in [2^e, 2^(e+1)), at most 2^-17
// below 256: so the byte lies within kFramebufferRounding + float_color_latitude(v) of v. That
// lets only values within 2^-17 of a tie round either way (0.3f: v = 76.500003, fl32 = 76.5,
// written 76); a colour one step (1/255) off still misses.
inline double float_color_latitude(double v) {
    if (v == 0.0) return 0.0; // exact
    int e = 0;
    std::frexp(std::abs(v), &e); // |v| in [2^(e-1), 2^e)
    return std::ldexp(1.0, e - 25);
}
constexpr double kFloatColorLatitudeMax = 1.0 / (1 << 17); // float_color_latitude below 256

// Filter arithmetic beyond that, in 8-bit units. NEAREST copies a texel: nothing. LINEAR may
// round once more between the row lerps and the column lerp (llvmpipe's 8.8 lerp rounds each
// to an integer: the row error 0.5 survives the convex column lerp, which adds its own 0.5 in
// place of the framebuffer rounding).
constexpr double kNearestArithmetic = 0.0;
constexpr double kLinearArithmetic = 0.5;

// Interpolated attributes. GL computes them in floating point (GL 2.1 section 2.1.1); Mesa's
// setup turns each attribute into a plane a0 + x dadx + y dady anchored at the window origin
// and evaluates it per pixel in float32. Each of those few roundings is at most 2^-24 of the
// magnitudes involved (|a0|, |x dadx|, |y dady|); we allow 16 of them. A division (s / q)
// rounds once more, 2^-24 relative; we allow 2.
constexpr double kPlaneEvaluation = 1.0 / (1 << 20);
constexpr double kDivision = 1.0 / (1 << 23);

// Level of detail. The spec fixes neither how log2 is evaluated nor its precision. llvmpipe
// takes lambda = 0.5 * fast_log2(rho^2) (llvmpipe_profile.hpp, measured exact), where fast_log2
// (exponent + mantissa - 1, exact at powers of two) lies below log2(1 + m) by at most
// log2(1 + m) - m at m = 1/ln 2 - 1, i.e. 0.0861; halved, 0.0431 in lambda. It also rounds the
// LOD bias to 1/256, off by at most 1/512. softpipe uses log2f (error ~1e-7). We grant the sum,
// either way, before the clamps.
constexpr double kLodPrecision = 0.0861 / 2 + 1.0 / 512;
// After the clamps to MIN/MAX_LOD, llvmpipe quantizes lambda's fraction into an 8-bit weight
// between two mip levels: 2^-8 either way (the differential test found this with a clamped
// lambda, where kLodPrecision no longer covers it).
constexpr double kMipWeightPrecision = 1.0 / 256.0;

// Mipmap LINEAR: each level's filtered value may be rounded to 8 bits before the lerp between
// levels (llvmpipe does: its lerps are 8-bit fixed point), one more rounding of 0.5.
constexpr double kMipLerpArithmetic = 0.5;

} // namespace gt::ref
