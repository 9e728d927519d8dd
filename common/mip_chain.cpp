#include "mip_chain.hpp"

#include <GL/gl.h>

#include <cstdio>

namespace gt {

long GlMipChain::texels() const {
    long n = 0;
    for (const auto &[w, h] : sizes)
        n += static_cast<long>(w) * h;
    return n;
}

GlMipChain gl_mip_chain(unsigned target) {
    GlMipChain chain;
    GLint max_size = 0; // levels above log2 of it are GL_INVALID_VALUE (GL 2.1 section 3.8.1)
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
    for (GLint level = 0; (1L << level) <= max_size; ++level) {
        GLint w = 0, h = 0;
        glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &w);
        glGetTexLevelParameteriv(target, level, GL_TEXTURE_HEIGHT, &h);
        if (w == 0) break;
        chain.sizes.emplace_back(w, h);
    }
    return chain;
}

std::string mip_chain_text(const GlMipChain &chain, const char *base_name, long base_texels) {
    std::string text;
    for (const auto &[w, h] : chain.sizes)
        text += (text.empty() ? "" : " ") + std::to_string(w) + "x" + std::to_string(h);
    char total[128];
    snprintf(total, sizeof total, " = %ld texels, %+.2f%% over %s %ld", chain.texels(),
             100.0 * static_cast<double>(chain.texels() - base_texels) /
                 static_cast<double>(base_texels),
             base_name, base_texels);
    return text + total;
}

} // namespace gt
