#include "texture.hpp"

#include <stdexcept>

namespace gt::ref {

Texture2D make_texture_2d(int width, int height, int components, const std::uint8_t *data) {
    if (width <= 0 || height <= 0 || (components != 3 && components != 4))
        throw std::invalid_argument("texture: need width, height > 0 and 3 or 4 components");
    Texture2D tex;
    tex.width = width;
    tex.height = height;
    tex.texels.resize(static_cast<size_t>(width) * height);
    for (size_t k = 0; k < tex.texels.size(); ++k) {
        const std::uint8_t *p = data + k * components;
        tex.texels[k] = Texel(p[0], p[1], p[2], components == 4 ? p[3] : 255);
    }
    return tex;
}

} // namespace gt::ref
