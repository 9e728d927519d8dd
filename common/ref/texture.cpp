#include "texture.hpp"

#include "gl_tokens.hpp"

#include <stdexcept>
#include <string>

namespace gt::ref {

int Texture::dimensions() const {
    switch (target) {
    case GL_TEXTURE_1D:
        return 1;
    case GL_TEXTURE_3D:
        return 3;
    default:
        return 2;
    }
}

int format_components(int base_format) {
    switch (base_format) {
    case GL_LUMINANCE:
    case GL_ALPHA:
    case GL_INTENSITY:
        return 1;
    case GL_LUMINANCE_ALPHA:
        return 2;
    case GL_RGB:
        return 3;
    case GL_RGBA:
        return 4;
    default:
        throw std::invalid_argument("texture: base format " + token_name(base_format) +
                                    " is not RGB, RGBA, LUMINANCE, LUMINANCE_ALPHA, ALPHA or "
                                    "INTENSITY");
    }
}

Texel expand_texel(int base_format, const std::uint8_t *p) {
    switch (base_format) {
    case GL_LUMINANCE:
        return {p[0], p[0], p[0], 255};
    case GL_ALPHA:
        return {0, 0, 0, p[0]};
    case GL_INTENSITY:
        return {p[0], p[0], p[0], p[0]};
    case GL_LUMINANCE_ALPHA:
        return {p[0], p[0], p[0], p[1]};
    case GL_RGB:
        return {p[0], p[1], p[2], 255};
    default:
        return {p[0], p[1], p[2], p[3]};
    }
}

Level make_level(int width, int height, int depth, int base_format, const std::uint8_t *data) {
    if (width <= 0 || height <= 0 || depth <= 0)
        throw std::invalid_argument("texture: size " + std::to_string(width) + "x" +
                                    std::to_string(height) + "x" + std::to_string(depth) +
                                    " is not positive");
    const int n = format_components(base_format);
    Level level;
    level.width = width;
    level.height = height;
    level.depth = depth;
    level.texels.resize(static_cast<size_t>(width) * height * depth);
    for (size_t k = 0; k < level.texels.size(); ++k)
        level.texels[k] = expand_texel(base_format, data + k * n);
    return level;
}

Texture make_texture(int target, int base_format, Level level0) {
    Texture tex;
    tex.target = target;
    tex.base_format = base_format;
    tex.faces.assign(target == GL_TEXTURE_CUBE_MAP ? 6 : 1, std::vector<Level>{level0});
    return tex;
}

Texture make_texture_2d(int width, int height, int components, const std::uint8_t *data) {
    if (components != 3 && components != 4)
        throw std::invalid_argument("texture: need 3 or 4 components");
    const int format = components == 4 ? GL_RGBA : GL_RGB;
    return make_texture(GL_TEXTURE_2D, format, make_level(width, height, 1, format, data));
}

void set_level(Texture &tex, int level, Level image) {
    if (tex.target != GL_TEXTURE_1D && tex.target != GL_TEXTURE_2D)
        throw std::invalid_argument("set_level: the texture is " + token_name(tex.target) +
                                    ", not GL_TEXTURE_1D or GL_TEXTURE_2D");
    if (level < 0 || level > kMaxTextureLevel)
        throw std::invalid_argument("set_level: level " + std::to_string(level) +
                                    " is outside 0.." + std::to_string(kMaxTextureLevel) +
                                    " (log2 of GL_MAX_TEXTURE_SIZE 16384)");
    if (tex.target == GL_TEXTURE_1D && image.height != 1)
        throw std::invalid_argument("set_level: a GL_TEXTURE_1D level is one texel high, not " +
                                    std::to_string(image.height));
    std::vector<Level> &levels = tex.faces.at(0);
    if (level >= static_cast<int>(levels.size()))
        levels.resize(static_cast<size_t>(level) + 1, Level{0, 1, 1, {}});
    levels[static_cast<size_t>(level)] = std::move(image);
}

} // namespace gt::ref
