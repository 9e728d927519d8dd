// gt_ref.h's procedural program: a quad filling the viewport, shaded by procedural.frag.
#include "c_api.hpp"
#include "precision.hpp"
#include "procedural.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace gt::ref {
namespace {

class ProceduralQuadModel final : public PixelModel {
  public:
    ProceduralQuadModel(ProceduralParams params, int width, int height, double s0, double t0,
                        double s1, double t1)
        : p_(std::move(params)), w_(width), h_(height), s0_(s0), t0_(t0), s1_(s1), t1_(t1) {
        // Interpolation: kInterpolationRoundings roundings of the magnitudes involved.
        const double ms = std::max(std::abs(s0), std::abs(s1)) + std::abs(s1 - s0);
        const double mt = std::max(std::abs(t0), std::abs(t1)) + std::abs(t1 - t0);
        st_error_ = kInterpolationRoundings * kGlslRelative * std::max(ms, mt);
    }
    Color ideal(int x, int y) const override {
        double s, t;
        coords(x, y, s, t);
        const ProceduralColor c = procedural_color(p_, s, t, 0, 0);
        return {c.rgb[0], c.rgb[1], c.rgb[2], 255};
    }
    ColorRange bounds(int x, int y) const override {
        double s, t;
        coords(x, y, s, t);
        const ProceduralColor c = procedural_color(p_, s, t, st_error_, kGlslRelative);
        ColorRange r;
        for (int k = 0; k < 3; ++k) {
            const double slack = c.error[static_cast<size_t>(k)] + kFramebufferRounding +
                                 float_color_latitude(c.rgb[static_cast<size_t>(k)]);
            r.lo[k] = c.rgb[static_cast<size_t>(k)] - slack;
            r.hi[k] = c.rgb[static_cast<size_t>(k)] + slack;
        }
        r.lo[3] = r.hi[3] = 255;
        return r;
    }
    std::string describe(int x, int y) const override {
        double s, t;
        coords(x, y, s, t);
        static const char *names[] = {"marble", "wood", "clouds"};
        char text[200];
        std::snprintf(text, sizeof text,
                      "procedural.frag %s, %d octaves, scale %g, at (s, t) = (%.6f, %.6f) +- %.2g",
                      names[static_cast<int>(p_.pattern)], p_.octaves, p_.scale, s, t, st_error_);
        return text;
    }

  private:
    void coords(int x, int y, double &s, double &t) const {
        s = s0_ + (x + 0.5) / w_ * (s1_ - s0_);
        t = t0_ + (y + 0.5) / h_ * (t1_ - t0_);
    }
    ProceduralParams p_;
    int w_, h_;
    double s0_, t0_, s1_, t1_, st_error_ = 0;
};

} // namespace
} // namespace gt::ref

extern "C" {

void gt_expect_procedural_quad(gt_expect *expect, const gt_ref_procedural *program, double s0,
                               double t0, double s1, double t1) {
    gt::ref::record_errors(expect, [&] {
        if (program->pattern < 0 || program->pattern > 2)
            throw std::invalid_argument("reference: procedural pattern " +
                                        std::to_string(program->pattern) + " is not 0, 1 or 2");
        if (program->octaves < 0 || program->octaves > 16)
            throw std::invalid_argument("reference: procedural octaves " +
                                        std::to_string(program->octaves) + " not in 0..16");
        gt::ref::ProceduralParams p;
        for (int i = 0; i < 256; ++i) {
            p.lattice.permutation[static_cast<size_t>(i)] = program->permutation[i];
            if (program->gradient[i] > 11)
                throw std::invalid_argument("reference: procedural gradient index " +
                                            std::to_string(program->gradient[i]) + " > 11");
            p.lattice.gradient[static_cast<size_t>(i)] = program->gradient[i];
        }
        p.pattern = static_cast<gt::ref::ProceduralPattern>(program->pattern);
        p.octaves = program->octaves;
        p.scale = program->scale;
        p.z = program->z;
        for (int k = 0; k < 3; ++k) {
            p.colors[0][static_cast<size_t>(k)] = program->from[k];
            p.colors[1][static_cast<size_t>(k)] = program->to[k];
        }
        const int w = expect->impl.width(), h = expect->impl.height();
        expect->impl.set_model(
            0, 0, w, h, std::make_shared<gt::ref::ProceduralQuadModel>(p, w, h, s0, t0, s1, t1));
    });
}

} // extern "C"
