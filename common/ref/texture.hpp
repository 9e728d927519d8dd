// Texture images as the reference sees them: every texel expanded to 8-bit RGBA the way GL 2.1
// table 3.20 reads it (RGB: A = 1; LUMINANCE: R = G = B = L, A = 1; ALPHA: R = G = B = 0;
// INTENSITY: R = G = B = A = I), the base format kept because the texture environment
// (table 3.22) depends on it. Rows bottom-up.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace gt::ref {

using Texel = glm::u8vec4;

// One mipmap level (of one cube face): width x height x depth texels, i fastest, then j, k.
// width 0: no image was specified at this level (a gap set_level left below a higher one).
struct Level {
    int width = 0;
    int height = 1;
    int depth = 1;
    std::vector<Texel> texels;

    size_t index(int i, int j, int k = 0) const {
        return (static_cast<size_t>(k) * height + j) * width + i;
    }
    const Texel &at(int i, int j, int k = 0) const { return texels[index(i, j, k)]; }
    Texel &at(int i, int j, int k = 0) { return texels[index(i, j, k)]; }
    bool has_image() const { return width > 0; }
};

// A texture object's images: faces[f][l] is level l of face f. One face unless the target is
// GL_TEXTURE_CUBE_MAP, whose faces follow the token order +X, -X, +Y, -Y, +Z, -Z.
struct Texture {
    int target = 0x0DE1;      // GL_TEXTURE_2D
    int base_format = 0x1908; // GL_RGBA
    std::vector<std::vector<Level>> faces;

    const Level &level(int l, int face = 0) const { return faces[face][l]; }
    int level_count() const { return faces.empty() ? 0 : static_cast<int>(faces[0].size()); }
    int dimensions() const; // 1, 2 or 3 (a cube map's faces are 2D)
};

// Components per texel of GL_RGB, GL_RGBA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA or
// GL_INTENSITY.
int format_components(int base_format);
// One client texel in base_format (format_components bytes) as the RGBA the sampler sees.
Texel expand_texel(int base_format, const std::uint8_t *p);

// A level from client memory: width x height x depth texels of base_format, unpack alignment 1.
Level make_level(int width, int height, int depth, int base_format, const std::uint8_t *data);

// A texture whose only level is level 0 (mipmap builders add the rest).
Texture make_texture(int target, int base_format, Level level0);

// A 2D texture, level 0 only. components 3 (GL_RGB) or 4 (GL_RGBA).
Texture make_texture_2d(int width, int height, int components, const std::uint8_t *data);

// The highest level glTexImage accepts on Mesa 22.3.6's llvmpipe and softpipe:
// log2(GL_MAX_TEXTURE_SIZE = 16384) (GL 2.1 section 3.8.1: a higher level is INVALID_VALUE).
constexpr int kMaxTextureLevel = 14;

// glTexImage1D/2D(target, level, ...) of a 1D or 2D texture: level `level` becomes image (in
// the texture's base format), replacing one that was there; levels between the last one and
// it stay without an image. Any size is stored, as GL stores it: whether the levels form a
// complete chain (GL 2.1 section 3.8.10) is check_complete's question when a sampler reads
// them. Throws std::invalid_argument for a level outside 0..kMaxTextureLevel, a cube map or 3D
// texture, or a 1D image more than one texel high.
void set_level(Texture &tex, int level, Level image);

} // namespace gt::ref
