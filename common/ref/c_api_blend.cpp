// The C API of gt_ref.h's blending block over blend.hpp: fragment ops and canvases.
#include "blend.hpp"
#include "c_api.hpp"

#include <memory>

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

void gt_ref_canvas_end(gt_ref_canvas *canvas) {
    record_errors(canvas->expect, [&] {
        if (!canvas->canvas) return;
        gt::ref::Expectation &e = canvas->expect->impl;
        e.set_model(0, 0, e.width(), e.height(), canvas->canvas);
    });
    delete canvas;
}
}
