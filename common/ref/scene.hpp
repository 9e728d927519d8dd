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

// How a fragment's colour is formed from its primary colour and its units' texels.
// texenv: the fixed-function texture environments, chained (texenv.hpp). bump_diffuse: the GLSL
// program shaders/bump.vert + bump.frag: with n = 2 T0 / 255 - 1 (unit 0's texel, the normal
// map), l = 2 Cf / 255 - 1 (the primary colour carries the light vector), B unit 1's texel,
//   rgb = max(n . l / |l|, 0) B.rgb,   alpha = B.a.
// Its bounds: the value at the inputs' centre plus the first-order change over their boxes,
// |d(n . l^)| <= |dn| + 2 |n| |dl| / |l| (|l^(l + d) - l^(l)| <= 2 |d| / |l|), times the base
// colour's interval, plus kShaderFloatArithmetic.
enum class Shading { texenv, bump_diffuse };
// The float32 arithmetic of bump.frag: about 25 operations (decode 6, normalize 7, dot 5, max,
// multiply 3); 64 roundings of 2^-24 relative on values up to 2 (|n| |l^| <= 1 + the decode's
// slack), in 8-bit units.
constexpr double kShaderFloatArithmetic = 64.0 / (1 << 24) * 2 * 255;

struct SceneState {
    std::array<SceneUnit, kSceneUnits> units;
    Shading shading = Shading::texenv;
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

    // For a later pass over this one (BlendedScene): what may show at (x, y), each candidate
    // with the add_triangle / add_quad call that made it (its shape, -1 for the clear colour)
    // and the bytes it may leave (framebuffer rounding included); false if more candidates
    // than the scene follows may show (any value).
    struct Candidate {
        int shape;
        ColorRange range;
    };
    bool candidates(int x, int y, std::vector<Candidate> &out) const;
    // The shape of the ideal's source at (x, y), -1 for the clear colour.
    int ideal_shape(int x, int y) const;
    const std::array<bool, 4> &color_mask() const { return mask_; }
    const Color &clear_color() const { return clear_; }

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

// A second pass drawn over a first with blending and glDepthFunc(GL_EQUAL), as the slide's
// multipass light map does: the second pass's fragments pass the depth test exactly where the
// first pass's visible surface is the shape `same_as` drawn again with the same vertices (GL 2.1
// appendix A, rule 2: the same primitive under the same state produces the same fragments and
// depths), and fail over anything nearer. Where they pass, the framebuffer gets
//   src * sfactor + dst * dfactor   (GL 2.1 section 4.1.8)
// with dst the first pass's stored byte and src the second pass's colour. Factors modelled:
// sfactor ZERO, ONE, DST_COLOR, ONE_MINUS_DST_COLOR, DST_ALPHA, ONE_MINUS_DST_ALPHA and dfactor
// ZERO, ONE, SRC_COLOR, ONE_MINUS_SRC_COLOR, SRC_ALPHA, ONE_MINUS_SRC_ALPHA: the result is then
// multilinear in the colours, so its extremes over intervals are among their corners.
// Latitude: src may be converted to 8 bits before blending (llvmpipe) or not (softpipe): its
// interval is the second scene's bounds, which include that rounding; each product with a
// factor other than ZERO or ONE is an 8-bit multiply in llvmpipe (kTexEnvProductRounding); the
// result is rounded once more (kFramebufferRounding). Channels the second pass's colour mask
// leaves out keep the clear colour.
class BlendedScene : public PixelModel {
  public:
    // Throws std::invalid_argument for a factor not modelled.
    BlendedScene(std::shared_ptr<const Scene> first, std::shared_ptr<const Scene> second,
                 int sfactor, int dfactor, int same_as);
    Color ideal(int x, int y) const override;
    ColorRange bounds(int x, int y) const override;
    std::string describe(int x, int y) const override;

  private:
    std::shared_ptr<const Scene> first_, second_;
    int sfactor_, dfactor_, same_as_;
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
