// The expected image of one render: per pixel the ideal color, and what produced it, so the
// interval a conforming implementation may produce is computed only where it is needed.
#pragma once

#include "lod.hpp"
#include "sampling.hpp"
#include "texture.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace gt::ref {

// One texture lookup at a pixel: where, and the range of lambda a conforming implementation
// may use there (lod.hpp).
struct TextureLookup {
    std::shared_ptr<const Texture> texture;
    Sampler sampler;
    glm::dvec3 str{0.0};
    int face = 0;
    double lambda = 0;
    LodRange lambda_range{0, 0};
    glm::dvec3 coord_error{0.0}; // how far the interpolated (s, t, r) may be off, s units
};

// What a region of pixels shows, as a function of the pixel: its ideal color, and on demand
// the interval any conforming implementation may produce there (framebuffer rounding
// included). Both must be safe to call from several threads at once.
class PixelModel {
  public:
    virtual ~PixelModel() = default;
    virtual Color ideal(int x, int y) const = 0;
    // ideal() for pixels [x0, x1) of row y into out[0 .. x1 - x0): override to go faster.
    virtual void ideal_row(int y, int x0, int x1, Color *out) const {
        for (int x = x0; x < x1; ++x)
            out[x - x0] = ideal(x, y);
    }
    virtual ColorRange bounds(int x, int y) const = 0;
    // What the value at (x, y) comes from, for failure messages ("clear colour (0.3, 0.3,
    // 0.3, 1)", "texture unit 0 (...)"); empty if the model does not say.
    virtual std::string describe(int x, int y) const {
        (void)x, (void)y;
        return {};
    }
};

// "(0.3, 0.3, 0.3, 1)": a colour in 8-bit units as the floats GL was given.
std::string describe_color(const Color &c);
// "GL_TEXTURE_2D 8x8 GL_RGB, min GL_NEAREST, mag GL_LINEAR, wrap GL_CLAMP_TO_BORDER
// GL_REPEAT, border (1, 0, 1, 1)": a texture and the sampler state that decides its values.
std::string describe_texture(const Texture &tex, const Sampler &smp);

// How many threads set_model may use for a large region: 0 (the default) for one per CPU, up to
// 8. For benchmarks that measure the scaling; the results do not depend on it (each thread
// writes whole rows, computed as one thread computes them).
void set_ideal_threads(int threads);

class Expectation {
  public:
    Expectation(int width, int height);

    int width() const { return width_; }
    int height() const { return height_; }

    // Pixel (x, y) is the float colour c (8-bit units), from source ("clear colour", "glColor";
    // empty: "plain colour"), which failure messages name with the colour.
    void set_color(int x, int y, const Color &c, const std::string &source = {});
    // Pixel (x, y) shows one texture lookup (GL_REPLACE on an RGBA texture): a one-pixel model.
    void set_texture_lookup(int x, int y, const TextureLookup &lookup);
    // As above, lambda from the exact derivatives candidates[0] and its range from all of them.
    void set_texture_sample(int x, int y, const std::shared_ptr<const Texture> &tex,
                            const Sampler &smp, glm::dvec3 str, const TexelDerivatives *candidates,
                            int count, glm::dvec3 coord_error = glm::dvec3(0.0));

    // Pixels [x0, x0 + w) x [y0, y0 + h) show model; their ideal colors are computed now (on
    // several threads for large regions), their bounds only when byte_bounds asks.
    void set_model(int x0, int y0, int w, int h, std::shared_ptr<const PixelModel> model);

    bool is_set(int x, int y) const { return source_[index(x, y)].kind() != Kind::unset; }
    // An unset pixel's ideal is zero (its storage is never written, see ideal_).
    const Color &ideal(int x, int y) const {
        static const Color unset(0.0);
        return is_set(x, y) ? ideal_[index(x, y)] : unset;
    }
    // The bytes a conforming implementation may write at (x, y), per channel, inclusive.
    void byte_bounds(int x, int y, glm::u8vec4 &lo, glm::u8vec4 &hi) const;
    // What (x, y)'s value comes from ("clear colour (0.3, 0.3, 0.3, 1)", a texture unit and
    // its environment, ...), for failure messages; computed on demand.
    std::string describe(int x, int y) const;

  private:
    enum class Kind : std::uint8_t { unset, color, model };
    // Kind and index in one 32-bit word (the kind in the top two bits): half the memory of a
    // struct, and every verification fills one per pixel.
    struct Source {
        std::uint32_t bits = 0; // Kind::unset

        static constexpr std::uint32_t kIndexLimit = (1u << 30) - 1; // indices below it
        Source() = default;
        Source(Kind k, std::uint32_t index) : bits(static_cast<std::uint32_t>(k) << 30 | index) {}
        Kind kind() const { return static_cast<Kind>(bits >> 30); }
        std::uint32_t model() const { return bits & kIndexLimit; } // a model's or a label's
    };
    size_t index(int x, int y) const { return static_cast<size_t>(y) * width_ + x; }
    void check(int x, int y) const;

    int width_, height_;
    // Aligned to a cache line (a Color is 32 bytes: at malloc's 16 bytes every other pixel's
    // store would straddle two lines), from 4 MiB in huge pages and kept for the next
    // expectation of its size when freed (expectation.cpp says why). Not zeroed: a frame's
    // models write every pixel they cover, and an unset pixel's ideal is never read (ideal()
    // answers zero); zeroing 8 MiB on one thread cost a tenth of a trilinear ideal.
    struct FreeAligned {
        size_t bytes = 0;
        void operator()(Color *p) const;
    };
    std::unique_ptr<Color[], FreeAligned> ideal_;
    std::vector<Source> source_;
    std::vector<std::shared_ptr<const PixelModel>> models_;
    std::vector<std::string> labels_{std::string()}; // colour sources; 0: none given
};

} // namespace gt::ref
