// The C API of gt_ref.h over the C++ reference: textures, samplers, single pixels. Scenes,
// texture environments and matrices are in c_api_scene.cpp.
#include "c_api.hpp"
#include "filter.hpp"
#include "gl_tokens.hpp"
#include "mipmap.hpp"
#include "screen_quad.hpp"

#include <algorithm>
#include <exception>
#include <stdexcept>

namespace gt::ref {
namespace {
thread_local std::string texture_error;
}
void record_texture_error(const std::string &what) {
    texture_error = what;
}
void throw_missing_texture() {
    throw std::invalid_argument(
        "reference: texture could not be made: " +
        (texture_error.empty() ? std::string("unknown reason") : texture_error));
}
const std::shared_ptr<const Texture> &texture_of(const gt_ref_texture *texture) {
    if (!texture) throw_missing_texture();
    if (!texture->error.empty())
        throw std::invalid_argument("reference: texture could not be made: " + texture->error);
    return texture->texture;
}
} // namespace gt::ref

using gt::ref::record_errors;
using gt::ref::texture_of;

namespace {
template <class F> gt_ref_texture *make_texture(F &&f) {
    try {
        return new gt_ref_texture{std::make_shared<const gt::ref::Texture>(f()), {}};
    } catch (const std::exception &e) {
        gt::ref::record_texture_error(e.what());
        return nullptr; // its first use reports the reason
    }
}
} // namespace

gt::ref::Sampler gt::ref::to_sampler(const gt_ref_sampler &s) {
    gt::ref::Sampler smp;
    smp.wrap_s = s.wrap_s;
    smp.wrap_t = s.wrap_t;
    smp.wrap_r = s.wrap_r;
    smp.min_filter = s.min_filter;
    smp.mag_filter = s.mag_filter;
    for (int c = 0; c < 4; ++c)
        smp.border[c] = static_cast<double>(s.border_color[c]) * 255.0;
    smp.lod_bias = s.lod_bias;
    smp.min_lod = s.min_lod;
    smp.max_lod = s.max_lod;
    smp.base_level = s.base_level;
    smp.max_level = s.max_level;
    smp.max_anisotropy = s.max_anisotropy;
    return smp;
}

using gt::ref::to_sampler;

