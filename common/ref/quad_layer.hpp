// A textured quad (GL_QUADS, one texture unit) as a Canvas layer: billboards and particles.
// Rasterized as raster.hpp does (perspective-correct, coverage within vertex snapping; a planar
// quad's two diagonals give the same attributes, so either is used per pixel, both where a
// pixel lies by the diagonal), textured and combined by the scene's unit functions, with window
// z (glDepthRange(0, 1)) for the depth test: z/w is affine in window coordinates.
#pragma once

#include "blend.hpp"
#include "raster.hpp"
#include "scene.hpp"

#include <array>
#include <optional>

namespace gt::ref {

class QuadLayer : public CanvasLayer {
  public:
    // v: clip coordinates, attr 0..3 the primary colour (8-bit units), 4..7 (s, t, r, q).
    // unit.enabled false: the primary colour alone.
    QuadLayer(const RasterVertex v[4], const Viewport &viewport, const SceneUnit &unit);
    bool ideal(int x, int y, Color &color, double &depth) const override;
    void candidates(int x, int y, std::vector<CanvasFragment> &out,
                    bool &may_be_absent) const override;
    std::string describe(int x, int y) const override;

  private:
    Color shade(const Fragment &f) const;
    ColorRange shade_range(const Fragment &f) const;
    double depth(int triangle, glm::dvec2 p) const;
    double outline_distance(glm::dvec2 p) const;

    std::array<std::optional<RasterTriangle>, 2> tris_; // (0, 1, 2) and (0, 2, 3)
    std::array<double, 4> z_{};                         // window z of each vertex
    glm::dvec2 lo_{0.0}, hi_{0.0};                      // window bounding box
    SceneUnit unit_;
};

} // namespace gt::ref
