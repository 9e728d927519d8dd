// A texture's mipmap chain as GL holds it, and what it costs against its image (the slide
// "Mipmapping: Memory requirements": not twice the bytes, a third more). Read back from GL,
// not computed from the sizes a demo meant to upload: the figure is the texture in use.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace gt {

struct GlMipChain {
    std::vector<std::pair<int, int>> sizes; // width, height of level 0, 1, ...
    long texels() const;                    // the sum over the levels
};

// The levels of the texture bound to target (GL_TEXTURE_1D or _2D) as
// glGetTexLevelParameteriv(GL_TEXTURE_WIDTH, _HEIGHT) reports them, from level 0 up to the
// first level without an image (width 0).
GlMipChain gl_mip_chain(unsigned target);

// "64x64 32x32 16x16 8x8 4x4 2x2 1x1 = 5461 texels, +33.33% over level 0's 4096": each
// level's size, their total and how much more it is than base_texels (base_name says whose:
// "level 0's", "the image's").
std::string mip_chain_text(const GlMipChain &chain, const char *base_name, long base_texels);

} // namespace gt