extern "C" {

gt_ref_sampler gt_ref_sampler_defaults(void) {
    const gt::ref::Sampler d;
    gt_ref_sampler s{};
    s.wrap_s = d.wrap_s;
    s.wrap_t = d.wrap_t;
    s.wrap_r = d.wrap_r;
    s.min_filter = d.min_filter;
    s.mag_filter = d.mag_filter;
    s.lod_bias = static_cast<float>(d.lod_bias);
    s.min_lod = static_cast<float>(d.min_lod);
    s.max_lod = static_cast<float>(d.max_lod);
    s.base_level = d.base_level;
    s.max_level = d.max_level;
    s.max_anisotropy = static_cast<float>(d.max_anisotropy);
    return s;
}

gt_ref_texture *gt_ref_texture_2d(int width, int height, int components,
                                  const unsigned char *texels) {
    return make_texture(
        [&] { return gt::ref::make_texture_2d(width, height, components, texels); });
}

gt_ref_texture *gt_ref_texture_image(int target, int format, int width, int height, int depth,
                                     const unsigned char *texels) {
    return make_texture([&] {
        if (target != GL_TEXTURE_1D && target != GL_TEXTURE_2D && target != GL_TEXTURE_3D)
            throw std::invalid_argument("texture target " + gt::ref::token_name(target) +
                                        " is not GL_TEXTURE_1D, _2D or _3D");
        return gt::ref::make_texture(target, format,
                                     gt::ref::make_level(width, height, depth, format, texels));
    });
}

gt_ref_texture *gt_ref_texture_cube(int format, int size, const unsigned char *const faces[6]) {
    return make_texture([&] {
        gt::ref::Texture tex = gt::ref::make_texture(
            GL_TEXTURE_CUBE_MAP, format, gt::ref::make_level(size, size, 1, format, faces[0]));
        for (int f = 1; f < 6; ++f)
            tex.faces[f][0] = gt::ref::make_level(size, size, 1, format, faces[f]);
        return tex;
    });
}

gt_ref_texture *gt_ref_texture_glu_mipmaps(int target, int format, int width, int height, int depth,
                                           const unsigned char *texels) {
    return make_texture(
        [&] { return gt::ref::glu_build_mipmaps(target, format, width, height, depth, texels); });
}

void gt_ref_texture_set_level(gt_ref_texture *texture, int level, int width, int height,
                              const unsigned char *texels) {
    // NULL keeps its constructor's reason; a handle that failed before keeps its first error.
    if (!texture || !texture->error.empty()) return;
    try {
        if (!texels) throw std::invalid_argument("no texels");
        auto copy = std::make_shared<gt::ref::Texture>(*texture->texture);
        gt::ref::set_level(*copy, level,
                           gt::ref::make_level(width, height, 1, copy->base_format, texels));
        texture->texture = copy; // expectations made before keep the levels they saw
    } catch (const std::exception &e) {
        texture->error = "gt_ref_texture_set_level(level " + std::to_string(level) + ", " +
                         std::to_string(width) + "x" + std::to_string(height) + "): " + e.what();
    }
}

void gt_ref_texture_generate_mipmaps(gt_expect *expect, gt_ref_texture *texture) {
    record_errors(expect, [&] {
        texture_of(texture);
        gt::ref::MipmapGenerator generator;
        if (expect->renderer == "llvmpipe")
            generator = gt::ref::MipmapGenerator::llvmpipe;
        else if (expect->renderer == "softpipe")
            generator = gt::ref::MipmapGenerator::softpipe;
        else
            throw std::invalid_argument("reference: glGenerateMipmap is known for llvmpipe and "
                                        "softpipe, not for renderer '" +
                                        expect->renderer + "'");
        // A new texture: expectations made before keep the levels they saw.
        auto copy = std::make_shared<gt::ref::Texture>(*texture->texture);
        gt::ref::generate_mipmaps(*copy, generator);
        texture->texture = copy;
    });
}

void gt_ref_texture_free(gt_ref_texture *texture) {
    delete texture;
}

int gt_expect_width(const gt_expect *expect) {
    return expect->impl.width();
}
int gt_expect_height(const gt_expect *expect) {
    return expect->impl.height();
}

void gt_expect_texture_2d(gt_expect *expect, int x, int y, const gt_ref_texture *texture,
                          const gt_ref_sampler *sampler, double s, double t, double dsdx,
                          double dtdx, double dsdy, double dtdy) {
    record_errors(expect, [&] {
        const auto &tex = texture_of(texture);
        if (!sampler) throw std::invalid_argument("reference: gt_expect_texture_2d: no sampler");
        const gt::ref::Sampler smp = to_sampler(*sampler);
        gt::ref::check_complete(*tex, smp); // before reading its base level
        const gt::ref::Level &base = tex->level(smp.base_level);
        const gt::ref::TexelDerivatives d = gt::ref::texel_derivatives(
            {dsdx, dtdx, 0}, {dsdy, dtdy, 0}, 2, {base.width, base.height, 1});
        expect->impl.set_texture_sample(x, y, tex, smp, {s, t, 0}, &d, 1);
    });
}

void gt_ref_texture_lookup_lod(gt_expect *expect, const gt_ref_texture *texture,
                               const gt_ref_sampler *sampler, double s, double t, double lod,
                               double value[4], double lo[4], double hi[4]) {
    for (int c = 0; c < 4; ++c)
        value[c] = lo[c] = hi[c] = 0.0;
    record_errors(expect, [&] {
        if (!texture) gt::ref::throw_missing_texture();
        if (!sampler)
            throw std::invalid_argument("reference: gt_ref_texture_lookup_lod: no sampler");
        const gt::ref::Sampler smp = to_sampler(*sampler);
        gt::ref::check_complete(*texture->texture, smp);
        const gt::ref::Color ideal = gt::ref::sample_lod(*texture->texture, smp, 0, {s, t, 0}, lod);
        // Unrounded: the value is a float in the shader, never a framebuffer byte.
        const gt::ref::ColorRange range =
            gt::ref::sample_lod_range_unrounded(*texture->texture, smp, 0, {s, t, 0}, lod, lod);
        for (int c = 0; c < 4; ++c) {
            value[c] = ideal[c] / 255.0;
            lo[c] = std::min(range.lo[c], ideal[c]) / 255.0;
            hi[c] = std::max(range.hi[c], ideal[c]) / 255.0;
        }
    });
}

void gt_expect_fullscreen_quad(gt_expect *expect, const gt_ref_texture *texture,
                               const gt_ref_sampler *sampler, double s0, double t0, double s1,
                               double t1) {
    record_errors(expect, [&] {
        gt::ref::expect_fullscreen_quad(expect->impl, texture_of(texture), to_sampler(*sampler),
                                        {s0, t0}, {s1, t1});
    });
}

void gt_expect_color(gt_expect *expect, int x, int y, const float rgba[4]) {
    gt_expect_color_from(expect, x, y, rgba, nullptr);
}

void gt_expect_color_from(gt_expect *expect, int x, int y, const float rgba[4],
                          const char *source) {
    record_errors(expect, [&] {
        expect->impl.set_color(x, y, gt::ref::Color(rgba[0], rgba[1], rgba[2], rgba[3]) * 255.0,
                               source ? source : "");
    });
}

} // extern "C"
