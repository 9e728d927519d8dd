// Per-fragment operations after texturing, as the reference sees them: the alpha test
// (GL 2.1 section 4.1.4) and blending (4.1.8) into an 8-bit framebuffer, and glDrawPixels
// with a pixel zoom (3.6.4, 3.6.5) as a source of fragments. A Canvas is a pixel model: the
// clear colour, then layers drawn in order, each blended over what the previous left.
//
// The latitude, derived (precision.hpp has the shared numbers):
// - Source and destination are fixed-point (4.1.8: "destination (framebuffer) components are
//   taken to be fixed-point values ..., as are source (fragment) components"): the fragment
//   colour may be rounded to a byte before blending, any byte within kFramebufferRounding +
//   float_color_latitude of it (2.14.9); the destination is the byte already written.
// - The blend itself is "treated as if carried out in floating point" and its result rounded
//   (0.5). llvmpipe blends in 8-bit arithmetic: each of the two products Cs * S and Cd * D is
//   rounded to a byte (lp_build_mul_norm, correctly rounded) and the sum saturated, so where
//   both products are fractional the sum may lie 1.0 from the exact value: kBlendArithmetic
//   = 0.5 beyond the final rounding, granted only where both products can be fractional.
// - Alpha test: ref is converted to a byte (2.14.9, with its float latitude) and "the
//   fragment's alpha value is also rounded to the nearest integer"; where either rounding
//   could go both ways, the fragment may pass or fail, and both outcomes are accepted.
// - glDrawPixels, GL_BYTE: GL 2.1 table 2.9 converts c to (2c + 1) / 255; GL 4.2 and later
//   (section 2.3.5.1) to max(c / 127, -1), which Mesa implements in every context. The
//   reference's ideal is the later rule and its bounds hold both, so 0 may become 0 or 1/255.
//   Mesa converts with float32 arithmetic (c * fl(1/127): two roundings of half a float32 ulp
//   of the value each), which kDrawPixelsFloatRoundings grants on top of the colour latitude.
// - Zoomed pixel rectangles: pixel group (i, j) covers the window pixels whose centres lie in
//   [xrp + zx i, xrp + zx (i + 1)) x [yrp + zy j, yrp + zy (j + 1)) (3.6.5); Mesa draws it as a
//   textured quad, so a centre within kSnapPerAxis (raster.hpp) of a rectangle's edge may
//   fall on either side. Demos put the raster position on whole pixels, away from any tie.
#pragma once

#include "expectation.hpp"

#include <memory>
#include <vector>

