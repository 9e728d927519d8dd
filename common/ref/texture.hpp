// A texture image as the reference sees it: 8-bit RGBA texels, rows bottom-up.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace gt::ref {

using Texel = glm::u8vec4;

struct Texture2D {
    int width = 0;
    int height = 0;
    std::vector<Texel> texels; // width * height, row j = t from bottom

    const Texel &at(int i, int j) const { return texels[static_cast<size_t>(j) * width + i]; }
};

// components 3 (alpha reads as 1, GL 2.1 table 3.20) or 4.
Texture2D make_texture_2d(int width, int height, int components, const std::uint8_t *data);

} // namespace gt::ref
