// The images that show a render against its reference: the ideal (what the formula says),
// the amplified difference and the mask of pixels outside the bound. The gallery shows them
// as files, the window (key V) on screen.
#pragma once

#include "gt_demo.h"
#include "image.hpp"
#include "ref/c_api.hpp"
#include "ref/expectation.hpp"

#include <memory>
#include <string>
#include <vector>

namespace gt {

// The demo's reference() for one state, at width x height for `renderer` (llvmpipe, softpipe:
// glGenerateMipmap depends on it), or nullptr with the reason in *error.
std::unique_ptr<gt_expect> make_expectation(const gt_demo &demo,
                                            const std::vector<gt_value> &values, int width,
                                            int height, const std::string &renderer,
                                            std::string *error);

// The reference's ideal color of every pixel, rounded to bytes; undescribed pixels are blue.
Image ideal_image(const ref::Expectation &expect);

// The lowest and the highest byte the reference accepts at every pixel (undescribed pixels
// blue in both), computed at every pixel: for comparing two versions of a reference.
void bounds_images(const ref::Expectation &expect, Image &lo, Image &hi);

} // namespace gt
