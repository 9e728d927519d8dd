#include "reference_views.hpp"

#include <algorithm>
#include <cmath>

namespace gt {

std::unique_ptr<gt_expect> make_expectation(const gt_demo &demo,
                                            const std::vector<gt_value> &values, int width,
                                            int height, const std::string &renderer,
                                            std::string *error) {
    if (!demo.reference) {
        *error = std::string(demo.name) +
                 " declares no reference(), so nothing can be verified (docs/authoring.md)";
        return nullptr;
    }
    auto e = std::make_unique<gt_expect>(gt_expect{ref::Expectation(width, height), {}, renderer});
    demo.reference(values.data(), e.get());
    if (!e->error.empty()) {
        *error = e->error;
        return nullptr;
    }
    return e;
}

Image ideal_image(const ref::Expectation &expect) {
    Image out(expect.width(), expect.height());
    for (int y = 0; y < out.height; ++y) {
        for (int x = 0; x < out.width; ++x) {
            std::uint8_t *d = out.pixel(x, y);
            if (!expect.is_set(x, y)) {
                d[2] = d[3] = 255;
                continue;
            }
            for (int c = 0; c < 4; ++c)
                d[c] = static_cast<std::uint8_t>(
                    std::clamp(std::round(expect.ideal(x, y)[c]), 0.0, 255.0));
        }
    }
    return out;
}

void bounds_images(const ref::Expectation &expect, Image &lo, Image &hi) {
    lo = Image(expect.width(), expect.height());
    hi = Image(expect.width(), expect.height());
    for (int y = 0; y < lo.height; ++y) {
        for (int x = 0; x < lo.width; ++x) {
            std::uint8_t *l = lo.pixel(x, y), *h = hi.pixel(x, y);
            if (!expect.is_set(x, y)) {
                l[2] = l[3] = h[2] = h[3] = 255;
                continue;
            }
            glm::u8vec4 a, b;
            expect.byte_bounds(x, y, a, b);
            for (int c = 0; c < 4; ++c)
                l[c] = a[c], h[c] = b[c];
        }
    }
}

} // namespace gt
