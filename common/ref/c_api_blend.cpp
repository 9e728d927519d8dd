// The C API of gt_ref.h's blending block over blend.hpp: fragment ops and canvases.
#include "blend.hpp"
#include "c_api.hpp"
#include "gl_tokens.hpp"
#include "quad_layer.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <memory>
#include <stdexcept>

struct gt_ref_canvas {
    gt_expect *expect;
    std::shared_ptr<gt::ref::Canvas> canvas;
};

using gt::ref::record_errors;

namespace {
gt::ref::FragmentOps to_ops(const gt_ref_fragment_ops &o) {
    gt::ref::FragmentOps ops;
    ops.blend = o.blend != 0;
    ops.src_factor = o.src_factor;
    ops.dst_factor = o.dst_factor;
    ops.alpha_test = o.alpha_test != 0;
    ops.alpha_func = o.alpha_func;
    ops.alpha_ref = o.alpha_ref; // the float glAlphaFunc was given
    ops.write_alpha = o.write_alpha != 0;
    ops.depth_test = o.depth_test != 0;
    ops.depth_func = o.depth_func;
    ops.depth_mask = o.depth_mask != 0;
    return ops;
}
} // namespace

extern "C" {

gt_ref_fragment_ops gt_ref_fragment_ops_defaults(void) {
    const gt::ref::FragmentOps d;
    gt_ref_fragment_ops o{};
    o.blend = d.blend;
    o.src_factor = d.src_factor;
    o.dst_factor = d.dst_factor;
    o.alpha_test = d.alpha_test;
    o.alpha_func = d.alpha_func;
    o.alpha_ref = static_cast<float>(d.alpha_ref);
    o.write_alpha = d.write_alpha;
    o.depth_test = d.depth_test;
    o.depth_func = d.depth_func;
    o.depth_mask = d.depth_mask;
    return o;
}

gt_ref_canvas *gt_ref_canvas_begin(gt_expect *expect, const float c[4]) {
    auto *canvas = new gt_ref_canvas{expect, nullptr};
    record_errors(expect, [&] {
        canvas->canvas = std::make_shared<gt::ref::Canvas>(
            gt::ref::Color(c[0] * 255.0, c[1] * 255.0, c[2] * 255.0, c[3] * 255.0));
    });
    return canvas;
}

void gt_ref_canvas_draw_pixels(gt_ref_canvas *canvas, double x, double y, double zoom_x,
                               double zoom_y, int width, int height, int type, const void *pixels,
                               int row_length, int skip_pixels, int skip_rows,
                               const gt_ref_fragment_ops *ops) {
    record_errors(canvas->expect, [&] {
        if (!canvas->canvas) return; // begin failed and said why
        auto layer = std::make_shared<gt::ref::DrawPixelsLayer>(
            x, y, zoom_x, zoom_y, width, height, type, pixels, row_length, skip_pixels, skip_rows);
        layer->ops = to_ops(*ops);
        canvas->canvas->add(layer);
    });
}

void gt_ref_canvas_quad(gt_ref_canvas *canvas, const double projection[16],
                        const double modelview[16], const gt_ref_vertex v[4],
                        const gt_ref_texture *texture, const gt_ref_sampler *sampler,
                        const gt_ref_texenv *env, const gt_ref_fragment_ops *ops) {
    record_errors(canvas->expect, [&] {
        if (!canvas->canvas) return;
        gt::ref::SceneUnit unit;
        if (texture || sampler || env) {
            if (!texture) gt::ref::throw_missing_texture();
            if (!sampler || !env) throw std::invalid_argument("reference: quad needs sampler and env");
            unit.enabled = true;
            unit.texture = texture->texture;
            unit.sampler = gt::ref::to_sampler(*sampler);
            unit.env.mode = env->mode; // the modes the canvas demos use; no GL_COMBINE here
            if (env->mode == GL_COMBINE)
                throw std::invalid_argument("reference: canvas quads take no GL_COMBINE");
            for (int c = 0; c < 4; ++c)
                unit.env.env_color[c] = env->color[c] * 255.0;
        }
        const glm::dmat4 mvp = glm::make_mat4(projection) * glm::make_mat4(modelview);
        gt::ref::RasterVertex rv[4];
        for (int k = 0; k < 4; ++k) {
            rv[k].clip = mvp * glm::make_vec4(v[k].position);
            for (int c = 0; c < 4; ++c) {
                rv[k].attr[c] = v[k].color[c] * 255.0;
                rv[k].attr[4 + c] = v[k].texcoord[0][c];
            }
        }
        const gt::ref::Expectation &e = canvas->expect->impl;
        auto layer = std::make_shared<gt::ref::QuadLayer>(
            rv, gt::ref::Viewport{0, 0, e.width(), e.height()}, unit);
        layer->ops = to_ops(*ops);
        canvas->canvas->add(layer);
    });
}

void gt_ref_canvas_end(gt_ref_canvas *canvas) {
    record_errors(canvas->expect, [&] {
        if (!canvas->canvas) return;
        gt::ref::Expectation &e = canvas->expect->impl;
        e.set_model(0, 0, e.width(), e.height(), canvas->canvas);
    });
    delete canvas;
}
}
