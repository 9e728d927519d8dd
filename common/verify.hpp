// Compares a rendered image with the reference's expectation: first against the ideal image
// (any byte within rounding of the ideal value is conforming), then, only for the pixels that
// fail that, against the per-pixel interval of conforming results.
#pragma once

#include "image.hpp"
#include "ref/expectation.hpp"

#include <string>

namespace gt {

struct Verdict {
    long pixels = 0;
    long outside = 0;      // pixels with a channel outside its interval
    long unset = 0;        // pixels the reference did not describe
    double max_error = 0;  // max |byte - ideal| over all channels, 8-bit units
    double mean_error = 0; // mean |byte - ideal| over all channels
    double psnr = 0;       // against the ideal image, dB (infinity when identical)
    int worst_excess = 0;  // how far the worst outside channel lies beyond its interval
    int worst_x = -1, worst_y = -1, worst_channel = -1;
    int worst_value = 0, worst_lo = 0, worst_hi = 0;
    // What the worst pixel's value came from (Expectation::describe): "clear colour (0.3, 0.3,
    // 0.3, 1)", "texture unit 0 (...)", ...; empty when nothing is outside.
    std::string worst_source;
    bool stopped_at_first = false; // verify(..., stop_at_first_outside): `outside` is then 1

    bool pass() const { return outside == 0 && unset == 0; }
    // "ok" or "1234 pixels outside the bound, worst R at (3, 4): 200 not in [10, 12] (by 188);
    // value from: clear colour (0.3, 0.3, 0.3, 1)"
    std::string reason() const;
};

// Whether to judge every pixel, or stop at the first one outside its bound: the mutation and
// token-change tests ask only whether a change is noticed, and a noticed change would
// otherwise pay for bounds at every pixel it moved.
enum class VerifyExtent { every_pixel, stop_at_first_outside };

// mask, when given, receives a failure mask: outside pixels red, the rest the render dimmed.
// bounds_everywhere: compute and check each pixel's bounds even where it is within 0.5 of the
// ideal (which is conforming: the skip --no-skips turns off).
Verdict verify(const ref::Expectation &expect, const Image &image, Image *mask = nullptr,
               VerifyExtent extent = VerifyExtent::every_pixel, bool bounds_everywhere = false);

// |image - ideal| per channel, amplified 16x, alpha opaque: where the render strays, visibly.
Image amplified_difference(const ref::Expectation &expect, const Image &image);

} // namespace gt
