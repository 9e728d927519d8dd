// The reference's mipmap chains (common/ref/mipmap.hpp) byte for byte against Mesa on the
// driver GALLIUM_DRIVER names: gluBuild{1,2,3}DMipmaps (slide "Using glu to autogenerate
// mipmaps"), glGenerateMipmap and GL_GENERATE_MIPMAP (GL 4.6 compatibility 8.14.4, GL 2.1
// 3.8.8). Every level is read back with glGetTexImage in the texture's base format and every
// byte must equal the reference: no tolerance, the reference models the driver's arithmetic.
// The tests also show that this exactness discriminates: the other driver's model, GLU's chain
// and a missing GL_GENERATE_MIPMAP all disagree with what GL stored.
#include "backend.hpp"
#include "mip_chain.hpp"
#include "ref/mipmap.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glu.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace {

using gt::ref::ClientImage;
using gt::ref::MipmapGenerator;
using gt::ref::Texture;

const GLenum kFormats[] = {GL_RGB, GL_RGBA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA};

const char *format_name(GLenum f) {
    switch (f) {
    case GL_RGB:
        return "RGB";
    case GL_RGBA:
        return "RGBA";
    case GL_LUMINANCE:
        return "LUMINANCE";
    case GL_LUMINANCE_ALPHA:
        return "LUMINANCE_ALPHA";
    default:
        return "ALPHA";
    }
}

struct Size {
    int w, h, d;
};

std::string size_name(Size s) {
    return std::to_string(s.w) + "x" + std::to_string(s.h) +
           (s.d > 1 ? "x" + std::to_string(s.d) : std::string());
}

enum class Content { random, ties };

// Random bytes from a fixed seed, or a pattern full of halves: inside each aligned 2x2(x2)
// block texels are v and v + 1 ((i ^ j ^ k) & 1), so every 2x2 sum is 4v + 2 (GLU's
// (sum + 2) / 4 rounds it up), every pair's mean is v + 1/2 (softpipe's float_to_ubyte rounds
// that to even, down for even v) and every 8.8 lerp at w = 128 sees b - a = +-1 (rounds up).
// v alternates between odd and even from block to block ((i >> 1) & 1).
std::vector<std::uint8_t> texels(Size s, int components, Content content, unsigned seed) {
    std::vector<std::uint8_t> out(static_cast<size_t>(s.w) * s.h * s.d * components);
    std::mt19937 rng(seed);
    size_t n = 0;
    for (int k = 0; k < s.d; ++k)
        for (int j = 0; j < s.h; ++j)
            for (int i = 0; i < s.w; ++i)
                for (int c = 0; c < components; ++c)
                    out[n++] = content == Content::random
                                   ? static_cast<std::uint8_t>(rng() & 255)
                                   : static_cast<std::uint8_t>(36 + 50 * c + ((i >> 1) & 1) +
                                                               ((i ^ j ^ k) & 1));
    return out;
}

class GlMipmap : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        context_ = gt::make_egl_context(false).release();
        context_->resize(8, 8);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
    }
    static void TearDownTestSuite() {
        delete context_;
        context_ = nullptr;
    }
    void TearDown() override { EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)); }

    static MipmapGenerator driver_generator() {
        const std::string renderer = gt::gl_renderer();
        if (renderer.rfind("llvmpipe", 0) == 0) return MipmapGenerator::llvmpipe;
        if (renderer.rfind("softpipe", 0) == 0) return MipmapGenerator::softpipe;
        ADD_FAILURE() << "no mipmap model for renderer " << renderer;
        return MipmapGenerator::llvmpipe;
    }
    static MipmapGenerator other_generator() {
        return driver_generator() == MipmapGenerator::llvmpipe ? MipmapGenerator::softpipe
                                                               : MipmapGenerator::llvmpipe;
    }

    static inline gt::HeadlessContext *context_ = nullptr;
};

