#include "verify.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gt {

std::string Verdict::reason() const {
    if (pass()) return "ok";
    if (unset) return std::to_string(unset) + " pixels not described by the reference";
    static const char *channel = "RGBA";
    return std::to_string(outside) + " pixels outside the bound" +
           (stopped_at_first ? " (verification stopped at the first)" : "") + ", worst " +
           channel[worst_channel] +
           " at (" + std::to_string(worst_x) + ", " + std::to_string(worst_y) +
           "): " + std::to_string(worst_value) + " not in [" + std::to_string(worst_lo) + ", " +
           std::to_string(worst_hi) + "] (by " + std::to_string(worst_excess) + ")" +
           (worst_source.empty() ? "" : "; value from: " + worst_source);
}

Verdict verify(const ref::Expectation &expect, const Image &image, Image *mask,
               VerifyExtent extent, bool bounds_everywhere) {
    Verdict v;
    if (image.width != expect.width() || image.height != expect.height()) {
        v.unset = static_cast<long>(expect.width()) * expect.height();
        return v;
    }
    if (mask) *mask = Image(image.width, image.height);
    double sum = 0, sum_sq = 0;
    for (int y = 0; y < image.height && !v.stopped_at_first; ++y) {
        for (int x = 0; x < image.width; ++x) {
            ++v.pixels;
            const std::uint8_t *px = image.pixel(x, y);
            if (mask) {
                std::uint8_t *m = mask->pixel(x, y);
                for (int c = 0; c < 3; ++c)
                    m[c] = px[c] / 4;
                m[3] = 255;
            }
            if (!expect.is_set(x, y)) {
                ++v.unset;
                continue;
            }
            const ref::Color &ideal = expect.ideal(x, y);
            bool near_ideal = true;
            for (int c = 0; c < 4; ++c) {
                const double e = std::abs(px[c] - ideal[c]);
                v.max_error = std::max(v.max_error, e);
                sum += e;
                sum_sq += e * e;
                near_ideal = near_ideal && e <= 0.5; // the correctly rounded ideal: conforming
            }
            if (near_ideal && !bounds_everywhere) continue;
            glm::u8vec4 lo, hi;
            expect.byte_bounds(x, y, lo, hi);
            bool inside = true;
            for (int c = 0; c < 4; ++c) {
                const int excess = std::max(lo[c] - px[c], px[c] - hi[c]);
                if (excess <= 0) continue;
                inside = false;
                if (excess > v.worst_excess) {
                    v.worst_excess = excess;
                    v.worst_x = x;
                    v.worst_y = y;
                    v.worst_channel = c;
                    v.worst_value = px[c];
                    v.worst_lo = lo[c];
                    v.worst_hi = hi[c];
                }
            }
            if (!inside) {
                ++v.outside;
                if (mask) *reinterpret_cast<glm::u8vec4 *>(mask->pixel(x, y)) = {255, 0, 0, 255};
                if (extent == VerifyExtent::stop_at_first_outside) {
                    v.stopped_at_first = true;
                    break;
                }
            }
        }
    }
    if (v.worst_x >= 0) v.worst_source = expect.describe(v.worst_x, v.worst_y);
    const double channels = 4.0 * std::max<long>(1, v.pixels - v.unset);
    v.mean_error = sum / channels;
    const double mse = sum_sq / channels;
    v.psnr =
        mse > 0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();
    return v;
}

Image amplified_difference(const ref::Expectation &expect, const Image &image) {
    Image out(image.width, image.height);
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            std::uint8_t *d = out.pixel(x, y);
            d[3] = 255;
            if (!expect.is_set(x, y)) {
                d[2] = 255; // undescribed pixels show blue
                continue;
            }
            for (int c = 0; c < 3; ++c) {
                const double e = std::abs(image.pixel(x, y)[c] - expect.ideal(x, y)[c]);
                d[c] = static_cast<std::uint8_t>(std::min(255.0, std::round(e * 16.0)));
            }
        }
    }
    return out;
}

} // namespace gt
