#include "gl_tokens.hpp"

#include "sampling.hpp"
#include "texenv.hpp"
#include "texgen.hpp"

#include <cstdio>

namespace gt::ref {

// The reference's headers write GL's initial state as hex literals (they include no GL header:
// the reference speaks the tokens, it links no GL). Checked here, where GL's headers are, at
// compile time.
static_assert(Sampler{}.wrap_s == GL_REPEAT && Sampler{}.wrap_t == GL_REPEAT &&
                  Sampler{}.wrap_r == GL_REPEAT,
              "GL_TEXTURE_WRAP_S/T/R start as GL_REPEAT");
static_assert(Sampler{}.min_filter == GL_NEAREST_MIPMAP_LINEAR,
              "GL_TEXTURE_MIN_FILTER starts as GL_NEAREST_MIPMAP_LINEAR");
static_assert(Sampler{}.mag_filter == GL_LINEAR, "GL_TEXTURE_MAG_FILTER starts as GL_LINEAR");
static_assert(TexEnv{}.mode == GL_MODULATE && TexEnv{}.combine_rgb == GL_MODULATE &&
                  TexEnv{}.combine_alpha == GL_MODULATE,
              "GL_TEXTURE_ENV_MODE, GL_COMBINE_RGB/ALPHA start as GL_MODULATE");
static_assert(TexEnv{}.source_rgb[0] == GL_TEXTURE && TexEnv{}.source_rgb[1] == GL_PREVIOUS &&
                  TexEnv{}.source_rgb[2] == GL_CONSTANT && TexEnv{}.source_alpha[0] == GL_TEXTURE &&
                  TexEnv{}.source_alpha[1] == GL_PREVIOUS &&
                  TexEnv{}.source_alpha[2] == GL_CONSTANT,
              "GL_SRCn_RGB/ALPHA start as GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT");
static_assert(TexEnv{}.operand_rgb[0] == GL_SRC_COLOR && TexEnv{}.operand_rgb[1] == GL_SRC_COLOR &&
                  TexEnv{}.operand_rgb[2] == GL_SRC_ALPHA &&
                  TexEnv{}.operand_alpha[0] == GL_SRC_ALPHA &&
                  TexEnv{}.operand_alpha[1] == GL_SRC_ALPHA &&
                  TexEnv{}.operand_alpha[2] == GL_SRC_ALPHA,
              "GL_OPERANDn_RGB/ALPHA's initial values");
static_assert(TexUnit{}.base_format == GL_RGBA, "a unit's texture defaults to GL_RGBA");
static_assert(TexGen{}.mode[0] == GL_EYE_LINEAR && TexGen{}.mode[3] == GL_EYE_LINEAR,
              "GL_TEXTURE_GEN_MODE starts as GL_EYE_LINEAR");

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