// Level `level` of the bound texture's image `image_target`, or an empty image past the chain.
ClientImage read_level(GLenum image_target, int level, GLenum format) {
    GLint w = 0, h = 0, d = 0;
    glGetTexLevelParameteriv(image_target, level, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(image_target, level, GL_TEXTURE_HEIGHT, &h);
    glGetTexLevelParameteriv(image_target, level, GL_TEXTURE_DEPTH, &d);
    ClientImage img;
    img.components = gt::ref::format_components(static_cast<int>(format));
    if (w == 0) return img;
    img.width = w;
    img.height = h;
    img.depth = d;
    img.bytes.resize(static_cast<size_t>(w) * h * d * img.components);
    glGetTexImage(image_target, level, format, GL_UNSIGNED_BYTE, img.bytes.data());
    return img;
}

// Bytes in which GL's chain for one face differs from the reference's (a missing or
// wrong-sized level counts all its bytes); `first` describes the first difference.
struct Diff {
    size_t compared = 0, differing = 0;
    std::string first;
};

void compare_face(GLenum image_target, const std::vector<gt::ref::Level> &levels, GLenum format,
                  Diff &diff) {
    for (size_t l = 0; l <= levels.size(); ++l) {
        const ClientImage got = read_level(image_target, static_cast<int>(l), format);
        if (l == levels.size()) { // the chain must end where the reference's does
            if (got.width != 0) {
                diff.differing += got.bytes.size();
                if (diff.first.empty()) diff.first = "GL has an extra level " + std::to_string(l);
            }
            break;
        }
        const ClientImage want = gt::ref::client_image_of(levels[l], static_cast<int>(format));
        diff.compared += want.bytes.size();
        if (got.width != want.width || got.height != want.height || got.depth != want.depth) {
            diff.differing += want.bytes.size();
            if (diff.first.empty())
                diff.first = "level " + std::to_string(l) + " is " + std::to_string(got.width) +
                             "x" + std::to_string(got.height) + "x" + std::to_string(got.depth) +
                             ", want " + size_name({want.width, want.height, want.depth});
            continue;
        }
        for (size_t b = 0; b < want.bytes.size(); ++b)
            if (got.bytes[b] != want.bytes[b]) {
                if (diff.first.empty())
                    diff.first = "level " + std::to_string(l) + " byte " + std::to_string(b) +
                                 ": GL " + std::to_string(got.bytes[b]) + ", reference " +
                                 std::to_string(want.bytes[b]);
                ++diff.differing;
            }
    }
}

Diff compare_texture(GLenum target, const Texture &ref, GLenum format) {
    Diff diff;
    for (size_t f = 0; f < ref.faces.size(); ++f)
        compare_face(target == GL_TEXTURE_CUBE_MAP
                         ? static_cast<GLenum>(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f)
                         : target,
                     ref.faces[f], format, diff);
    return diff;
}

GLuint bound_texture(GLenum target) {
    GLuint tex = 0;
    glGenTextures(1, &tex);
    glBindTexture(target, tex);
    return tex;
}

void tex_image(GLenum image_target, int level, GLenum format, Size s, const std::uint8_t *data) {
    if (image_target == GL_TEXTURE_1D)
        glTexImage1D(image_target, level, format, s.w, 0, format, GL_UNSIGNED_BYTE, data);
    else if (image_target == GL_TEXTURE_3D)
        glTexImage3D(image_target, level, format, s.w, s.h, s.d, 0, format, GL_UNSIGNED_BYTE, data);
    else
        glTexImage2D(image_target, level, format, s.w, s.h, 0, format, GL_UNSIGNED_BYTE, data);
}

// The texture's client bytes for every face (six for a cube map), one after another.
std::vector<std::uint8_t> all_faces(GLenum target, Size s, GLenum format, Content content,
                                    unsigned seed) {
    const int faces = target == GL_TEXTURE_CUBE_MAP ? 6 : 1;
    std::vector<std::uint8_t> out;
    for (int f = 0; f < faces; ++f) {
        const auto face = texels(s, gt::ref::format_components(format), content, seed + f);
        out.insert(out.end(), face.begin(), face.end());
    }
    return out;
}

Texture reference_level0(GLenum target, Size s, GLenum format, const std::vector<std::uint8_t> &d) {
    const size_t face_bytes = d.size() / (target == GL_TEXTURE_CUBE_MAP ? 6 : 1);
    Texture tex = gt::ref::make_texture(
        static_cast<int>(target), static_cast<int>(format),
        gt::ref::make_level(s.w, s.h, s.d, static_cast<int>(format), d.data()));
    for (size_t f = 1; f < tex.faces.size(); ++f)
        tex.faces[f][0] =
            gt::ref::make_level(s.w, s.h, s.d, static_cast<int>(format), d.data() + f * face_bytes);
    return tex;
}

enum class Upload { generate_mipmap, sgis_generate_mipmap };

// glTexImage of level 0 (every face), then mipmaps by glGenerateMipmap or by
// GL_GENERATE_MIPMAP = sgis (the token under test; GL_FALSE must leave level 0 alone).
void upload_and_generate(GLenum target, Size s, GLenum format, const std::vector<std::uint8_t> &d,
                         Upload how, GLint sgis = GL_TRUE) {
    if (how == Upload::sgis_generate_mipmap) glTexParameteri(target, GL_GENERATE_MIPMAP, sgis);
    const size_t face_bytes = d.size() / (target == GL_TEXTURE_CUBE_MAP ? 6 : 1);
    for (size_t f = 0; f * face_bytes < d.size(); ++f)
        tex_image(target == GL_TEXTURE_CUBE_MAP
                      ? static_cast<GLenum>(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f)
                      : target,
                  0, format, s, d.data() + f * face_bytes);
    if (how == Upload::generate_mipmap) glGenerateMipmap(target);
}

struct Case {
    GLenum target;
    Size size;
};

std::string describe(const Case &c, GLenum format, Content content) {
    return size_name(c.size) + " " + format_name(format) +
           (content == Content::ties ? " ties" : " random");
}

// Runs every case x format x content through GL and the reference; returns bytes compared.
template <typename MakeGl, typename MakeRef>
size_t expect_exact(const std::vector<Case> &cases, MakeGl make_gl, MakeRef make_ref) {
    size_t compared = 0;
    unsigned seed = 1;
    for (const Case &c : cases)
        for (GLenum format : kFormats)
            for (Content content : {Content::random, Content::ties}) {
                const auto data = all_faces(c.target, c.size, format, content, seed++);
                const GLuint tex = bound_texture(c.target);
                make_gl(c, format, data);
                const Diff diff = compare_texture(c.target, make_ref(c, format, data), format);
                glDeleteTextures(1, &tex);
                EXPECT_EQ(diff.differing, 0u) << describe(c, format, content) << ": " << diff.first;
                compared += diff.compared;
            }
    return compared;
}

void report(const char *what, size_t compared) {
    std::printf("[ mipmap ] %s on %s: %zu bytes compared, all equal\n", what,
                gt::gl_renderer().c_str(), compared);
}

// ---- GLU ------------------------------------------------------------------------------------

void glu_build(const Case &c, GLenum format, const std::vector<std::uint8_t> &d) {
    const Size s = c.size;
    GLint rc = 0;
    if (c.target == GL_TEXTURE_1D)
        rc = gluBuild1DMipmaps(GL_TEXTURE_1D, format, s.w, format, GL_UNSIGNED_BYTE, d.data());
    else if (c.target == GL_TEXTURE_3D)
        rc = gluBuild3DMipmaps(GL_TEXTURE_3D, format, s.w, s.h, s.d, format, GL_UNSIGNED_BYTE,
                               d.data());
    else
        rc = gluBuild2DMipmaps(GL_TEXTURE_2D, format, s.w, s.h, format, GL_UNSIGNED_BYTE, d.data());
    ASSERT_EQ(rc, 0) << gluErrorString(static_cast<GLenum>(rc));
}

Texture glu_reference(const Case &c, GLenum format, const std::vector<std::uint8_t> &d) {
    return gt::ref::glu_build_mipmaps(static_cast<int>(c.target), static_cast<int>(format),
                                      c.size.w, c.size.h, c.size.d, d.data());
}

TEST_F(GlMipmap, GluBuild2DMipmapsEqualsTheReferenceAtEveryLevel) {
    // Power-of-two sizes are halved directly; the others are first resampled by GLU's box
    // filter to 4x4, 8x4, 8x1, 128x64, 256x512 and 256x256. 7x1 and 300x256 keep their height,
    // where GLU's row clamp zeroes the last row (7x1's whole chain is black, as in GL).
    const std::vector<Case> cases = {
        {GL_TEXTURE_2D, {8, 8, 1}},    {GL_TEXTURE_2D, {16, 4, 1}},  {GL_TEXTURE_2D, {1, 8, 1}},
        {GL_TEXTURE_2D, {64, 64, 1}},  {GL_TEXTURE_2D, {5, 3, 1}},   {GL_TEXTURE_2D, {6, 3, 1}},
        {GL_TEXTURE_2D, {7, 1, 1}},    {GL_TEXTURE_2D, {96, 80, 1}}, {GL_TEXTURE_2D, {300, 384, 1}},
        {GL_TEXTURE_2D, {300, 256, 1}}};
    report("gluBuild2DMipmaps", expect_exact(cases, glu_build, glu_reference));
}

TEST_F(GlMipmap, GluBuild1DMipmapsEqualsTheReferenceAtEveryLevel) {
    // 1D goes through GLU's 16-bit path: 6 -> 8 enlarges (GLU's box wraps around the ends).
    const std::vector<Case> cases = {{GL_TEXTURE_1D, {8, 1, 1}},
                                     {GL_TEXTURE_1D, {5, 1, 1}},
                                     {GL_TEXTURE_1D, {6, 1, 1}},
                                     {GL_TEXTURE_1D, {7, 1, 1}},
                                     {GL_TEXTURE_1D, {300, 1, 1}}};
    report("gluBuild1DMipmaps", expect_exact(cases, glu_build, glu_reference));
}

TEST_F(GlMipmap, GluBuild3DMipmapsEqualsTheReferenceAtEveryLevel) {
    // 5x3x6 resamples to 4x4x8; 8x2x4 and 1x1x8 reach depth 1 while other sides are longer;
    // 36x2x14 (-> 32x2x16) has height 1 from level 1 on, so GLU's stale slice stride makes
    // levels 3.. read texels left in its buffers. None of them reads memory GLU never wrote,
    // which would make GL's bytes undefined (glu_build_3d_reads_unwritten_memory).
    const std::vector<Case> cases = {{GL_TEXTURE_3D, {4, 4, 4}},
                                     {GL_TEXTURE_3D, {8, 2, 4}},
                                     {GL_TEXTURE_3D, {1, 1, 8}},
                                     {GL_TEXTURE_3D, {5, 3, 6}},
                                     {GL_TEXTURE_3D, {36, 2, 14}}};
    for (const Case &c : cases)
        ASSERT_FALSE(gt::ref::glu_build_3d_reads_unwritten_memory(c.size.w, c.size.h, c.size.d))
            << size_name(c.size);
    report("gluBuild3DMipmaps", expect_exact(cases, glu_build, glu_reference));
}

// ---- glGenerateMipmap / GL_GENERATE_MIPMAP --------------------------------------------------

template <Upload how> struct Generated {
    void operator()(const Case &c, GLenum format, const std::vector<std::uint8_t> &d) const {
        upload_and_generate(c.target, c.size, format, d, how);
    }
};

Texture generated_reference(const Case &c, GLenum format, const std::vector<std::uint8_t> &d,
                            MipmapGenerator g) {
    Texture tex = reference_level0(c.target, c.size, format, d);
    gt::ref::generate_mipmaps(tex, g);
    return tex;
}

const std::vector<Case> &generate_2d_cases() {
    // Non-power-of-two levels halve with floor, so the blit samples off the half-texel
    // positions: 5x3 -> 2x1 samples at 1.25 and 3.75 along x. At 2047x3 llvmpipe's float
    // interpolation of s decides the 8.8 rounding of some texels (the exact (i + 1/2) / 1023
    // would round them the other way).
    static const std::vector<Case> cases = {
        {GL_TEXTURE_2D, {8, 8, 1}},     {GL_TEXTURE_2D, {16, 4, 1}},
        {GL_TEXTURE_2D, {1, 8, 1}},     {GL_TEXTURE_2D, {64, 64, 1}},
        {GL_TEXTURE_2D, {5, 3, 1}},     {GL_TEXTURE_2D, {6, 3, 1}},
        {GL_TEXTURE_2D, {7, 1, 1}},     {GL_TEXTURE_2D, {96, 80, 1}},
        {GL_TEXTURE_2D, {300, 200, 1}}, {GL_TEXTURE_2D, {300, 384, 1}},
        {GL_TEXTURE_2D, {2047, 3, 1}}};
    return cases;
}

TEST_F(GlMipmap, GlGenerateMipmapEqualsTheDriversModelAtEveryLevel) {
    const MipmapGenerator g = driver_generator();
    report("glGenerateMipmap 2D",
           expect_exact(generate_2d_cases(), Generated<Upload::generate_mipmap>{},
                        [g](const Case &c, GLenum f, const std::vector<std::uint8_t> &d) {
                            return generated_reference(c, f, d, g);
                        }));
}

TEST_F(GlMipmap, GenerateMipmapParameterTakesTheSamePath) {
    const MipmapGenerator g = driver_generator();
    const std::vector<Case> cases = {
        {GL_TEXTURE_2D, {64, 64, 1}}, {GL_TEXTURE_2D, {5, 3, 1}}, {GL_TEXTURE_2D, {96, 80, 1}}};
    report("GL_GENERATE_MIPMAP 2D",
           expect_exact(cases, Generated<Upload::sgis_generate_mipmap>{},
                        [g](const Case &c, GLenum f, const std::vector<std::uint8_t> &d) {
                            return generated_reference(c, f, d, g);
                        }));
}

TEST_F(GlMipmap, CubeMapFacesAreGeneratedLike2D) {
    const MipmapGenerator g = driver_generator();
    const std::vector<Case> cases = {{GL_TEXTURE_CUBE_MAP, {16, 16, 1}},
                                     {GL_TEXTURE_CUBE_MAP, {5, 5, 1}}};
    report("glGenerateMipmap cube map",
           expect_exact(cases, Generated<Upload::generate_mipmap>{},
                        [g](const Case &c, GLenum f, const std::vector<std::uint8_t> &d) {
                            return generated_reference(c, f, d, g);
                        }));
}

TEST_F(GlMipmap, ThreeDAndOneDTexturesAreGeneratedByTheSameBlit) {
    // 3D: one trilinear sample per texel, slices at r = (k + 1/2) / depth; 1D: the 2D blit
    // with a single row. 37x20x5 -> 18x10x2 samples across softpipe's 32-texel tile boundary
    // (texel 15: x0 = 31, x1 = 32), where its tile cache hands out the wrong tile.
    const MipmapGenerator g = driver_generator();
    const std::vector<Case> cases = {{GL_TEXTURE_3D, {4, 4, 4}},   {GL_TEXTURE_3D, {5, 3, 6}},
                                     {GL_TEXTURE_3D, {12, 10, 9}}, {GL_TEXTURE_3D, {37, 20, 5}},
                                     {GL_TEXTURE_1D, {7, 1, 1}},   {GL_TEXTURE_1D, {300, 1, 1}}};
    report("glGenerateMipmap 3D and 1D",
           expect_exact(cases, Generated<Upload::generate_mipmap>{},
                        [g](const Case &c, GLenum f, const std::vector<std::uint8_t> &d) {
                            return generated_reference(c, f, d, g);
                        }));
}

TEST_F(GlMipmap, GenerationStartsAtTheBaseLevel) {
    // GL 4.6 8.14.4: levels base+1 .. q are derived from level base; level 0 stays as uploaded.
    const MipmapGenerator g = driver_generator();
    const Size s0{12, 10, 1}, s1{6, 5, 1};
    const auto d0 = texels(s0, 4, Content::random, 77), d1 = texels(s1, 4, Content::random, 78);
    const GLuint tex = bound_texture(GL_TEXTURE_2D);
    tex_image(GL_TEXTURE_2D, 0, GL_RGBA, s0, d0.data());
    tex_image(GL_TEXTURE_2D, 1, GL_RGBA, s1, d1.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 1);
    glGenerateMipmap(GL_TEXTURE_2D);
    Texture ref = reference_level0(GL_TEXTURE_2D, s0, GL_RGBA, d0);
    ref.faces[0].push_back(gt::ref::make_level(s1.w, s1.h, 1, GL_RGBA, d1.data()));
    gt::ref::generate_mipmaps(ref, g, 1);
    ASSERT_EQ(ref.level_count(), 4); // 12x10, 6x5, 3x2, 1x1
    const Diff diff = compare_texture(GL_TEXTURE_2D, ref, GL_RGBA);
    EXPECT_EQ(diff.differing, 0u) << diff.first;
    glDeleteTextures(1, &tex);
}

// ---- the exact comparison discriminates -----------------------------------------------------

// Bytes in which two reference chains differ over all levels (same shapes assumed).
size_t differing_bytes(const Texture &a, const Texture &b, GLenum format) {
    size_t n = 0;
    for (int l = 0; l < std::min(a.level_count(), b.level_count()); ++l) {
        const ClientImage x = gt::ref::client_image_of(a.level(l), static_cast<int>(format));
        const ClientImage y = gt::ref::client_image_of(b.level(l), static_cast<int>(format));
        for (size_t k = 0; k < std::min(x.bytes.size(), y.bytes.size()); ++k)
            n += x.bytes[k] != y.bytes[k];
    }
    return n;
}

TEST_F(GlMipmap, TheOtherDriversModelAndGluDisagreeWithWhatGlGenerated) {
    // On 64x64 RGB (a power of two, so GLU's chain has the same shapes), GL's generated chain
    // must differ from the other driver's model and from GLU's halving somewhere, or the exact
    // test above would not tell the generators apart.
    const Case c{GL_TEXTURE_2D, {64, 64, 1}};
    for (Content content : {Content::random, Content::ties}) {
        const auto d = all_faces(c.target, c.size, GL_RGB, content, 5);
        const Texture mine = generated_reference(c, GL_RGB, d, driver_generator());
        const Texture other = generated_reference(c, GL_RGB, d, other_generator());
        const Texture glu = glu_reference(c, GL_RGB, d);
        const GLuint tex = bound_texture(GL_TEXTURE_2D);
        upload_and_generate(c.target, c.size, GL_RGB, d, Upload::generate_mipmap);
        EXPECT_EQ(compare_texture(c.target, mine, GL_RGB).differing, 0u);
        const size_t vs_other = compare_texture(c.target, other, GL_RGB).differing;
        const size_t vs_glu = compare_texture(c.target, glu, GL_RGB).differing;
        glDeleteTextures(1, &tex);
        // Levels 1..6 of 64x64 RGB hold 1024 + 256 + 64 + 16 + 4 + 1 = 1365 texels, 4095
        // bytes (level 0 is the same upload for all three).
        std::printf("[ mipmap ] %s 64x64 RGB on %s: GL differs from the other driver's model in "
                    "%zu of 4095 bytes, from GLU's chain in %zu; the models differ from each "
                    "other in %zu\n",
                    content == Content::ties ? "ties" : "random", gt::gl_renderer().c_str(),
                    vs_other, vs_glu, differing_bytes(mine, other, GL_RGB));
        EXPECT_GT(vs_other, 0u);
        // On the ties pattern llvmpipe's L(L(a, b), L(c, d)) and GLU's (sum + 2) / 4 both round
        // the half up, so only random texels separate those two.
        if (content == Content::random) {
            EXPECT_GT(vs_glu, 0u);
        }
    }
}

TEST_F(GlMipmap, WithoutGenerateMipmapTheChainIsNotThere) {
    // One token changed (GL_GENERATE_MIPMAP GL_TRUE -> GL_FALSE): GL stores level 0 only and
    // the comparison with the generated chain must fail.
    const Case c{GL_TEXTURE_2D, {16, 4, 1}};
    const auto d = all_faces(c.target, c.size, GL_RGBA, Content::random, 9);
    const GLuint tex = bound_texture(GL_TEXTURE_2D);
    upload_and_generate(c.target, c.size, GL_RGBA, d, Upload::sgis_generate_mipmap, GL_FALSE);
    const Diff diff =
        compare_texture(c.target, generated_reference(c, GL_RGBA, d, driver_generator()), GL_RGBA);
    glDeleteTextures(1, &tex);
    // Levels 1..4 (8x2, 4x1, 2x1, 1x1) are missing: (16 + 4 + 2 + 1) * 4 = 92 bytes.
    EXPECT_EQ(diff.differing, 92u) << diff.first;
}

// ---- What a chain costs, as GL holds it (common/mip_chain.hpp; slide "Mipmapping: Memory
// requirements") ----------------------------------------------------------------------------

// A chain uploaded as demos/mip_levels.c uploads it: one glTexImage2D a level, each half the
// one below rounded down (at least 1), down to 1x1.
void upload_chain_by_hand(int width, int height) {
    const std::vector<std::uint8_t> rgb(static_cast<size_t>(width) * height * 3, 100);
    for (int level = 0, w = width, h = height;; ++level) {
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGB8, w, h, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
        if (w == 1 && h == 1) break;
        w = std::max(w / 2, 1);
        h = std::max(h / 2, 1);
    }
}

TEST_F(GlMipmap, ChainTexelsAreWhatTheReferenceComputesForEachBuilder) {
    // gl_mip_chain sums what glGetTexLevelParameteriv reports; mip_memory (mipmap_memory.cpp)
    // computes the chain from the size alone: two computations that must agree, for chains
    // uploaded by hand, by gluBuild2DMipmaps (GLU's power of two first) and by
    // glGenerateMipmap.
    const std::pair<int, int> sizes[] = {{128, 128}, {300, 200}, {64, 16}, {5, 3}, {1, 7}};
    for (auto [w, h] : sizes) {
        for (int builder = 0; builder < 3; ++builder) {
            const GLuint tex = bound_texture(GL_TEXTURE_2D);
            const std::vector<std::uint8_t> rgb(static_cast<size_t>(w) * h * 3, 100);
            if (builder == 0) upload_chain_by_hand(w, h);
            if (builder == 1)
                gluBuild2DMipmaps(GL_TEXTURE_2D, 3, w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
            if (builder == 2) {
                glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, w, h, 0, GL_RGB, GL_UNSIGNED_BYTE,
                             rgb.data());
                glGenerateMipmap(GL_TEXTURE_2D);
            }
            const gt::GlMipChain chain = gt::gl_mip_chain(GL_TEXTURE_2D);
            glDeleteTextures(1, &tex);
            const auto kind =
                builder == 1 ? gt::ref::MipChain::glu_power_of_two : gt::ref::MipChain::gl_floor;
            const gt::ref::MipMemory m = gt::ref::mip_memory(w, h, 1, kind);
            const glm::ivec3 base =
                builder == 1 ? gt::ref::glu_power_of_two_size(w, h) : glm::ivec3(w, h, 1);
            const std::string what =
                std::to_string(w) + "x" + std::to_string(h) + " builder " + std::to_string(builder);
            EXPECT_EQ(chain.texels(), static_cast<long>(m.total_texels)) << what;
            ASSERT_EQ(static_cast<int>(chain.sizes.size()),
                      gt::ref::mip_level_count(base.x, base.y))
                << what;
            EXPECT_EQ(chain.sizes.front(), std::make_pair(base.x, base.y)) << what;
            EXPECT_EQ(chain.sizes.back(), std::make_pair(1, 1)) << what;
        }
    }
}

TEST_F(GlMipmap, TheReferencesHighestLevelIsThisDriversLog2MaxTextureSize) {
    // gt_ref_texture_set_level refuses levels above kMaxTextureLevel as glTexImage2D does.
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
    EXPECT_EQ(max_size, 1 << gt::ref::kMaxTextureLevel);
}

TEST_F(GlMipmap, ASquareChainIsAThirdMoreThanItsBase) {
    // 2^n x 2^n: sum over k of 4^k = (4^(n+1) - 1) / 3 texels, and the text says so.
    for (int n = 0; n <= 8; ++n) {
        const GLuint tex = bound_texture(GL_TEXTURE_2D);
        upload_chain_by_hand(1 << n, 1 << n);
        const gt::GlMipChain chain = gt::gl_mip_chain(GL_TEXTURE_2D);
        glDeleteTextures(1, &tex);
        EXPECT_EQ(chain.texels(), ((4L << (2 * n)) - 1) / 3) << n;
    }
    const GLuint tex = bound_texture(GL_TEXTURE_2D);
    upload_chain_by_hand(128, 128);
    EXPECT_EQ(gt::mip_chain_text(gt::gl_mip_chain(GL_TEXTURE_2D), "level 0's", 128 * 128),
              "128x128 64x64 32x32 16x16 8x8 4x4 2x2 1x1 = 21845 texels, +33.33% over level "
              "0's 16384");
    // A level left out: the chain GL reports ends below it (its texels are not counted).
    glTexImage2D(GL_TEXTURE_2D, 3, GL_RGB8, 0, 0, 0, GL_RGB, GL_UNSIGNED_BYTE, nullptr);
    EXPECT_EQ(gt::gl_mip_chain(GL_TEXTURE_2D).sizes.size(), 3u);
    glDeleteTextures(1, &tex);
}

} // namespace