namespace gt::ref {

constexpr double kBlendArithmetic = 0.5;
constexpr double kDrawPixelsFloatRoundings = 2.0;

// glEnable(GL_BLEND) / glBlendFunc and glEnable(GL_ALPHA_TEST) / glAlphaFunc.
struct FragmentOps {
    bool blend = false;
    int src_factor = 1, dst_factor = 0; // GL_ONE, GL_ZERO
    bool alpha_test = false;
    int alpha_func = 0x0207; // GL_ALWAYS
    double alpha_ref = 0.0;  // [0, 1], as glAlphaFunc takes it
    bool write_alpha = true; // glColorMask's alpha (false: the destination keeps its alpha)
    bool depth_test = false;  // glEnable(GL_DEPTH_TEST); off, the depth buffer is not written
    int depth_func = 0x0201;  // glDepthFunc: GL_LESS
    bool depth_mask = true;   // glDepthMask
};

// Depth values, window z in [0, 1], that may compare either way: each is interpolated in
// float32 (16 roundings of 2^-24 of up to three plane terms of magnitude <= 1, as raster.hpp
// counts them: 3 * 2^-20) and stored in 24 bits (2^-24): two such values within 2^-18 of each
// other may land either side. The demos keep their billboards far further apart.
constexpr double kDepthLatitude = 1.0 / (1 << 18);

// The factor's value for one channel (0 = R ... 3 = A), colours in 8-bit units, result in
// [0, 1]. Supported: GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR,
// GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA,
// GL_ONE_MINUS_DST_ALPHA; others throw std::invalid_argument.
double blend_factor(int factor, int channel, const Color &src, const Color &dst);
// The blend equation GL_FUNC_ADD, exact, unclamped then clamped to [0, 255] (4.1.8).
Color blend(const FragmentOps &ops, const Color &src, const Color &dst);
// Every value a conforming implementation may write, in 8-bit units: src ranges over the
// bytes [src.lo, src.hi], dst over the bytes [dst.lo, dst.hi] (integers: both are
// fixed-point). Includes the final rounding; the caller takes ceil(lo) / floor(hi).
ColorRange blend_range(const FragmentOps &ops, const ColorRange &src_bytes,
                       const ColorRange &dst_bytes);
// The bytes a float fragment colour in [lo, hi] may become (its rounding, 2.14.9).
ColorRange fixed_point_bytes(const ColorRange &value, double float_roundings = 1.0);
// Alpha test on a fragment whose alpha byte may be any in [lo, hi]: whether it may pass,
// and whether it may fail.
void alpha_test_outcomes(const FragmentOps &ops, double alpha_lo_byte, double alpha_hi_byte,
                         bool &may_pass, bool &may_fail);
bool alpha_test_ideal(const FragmentOps &ops, double alpha); // alpha in 8-bit units, exact

// A fragment a conforming implementation may produce: its colour (unrounded, 8-bit units)
// and window z.
struct CanvasFragment {
    ColorRange color;
    double depth = 0.0;
};

// One source of fragments in a Canvas.
class CanvasLayer {
  public:
    virtual ~CanvasLayer() = default;
    // Whether the layer's exact rule writes a fragment at (x, y), its exact colour and depth.
    virtual bool ideal(int x, int y, Color &color, double &depth) const = 0;
    // The fragments a conforming implementation may produce at (x, y), and whether it may
    // produce none there at all.
    virtual void candidates(int x, int y, std::vector<CanvasFragment> &out,
                            bool &may_be_absent) const = 0;
    virtual std::string describe(int x, int y) const = 0;
    FragmentOps ops;
};

// glDrawPixels(width, height, GL_RGBA, type, pixels) at window raster position (xrp, yrp)
// with glPixelZoom(zoom_x, zoom_y) (both > 0). type GL_BYTE or GL_UNSIGNED_BYTE; row_length,
// skip_pixels, skip_rows as GL_UNPACK_*; rows bottom-up, 4-byte rows need no padding.
class DrawPixelsLayer : public CanvasLayer {
  public:
    DrawPixelsLayer(double xrp, double yrp, double zoom_x, double zoom_y, int width, int height,
                    int type, const void *pixels, int row_length, int skip_pixels, int skip_rows);
    bool ideal(int x, int y, Color &color, double &depth) const override;
    void candidates(int x, int y, std::vector<CanvasFragment> &out,
                    bool &may_be_absent) const override;
    std::string describe(int x, int y) const override;

  private:
    double xrp_, yrp_, zx_, zy_;
    int width_, height_, type_;
    std::vector<ColorRange> group_; // per pixel group: [ideal in lo, latitude range in hi]
    std::vector<Color> ideal_;
};

// Depth test comparison (GL 2.1 4.1.6) of a fragment's z with the stored one.
bool depth_passes(int func, double z, double stored);

// The clear colour (and clear depth 1), then layers in order: alpha test, depth test, blending
// or replacement, depth write, as GL 2.1 chapter 4 orders them.
class Canvas : public PixelModel {
  public:
    explicit Canvas(const Color &clear_color) : clear_(clear_color) {}
    void add(std::shared_ptr<const CanvasLayer> layer) { layers_.push_back(std::move(layer)); }

    Color ideal(int x, int y) const override;
    ColorRange bounds(int x, int y) const override;
    std::string describe(int x, int y) const override;

  private:
    Color clear_;
    std::vector<std::shared_ptr<const CanvasLayer>> layers_;
};

} // namespace gt::ref
