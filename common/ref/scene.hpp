// A fixed-function scene as the reference sees it: triangles and quads (in clip coordinates,
// drawn in order without depth test, as a 2D demo draws them), each with a primary color and
// up to three texture units (2D, 3D or cube map textures, sampler state, texture environment),
// rasterized by raster.hpp, textured by filter.hpp / cube_map.hpp and combined by texenv.hpp.
// Per pixel it knows every primitive that may conformingly have written the pixel (coverage
// within vertex snapping, either diagonal of a quad), so its bounds are the union of theirs.
#pragma once

#include "expectation.hpp"
#include "raster.hpp"
#include "texenv.hpp"

#include <array>
#include <memory>
#include <vector>

namespace gt::ref {

// Vertex attributes of a scene: the primary color (8-bit units) at 0..3, then unit k's
// (s, t, r, q) at texcoord_attribute(k). Cube maps read (s, t, r) as the direction.
constexpr int kSceneUnits = 3;
constexpr int kColorAttribute = 0;
constexpr int texcoord_attribute(int unit) {
    return 4 + 4 * unit;
}

struct SceneUnit {
    bool enabled = false; // glEnable(GL_TEXTURE_2D / _3D / _CUBE_MAP) on this unit
    std::shared_ptr<const Texture> texture;
    Sampler sampler;
    TexEnv env;
};

struct SceneState {
    std::array<SceneUnit, kSceneUnits> units;
    Interpolation interpolation = Interpolation::perspective;
    // Latitude of values GL computed per vertex in float before rasterizing them (lighting,
    // texgen: lighting.hpp, texgen.hpp), the largest over the primitive's vertices. An
    // interpolated value is a convex combination of the vertices' (GL 2.1 section 3.5.1), so
    // it is off by at most the largest vertex error. Colour in 8-bit units per channel;
    // texture coordinates in their own units, each of (s, t, r, q). An infinite texcoord
    // error means GL's coordinates are unspecified there (a division by zero, GL 2.1 section
    // 2.1.1): every fragment of the primitive may then take any value.
    Color color_error{0.0};
    std::array<glm::dvec4, kSceneUnits> texcoord_error{};
};

class Scene : public PixelModel {
  public:
    Scene(const Viewport &viewport, const Color &clear_color);

    // glBegin(GL_TRIANGLES) with one triangle; GL_QUADS with one quad (either diagonal).
    void add_triangle(const RasterVertex v[3], const SceneState &state);
    void add_quad(const RasterVertex v[4], const SceneState &state);

    // glColorMask for the whole frame after the clear: a channel not written keeps the clear
    // colour's value at every pixel.
    void set_color_mask(const std::array<bool, 4> &mask) { mask_ = mask; }

    Color ideal(int x, int y) const override;
    ColorRange bounds(int x, int y) const override;
    // The clear colour, or each primitive that may show at (x, y): its vertex colour there
    // and every enabled unit's texture and environment.
    std::string describe(int x, int y) const override;

  private:
    struct Primitive {
        RasterTriangle triangle;
        int state;
        int shape; // which add_triangle / add_quad call made it
    };
    // Which primitives (or -1, the clear color) may show at a pixel. ideal follows GL's exact
    // point-sampling rule and llvmpipe's v0-v2 quad diagonal; the others are conforming too.
    struct Cover {
        static constexpr int kMax = 6;
        int ideal = -1;
        int count = 1;
        int sources[kMax] = {-1};
        bool overflow = false; // more candidates than kMax: bounds accept anything
    };
    struct Hit {
        int pixel;
        int primitive;
        bool edge, inside, first_decomposition;
    };
    void add(const std::vector<Hit> &hits, int decompositions);
    Color primitive_color(int primitive, int x, int y) const;
    ColorRange primitive_range(int primitive, int x, int y) const;
    int state_slot(const SceneState &state);

    std::string describe_primitive(int primitive, int x, int y) const;

    Viewport viewport_;
    Color clear_;
    std::array<bool, 4> mask_{true, true, true, true};
    std::vector<bool> shape_is_quad_; // per add_triangle / add_quad call
    std::vector<Primitive> primitives_;
    std::vector<SceneState> states_;
    std::vector<Cover> cover_; // viewport pixels, row-major from the bottom-left
    std::vector<int> slot_;    // add()'s scratch: pixel -> its entry, -1 between primitives
};

// The (s, t, r) a unit reads at a fragment, with what the LOD and the bounds need.
struct UnitCoordinates {
    glm::dvec3 str{0.0}, d_dx{0.0}, d_dy{0.0}, error{0.0};
    std::array<glm::dvec3, 4> quad{}; // at the 2x2 quad's centres, for finite differences
};
UnitCoordinates unit_coordinates(const Fragment &f, int unit);

// The texel a unit reads: ideal, and every value a conforming implementation may produce
// (unrounded: the texture environment combines it further).
Color unit_texel(const SceneUnit &unit, const UnitCoordinates &c);
ColorRange unit_texel_range(const SceneUnit &unit, const UnitCoordinates &c);

} // namespace gt::ref
