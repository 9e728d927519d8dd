#include "gl_tokens.hpp"

#include <cstdio>

namespace gt::ref {

std::string token_name(int token) {
    switch (token) {
#define GT_TOKEN(t)                                                                                \
    case t:                                                                                        \
        return #t;
        GT_TOKEN(GL_NEAREST)
        GT_TOKEN(GL_LINEAR)
        GT_TOKEN(GL_NEAREST_MIPMAP_NEAREST)
        GT_TOKEN(GL_LINEAR_MIPMAP_NEAREST)
        GT_TOKEN(GL_NEAREST_MIPMAP_LINEAR)
        GT_TOKEN(GL_LINEAR_MIPMAP_LINEAR)
        GT_TOKEN(GL_REPEAT)
        GT_TOKEN(GL_MIRRORED_REPEAT)
        GT_TOKEN(GL_CLAMP)
        GT_TOKEN(GL_CLAMP_TO_EDGE)
        GT_TOKEN(GL_CLAMP_TO_BORDER)
        GT_TOKEN(GL_RGB)
        GT_TOKEN(GL_RGBA)
        GT_TOKEN(GL_LUMINANCE)
        GT_TOKEN(GL_LUMINANCE_ALPHA)
        GT_TOKEN(GL_ALPHA)
        GT_TOKEN(GL_INTENSITY)
        GT_TOKEN(GL_TEXTURE_1D)
        GT_TOKEN(GL_TEXTURE_2D)
        GT_TOKEN(GL_TEXTURE_3D)
        GT_TOKEN(GL_TEXTURE_CUBE_MAP)
        GT_TOKEN(GL_REPLACE)
        GT_TOKEN(GL_MODULATE)
        GT_TOKEN(GL_DECAL)
        GT_TOKEN(GL_BLEND)
        GT_TOKEN(GL_ADD)
        GT_TOKEN(GL_COMBINE)
        GT_TOKEN(GL_ADD_SIGNED)
        GT_TOKEN(GL_INTERPOLATE)
        GT_TOKEN(GL_SUBTRACT)
        GT_TOKEN(GL_DOT3_RGB)
        GT_TOKEN(GL_DOT3_RGBA)
        GT_TOKEN(GL_TEXTURE)
        GT_TOKEN(GL_CONSTANT)
        GT_TOKEN(GL_PRIMARY_COLOR)
        GT_TOKEN(GL_PREVIOUS)
        GT_TOKEN(GL_TEXTURE0)
        GT_TOKEN(GL_TEXTURE1)
        GT_TOKEN(GL_TEXTURE2)
#undef GT_TOKEN
    default: {
        char hex[16];
        std::snprintf(hex, sizeof hex, "0x%04X", static_cast<unsigned>(token));
        return hex;
    }
    }
}

} // namespace gt::ref
