// Run time against error for every way of filtering a texture: the lecture's claims measured
// ("box filter (nearest) is poor", "tent filter is feasible", "mipmapping: constant time
// filtering, 8 texel accesses", "approximate quad with square: gives overblur", "even better:
// anisotropic texture filtering", "theory: average of texels inside a pixel; still too
// expensive").
//
// Scenes (512x512 by default), each a texture seen through a projective map (GL_REPLACE):
//   plane_checker  a receding ground plane, 256x256 checkerboard (8-texel checks), from 2x
//                  magnified at the bottom to 18 texels per pixel (6:1 anisotropy) at the top
//   plane_detail   the same plane with a detailed procedural image (below)
//   magnified      the procedural image magnified 12x, rotated
//   grazing        a grazing view of the checkerboard: up to 288 texels per pixel, 24:1
// The procedural image is a sum of 12 periodic cosines (whole cycles per texture, 3 to 100
// cycles per 256 texels, at most 0.42 cycles per texel: below the texels' Nyquist limit), so
// its texels are samples of a band-limited periodic image and the slide's "theory" (sinc
// reconstruction) gives back exactly that image, up to the 8-bit rounding of the texels.
//
// Ground truth: each pixel's colour is the mean of the continuous texture image over the
// pixel's square [x, x+1] x [y, y+1] (a box pixel filter), through the exact perspective map.
// The checkerboard's (= NEAREST on level 0: its checks are whole texels) exactly: the pixel
// square clipped against the preimage of every check (a quadrilateral: the map is
// projective). The cosine sum's analytically: on 4 x 4 sub-cells per pixel, each taken as
// affine, the mean of a cosine over a parallelogram is a product of sincs.
// Converged: each against a finer computation, the differences in truth.csv. A second truth
// under a Gaussian pixel filter (sigma 1/2 pixel, the width of Mesa's EWA weights) gives the
// errors rmse_gauss and max_error_gauss, so no conclusion rests on the box alone.
//
// Methods, each on llvmpipe and softpipe (EGL, child processes) and by the reference
// (common/ref, in-process) where it has them: NEAREST, LINEAR, the four MIPMAP filters,
// trilinear with 2/4/8/16x anisotropy, and supersampling (the scene N x N times larger with
// trilinear, then an N x N box: in GL glGenerateMipmap's 2x2 averages on an RGBA8 render
// target, log2 N times; in the reference its trilinear ideal at N x N points, averaged in
// double). Time per frame: glClear .. glFinish (the reference: its ideal image), median over
// the frames of every round after warm-up frames, with min and max.
//
//   bench_filters [--quick] [--size N] [--frames F] [--rounds R] [--budget SECONDS]
//                 (defaults: 512, 9 frames at most, 3 rounds, 1.5 s of frames per method)
//                 [--drivers llvmpipe,softpipe] [--no-reference] [--out-dir DIR]
//   bench_filters --gl DRIVER ...      one driver's frame times (internal: the parent runs it)
// Writes DIR/filters_measured.csv (one row per scene, engine and method: machine, driver,
// Mesa version, time, RMSE and max error in 8-bit units, texel fetches per pixel),
// DIR/truth.csv (the ground truth's convergence) and DIR/images/SCENE/ENGINE_METHOD.png;
// bench/filters_report.py adds SSIM (and FLIP where flip_evaluator is installed), the table
// and the plots.
#define GL_GLEXT_PROTOTYPES
#include "backend.hpp"
#include "bench_args.hpp"
#include "gl_state.hpp"
#include "image.hpp"
#include "ref/expectation.hpp"
#include "ref/gl_tokens.hpp"
#include "ref/mipmap.hpp"
#include "ref/projective.hpp"

#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace {

using gt::ref::Color;
using gt::ref::ProjectiveMap;
using Clock = std::chrono::steady_clock;

constexpr int kTexture = 256;   // texels per side of both textures
constexpr int kCheck = 8;       // texels per check
constexpr int kViewSize = 512;  // the size the scenes' texel rates are stated for
constexpr double kPi = 3.14159265358979323846;

double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

// ---- The continuous texture images and their texels ------------------------------------------

enum class Pattern { checker, detail };

struct Wave {
    double m, n;         // whole cycles per texture along u and v
    glm::dvec3 amplitude; // per channel, 8-bit units
    double phase;
};

// The procedural image's cosines: fixed seed, frequencies spread logarithmically from 3 to
// 100 cycles per texture in random directions, amplitudes summing to at most 120 per channel
// (values stay within [8, 248]).
std::vector<Wave> detail_waves() {
    std::mt19937 rng(20061113);
    std::uniform_real_distribution<double> unit(0, 1);
    std::vector<Wave> waves;
    const int count = 12;
    glm::dvec3 sum(0.0);
    for (int k = 0; k < count; ++k) {
        const double radius = 3 * std::pow(100.0 / 3, k / double(count - 1));
        const double angle = 2 * kPi * unit(rng);
        Wave w;
        w.m = std::round(radius * std::cos(angle));
        w.n = std::round(radius * std::sin(angle));
        if (w.m == 0 && w.n == 0) w.m = 1;
        w.amplitude = glm::dvec3(0.4 + 0.6 * unit(rng), 0.4 + 0.6 * unit(rng), 0.4 + 0.6 * unit(rng));
        w.phase = 2 * kPi * unit(rng);
        sum += w.amplitude;
        waves.push_back(w);
    }
    for (Wave &w : waves)
        w.amplitude *= 120.0 / std::max({sum.x, sum.y, sum.z});
    return waves;
}

const glm::dvec3 kCheckLight(235, 225, 200), kCheckDark(30, 40, 70);

// The continuous image at (u, v), level-0 texel units (periodic: GL_REPEAT).
struct ContinuousImage {
    Pattern pattern;
    std::vector<Wave> waves;

    glm::dvec3 at(double u, double v) const {
        if (pattern == Pattern::checker) {
            const long i = static_cast<long>(std::floor(u / kCheck));
            const long j = static_cast<long>(std::floor(v / kCheck));
            return ((i + j) & 1) ? kCheckLight : kCheckDark;
        }
        glm::dvec3 c(128.0);
        const double k = 2 * kPi / kTexture;
        for (const Wave &w : waves)
            c += w.amplitude * std::cos(k * (w.m * u + w.n * v) + w.phase);
        return c;
    }
};

// Level 0: the image at each texel's centre, rounded; the rest as gluBuild2DMipmaps makes them.
std::shared_ptr<const gt::ref::Texture> make_texture(const ContinuousImage &image) {
    std::vector<std::uint8_t> rgb(kTexture * kTexture * 3);
    for (int j = 0; j < kTexture; ++j)
        for (int i = 0; i < kTexture; ++i) {
            const glm::dvec3 c = image.at(i + 0.5, j + 0.5);
            for (int ch = 0; ch < 3; ++ch)
                rgb[(j * kTexture + i) * 3 + ch] =
                    static_cast<std::uint8_t>(std::lround(std::clamp(c[ch], 0.0, 255.0)));
        }
    return std::make_shared<const gt::ref::Texture>(
        gt::ref::glu_build_mipmaps(GL_TEXTURE_2D, GL_RGB, kTexture, kTexture, 1, rgb.data()));
}

// ---- Scenes ---------------------------------------------------------------------------------

struct Scene {
    const char *name;
    const char *what;
    Pattern pattern;
    // Ground plane: q from 1 (bottom row) down to q_min (top row); `rate` texels per pixel
    // along both axes at the bottom (of a 512x512 view), so rate / q across and rate / q^2 in
    // depth: anisotropy 1 / q. q_min = 1: an affine view at `rate` texels per pixel.
    double q_min, rate, angle_degrees;
    glm::dvec2 offset; // texels
};

const Scene kScenes[] = {
    {"plane_checker", "receding plane, 256^2 checkerboard (8-texel checks), 0.5 to 18 texels/pixel",
     Pattern::checker, 1.0 / 6, 0.5, 30, {37.3, 11.1}},
    {"plane_detail", "receding plane, 256^2 band-limited procedural image, 0.5 to 18 texels/pixel",
     Pattern::detail, 1.0 / 6, 0.5, 30, {37.3, 11.1}},
    {"magnified", "procedural image magnified 12x (1/12 texel per pixel), rotated 25 degrees",
     Pattern::detail, 1.0, 1.0 / 12, 25, {100.3, 60.7}},
    {"grazing", "grazing plane, checkerboard, up to 12 x 288 texels/pixel (24:1 anisotropy)",
     Pattern::checker, 1.0 / 24, 0.5, 10, {19.7, 5.3}},
};

// The part of a scene a run renders: window pixels [x0, x0 + size)^2 of the view's
// view x view pixels (the whole view but for --quick, which renders a crop of its middle, so
// footprints stay as large as in the full run and the ground truth as cheap per pixel).
struct View {
    int view = 512, x0 = 0, y0 = 0, size = 512;
};

// The scene's map for a size x size window: the same view at any size (texel rates scale with
// 512 / size). In X = x / size, Y = y / size: Q = 1 - (1 - q_min) Y; before rotation
// U Q = k (X - 1/2), V Q = k Y (plane) or k (Y - 1/2) (affine), k = rate * 512, then rotated
// and offset, S = U Q / 256, T = V Q / 256.
ProjectiveMap scene_map(const Scene &sc, int size) {
    const double k = sc.rate * kViewSize;
    const double a = sc.angle_degrees * kPi / 180, c = std::cos(a), s = std::sin(a);
    const bool plane = sc.q_min < 1;
    // Planes as (coefficient of X, of Y, constant).
    const glm::dvec3 q(0, -(1 - sc.q_min), 1);
    const glm::dvec3 uq0(k, 0, -k / 2), vq0(0, k, plane ? 0 : -k / 2);
    const glm::dvec3 uq = c * uq0 - s * vq0 + sc.offset.x * q;
    const glm::dvec3 vq = s * uq0 + c * vq0 + sc.offset.y * q;
    auto pixels = [size](glm::dvec3 p, double scale) {
        return glm::dvec3(p.x / size, p.y / size, p.z) * scale;
    };
    ProjectiveMap m;
    m.q = pixels(q, 1);
    m.s = pixels(uq, 1.0 / kTexture);
    m.t = pixels(vq, 1.0 / kTexture);
    return m;
}

// The view's map scaled by n (supersampling: n x n window pixels per view pixel), its window
// pixel (0, 0) at view pixel (x0, y0).
ProjectiveMap view_map(const Scene &sc, const View &v, int n = 1) {
    ProjectiveMap m = scene_map(sc, v.view * n);
    const double x0 = double(v.x0) * n, y0 = double(v.y0) * n;
    for (glm::dvec3 *p : {&m.s, &m.t, &m.r, &m.q})
        p->z += p->x * x0 + p->y * y0;
    return m;
}

// ---- Methods --------------------------------------------------------------------------------

struct Method {
    const char *name;
    int min_filter, mag_filter;
    double anisotropy;
    int supersample; // N: N x N samples per pixel, 1 otherwise
    // Texel fetches per pixel as the lecture counts them (1 for NEAREST, 4 bilinear, 8
    // trilinear; the spec's N' <= N trilinear samples for anisotropy: an upper bound, Mesa's
    // EWA reads every texel under its ellipse instead; N^2 trilinear samples).
    double fetches;
    bool reference_only = false;
};

const Method kMethods[] = {
    {"nearest", GL_NEAREST, GL_NEAREST, 1, 1, 1},
    {"linear", GL_LINEAR, GL_LINEAR, 1, 1, 4},
    {"nearest_mipmap_nearest", GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST, 1, 1, 1},
    {"linear_mipmap_nearest", GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR, 1, 1, 4},
    {"nearest_mipmap_linear", GL_NEAREST_MIPMAP_LINEAR, GL_NEAREST, 1, 1, 2},
    {"linear_mipmap_linear", GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 1, 1, 8},
    {"aniso2", GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 2, 1, 16},
    {"aniso4", GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 4, 1, 32},
    {"aniso8", GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 8, 1, 64},
    {"aniso16", GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 16, 1, 128},
    {"supersample2", GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 1, 2, 32},
    {"supersample4", GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 1, 4, 128},
    {"supersample8", GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 1, 8, 512},
    // The slide's "average of texels inside a pixel": the reference only, fetches measured.
    {"texel_average", GL_NEAREST, GL_NEAREST, 1, 1, 0, true},
};

gt::ref::Sampler sampler(const Method &m) {
    gt::ref::Sampler s;
    s.min_filter = m.min_filter;
    s.mag_filter = m.mag_filter;
    s.max_anisotropy = m.anisotropy;
    return s;
}

int log2_int(int n) {
    int k = 0;
    while ((1 << k) < n)
        ++k;
    return k;
}

// ---- Options --------------------------------------------------------------------------------

struct Options {
    View v;
    int frames = 9, rounds = 3, warmup = 2;
    double budget = 1.5; // seconds of timed frames per method and round, beyond the first 3
    std::vector<std::string> drivers{"llvmpipe", "softpipe"};
    bool reference = true, write_images = true;
    std::string out_dir, gl_driver;
};

std::vector<std::string> split(const std::string &text, char sep) {
    std::vector<std::string> parts;
    std::stringstream in(text);
    for (std::string p; std::getline(in, p, sep);)
        if (!p.empty()) parts.push_back(p);
    return parts;
}

// Frames of one method in one round: warm-up frames (the first compiles the shader variant),
// then timed ones until `budget` seconds have gone into them, at least 3 and at most
// `frames`; a frame slower than the budget (softpipe supersampling: seconds) gets one warm-up
// frame and one timed frame a round, so R rounds give it R.
std::vector<double> time_frames(const Options &o, const std::function<void()> &frame) {
    std::vector<double> times;
    for (int k = 0; k < o.warmup; ++k) {
        const auto t0 = Clock::now();
        frame();
        if (seconds_since(t0) > o.budget) break;
    }
    const auto start = Clock::now();
    while (static_cast<int>(times.size()) < o.frames) {
        const auto t0 = Clock::now();
        frame();
        times.push_back(seconds_since(t0));
        if (seconds_since(start) > o.budget && (times.size() >= 3 || times.back() > o.budget))
            break;
    }
    return times;
}

std::string image_path(const Options &o, const Scene &sc, const std::string &engine,
                       const Method *m) {
    return o.out_dir + "/images/" + sc.name + "/" + engine + "_" + (m ? m->name : "truth") + ".png";
}

void progress(const std::string &what) {
    std::fprintf(stderr, "\r\033[K%s", what.c_str());
    std::fflush(stderr);
}

// ---- GL (child process) ---------------------------------------------------------------------

// A power-of-two RGBA8 render target with levels 0 .. log2(n), for supersampling by n.
struct Supersampler {
    GLuint texture = 0, framebuffer = 0;
    int n = 1, size = 0, top = 0;

    Supersampler(int factor, int window) : n(factor), size(window * factor), top(log2_int(factor)) {
        glGenTextures(1, &texture);
        glBindTexture(GL_TEXTURE_2D, texture);
        for (int l = 0; l <= top; ++l)
            glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA8, size >> l, size >> l, 0, GL_RGBA,
                         GL_UNSIGNED_BYTE, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, top);
        // The downsampled level is read texel for texel: NEAREST on level log2(n) only.
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, static_cast<float>(top));
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, static_cast<float>(top));
        glGenFramebuffers(1, &framebuffer);
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
        if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw std::runtime_error("supersampling framebuffer incomplete");
        glBindFramebuffer(GL_FRAMEBUFFER, gt::target_framebuffer());
    }
    ~Supersampler() {
        glDeleteFramebuffers(1, &framebuffer);
        glDeleteTextures(1, &texture);
    }
    Supersampler(const Supersampler &) = delete;
    Supersampler &operator=(const Supersampler &) = delete;
};

int run_gl(const Options &o) {
    setenv("GALLIUM_DRIVER", o.gl_driver.c_str(), 1);
    auto ctx = gt::make_egl_context(false);
    const int W = o.v.size;
    ctx->resize(W, W);
    std::printf("renderer\t%s\t%s\n", gt::gl_renderer().c_str(), gt::gl_version().c_str());
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glClearColor(0, 0, 0, 1);
    const std::vector<Wave> waves = detail_waves();
    std::map<int, std::unique_ptr<Supersampler>> targets;
    size_t done = 0;
    const size_t total = std::size(kScenes) * (std::size(kMethods) - 1);
    for (const Scene &sc : kScenes) {
        const auto tex = make_texture({sc.pattern, waves});
        GLuint name = 0;
        glGenTextures(1, &name);
        glBindTexture(GL_TEXTURE_2D, name);
        gt::gl_upload_levels(GL_TEXTURE_2D, *tex);
        for (const Method &m : kMethods) {
            if (m.reference_only) continue;
            progress("bench_filters: " + o.gl_driver + " " + sc.name + " " + m.name + " (" +
                     std::to_string(++done) + "/" + std::to_string(total) + ")");
            glBindTexture(GL_TEXTURE_2D, name);
            gt::gl_apply_sampler(GL_TEXTURE_2D, sampler(m));
            std::function<void()> frame;
            const ProjectiveMap map = view_map(sc, o.v);
            if (m.supersample == 1) {
                frame = [&] {
                    glClear(GL_COLOR_BUFFER_BIT);
                    gt::gl_draw_projective_quad(map, 0, 0, W, W);
                    glFinish();
                };
            } else {
                auto &target = targets[m.supersample];
                if (!target) target = std::make_unique<Supersampler>(m.supersample, W);
                const Supersampler &ss = *target;
                const ProjectiveMap big = view_map(sc, o.v, m.supersample);
                ProjectiveMap unit; // texcoords 0..1 over the window: texel for texel
                unit.s = {1.0 / W, 0, 0};
                unit.t = {0, 1.0 / W, 0};
                frame = [&, big, unit] {
                    glBindFramebuffer(GL_FRAMEBUFFER, ss.framebuffer);
                    gt::gl_window_coordinates(ss.size, ss.size);
                    glBindTexture(GL_TEXTURE_2D, name);
                    glClear(GL_COLOR_BUFFER_BIT);
                    gt::gl_draw_projective_quad(big, 0, 0, ss.size, ss.size);
                    glBindTexture(GL_TEXTURE_2D, ss.texture);
                    glGenerateMipmap(GL_TEXTURE_2D); // 2x2 box averages, log2 N times
                    glBindFramebuffer(GL_FRAMEBUFFER, gt::target_framebuffer());
                    gt::gl_window_coordinates(W, W);
                    glClear(GL_COLOR_BUFFER_BIT);
                    gt::gl_draw_projective_quad(unit, 0, 0, W, W);
                    glFinish();
                };
            }
            gt::gl_window_coordinates(W, W);
            const std::vector<double> times = time_frames(o, frame);
            std::printf("row\t%s\t%s\t", sc.name, m.name);
            for (size_t k = 0; k < times.size(); ++k)
                std::printf("%s%.9f", k ? ";" : "", times[k]);
            std::printf("\n");
            std::fflush(stdout);
            if (o.write_images)
                gt::write_png(image_path(o, sc, o.gl_driver, &m), ctx->read_pixels());
            if (glGetError() != GL_NO_ERROR) {
                std::fprintf(stderr, "\nbench_filters: GL error in %s %s\n", sc.name, m.name);
                return 1;
            }
        }
        glDeleteTextures(1, &name);
    }
    return 0;
}

// ---- The reference and the ground truth (parent process) ------------------------------------

// Rows [0, height) by `threads` threads, interleaved (the far rows of a plane cost the most).
void parallel_rows(int height, const std::function<void(int)> &row) {
    const int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t)
        pool.emplace_back([&, t] {
            for (int y = t; y < height; y += threads)
                row(y);
        });
    for (int y = 0; y < height; y += threads)
        row(y);
    for (auto &th : pool)
        th.join();
}

struct Truth {
    int size = 0;
    std::vector<glm::dvec3> color; // row 0 at the bottom
    double footprint_texels = 0;   // mean |det J|: texels under a pixel
    double seconds = 0;
};

// A convex polygon's area (vertices in order, either orientation).
double polygon_area(const std::vector<glm::dvec2> &p) {
    double a = 0;
    for (size_t k = 0; k < p.size(); ++k) {
        const glm::dvec2 &u = p[k], &w = p[(k + 1) % p.size()];
        a += u.x * w.y - u.y * w.x;
    }
    return std::abs(a) / 2;
}

// Sutherland-Hodgman: polygon clipped to the left of a -> b (the inside of a counterclockwise
// convex polygon).
std::vector<glm::dvec2> clip(const std::vector<glm::dvec2> &in, glm::dvec2 a, glm::dvec2 b) {
    std::vector<glm::dvec2> out;
    auto side = [&](glm::dvec2 p) { return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x); };
    for (size_t k = 0; k < in.size(); ++k) {
        const glm::dvec2 p = in[k], q = in[(k + 1) % in.size()];
        const double sp = side(p), sq = side(q);
        if (sp >= 0) out.push_back(p);
        if ((sp >= 0) != (sq >= 0)) out.push_back(p + (q - p) * (sp / (sp - sq)));
    }
    return out;
}

// Window position of texture position (s, t): the map inverted (a projective map's inverse is
// one too), so a check's preimage is the quadrilateral of its corners' preimages.
struct InverseMap {
    glm::dmat3 m; // (x, y, 1) ~ m (s, t, 1)
    explicit InverseMap(const ProjectiveMap &map) {
        // Columns of the forward matrix are the coefficients of x, y and 1.
        const glm::dmat3 f(glm::dvec3(map.s.x, map.t.x, map.q.x),
                           glm::dvec3(map.s.y, map.t.y, map.q.y),
                           glm::dvec3(map.s.z, map.t.z, map.q.z));
        m = glm::inverse(f);
    }
    glm::dvec2 at(double s, double t) const {
        const glm::dvec3 h = m * glm::dvec3(s, t, 1);
        return {h.x / h.z, h.y / h.z};
    }
};

// The checkerboard, exactly: each pixel square clipped against the preimage of every light
// check its footprint touches; the light area fraction blends the two colours.
void checker_truth(const ProjectiveMap &map, int size, std::vector<glm::dvec3> &color) {
    const InverseMap inv(map);
    parallel_rows(size, [&](int y) {
        for (int x = 0; x < size; ++x) {
            glm::dvec2 lo(1e300), hi(-1e300);
            for (int c = 0; c < 4; ++c) {
                const glm::dvec3 st = map.at(x + (c & 1), y + (c >> 1));
                const glm::dvec2 uv = glm::dvec2(st) * double(kTexture) / double(kCheck);
                lo = glm::min(lo, uv);
                hi = glm::max(hi, uv);
            }
            double light = 0;
            const std::vector<glm::dvec2> square = {
                {x, y}, {x + 1.0, y}, {x + 1.0, y + 1.0}, {x, y + 1.0}};
            for (long j = static_cast<long>(std::floor(lo.y)); j <= static_cast<long>(hi.y); ++j)
                for (long i = static_cast<long>(std::floor(lo.x)); i <= static_cast<long>(hi.x);
                     ++i) {
                    if (!((i + j) & 1)) continue;
                    const double k = double(kCheck) / kTexture;
                    glm::dvec2 q[4] = {inv.at(i * k, j * k), inv.at((i + 1) * k, j * k),
                                       inv.at((i + 1) * k, (j + 1) * k), inv.at(i * k, (j + 1) * k)};
                    const double orient = (q[1].x - q[0].x) * (q[2].y - q[0].y) -
                                          (q[1].y - q[0].y) * (q[2].x - q[0].x);
                    if (orient < 0) std::swap(q[1], q[3]); // counterclockwise
                    std::vector<glm::dvec2> poly = square;
                    for (int e = 0; e < 4 && !poly.empty(); ++e)
                        poly = clip(poly, q[e], q[(e + 1) % 4]);
                    if (poly.size() >= 3) light += polygon_area(poly);
                }
            light = std::clamp(light, 0.0, 1.0);
            color[static_cast<size_t>(y) * size + x] = kCheckDark + (kCheckLight - kCheckDark) * light;
        }
    });
}

// The cosine sum, analytically per sub-cell: over a parallelogram p + J [-1/2, 1/2]^2 the mean
// of cos(w . u + phase) is cos(w . p + phase) sinc(w . J_x / 2) sinc(w . J_y / 2), exact where
// the map is affine; each pixel is split into n x n sub-cells (the perspective map is affine
// to about 1% across a pixel, far less across a sub-cell).
void detail_truth(const ProjectiveMap &map, const std::vector<Wave> &waves, int size, int n,
                  std::vector<glm::dvec3> &color) {
    const double k = 2 * kPi / kTexture;
    auto sinc = [](double z) { return std::abs(z) < 1e-8 ? 1.0 : std::sin(z) / z; };
    parallel_rows(size, [&](int y) {
        for (int x = 0; x < size; ++x) {
            glm::dvec3 sum(0.0);
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) {
                    const double px = x + (i + 0.5) / n, py = y + (j + 0.5) / n;
                    const glm::dvec3 st = map.at(px, py);
                    glm::dvec3 dx, dy;
                    map.derivatives(px, py, dx, dy);
                    const glm::dvec2 uv = glm::dvec2(st) * double(kTexture);
                    const glm::dvec2 jx = glm::dvec2(dx) * double(kTexture) / double(n);
                    const glm::dvec2 jy = glm::dvec2(dy) * double(kTexture) / double(n);
                    glm::dvec3 c(128.0);
                    for (const Wave &w : waves) {
                        const glm::dvec2 omega = k * glm::dvec2(w.m, w.n);
                        c += w.amplitude * (std::cos(glm::dot(omega, uv) + w.phase) *
                                            sinc(glm::dot(omega, jx) / 2) *
                                            sinc(glm::dot(omega, jy) / 2));
                    }
                    sum += c;
                }
            color[static_cast<size_t>(y) * size + x] = sum / double(n * n);
        }
    });
}

// The same mean by brute force, for the cross-check: n x n points per pixel (midpoint rule).
void sampled_truth(const ProjectiveMap &map, const ContinuousImage &image, int size, int n,
                   std::vector<glm::dvec3> &color) {
    parallel_rows(size, [&](int y) {
        for (int x = 0; x < size; ++x) {
            glm::dvec3 sum(0.0);
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) {
                    const glm::dvec3 st = map.at(x + (i + 0.5) / n, y + (j + 0.5) / n);
                    sum += image.at(st.x * kTexture, st.y * kTexture);
                }
            color[static_cast<size_t>(y) * size + x] = sum / double(n * n);
        }
    });
}

// How a truth was computed (for truth.csv).
struct TruthMethod {
    std::string how;
    int parameter; // sub-cells per axis, 0 for the exact checkerboard
};

Truth ground_truth(const Scene &sc, const ContinuousImage &image, const View &v,
                   const TruthMethod &how) {
    const int size = v.size;
    Truth t;
    t.size = size;
    t.color.assign(static_cast<size_t>(size) * size, glm::dvec3(0.0));
    const ProjectiveMap map = view_map(sc, v);
    const auto t0 = Clock::now();
    if (how.how == "exact")
        checker_truth(map, size, t.color);
    else if (how.how == "analytic")
        detail_truth(map, image.waves, size, how.parameter, t.color);
    else
        sampled_truth(map, image, size, how.parameter, t.color);
    t.seconds = seconds_since(t0);
    double area = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            glm::dvec3 dx, dy;
            map.derivatives(x + 0.5, y + 0.5, dx, dy);
            area += std::abs(dx.x * dy.y - dx.y * dy.x) * kTexture * kTexture;
        }
    t.footprint_texels = area / (double(size) * size);
    return t;
}

// The same image under a Gaussian pixel filter (sigma = 1/2 pixel, truncated at 3 sigma per
// axis: the width of Heckbert's EWA weights exp(-2 r^2) that both Mesa drivers use): the box
// truth on a grid of f x f sub-pixels per pixel (exact or analytic per sub-pixel, as above)
// over the window and a 2-pixel margin, convolved with the Gaussian sampled at sub-pixel
// centres (separable, weights normalized). f = 8, checked against f = 4 (a midpoint rule: the
// error falls as 1/f^2, so f = 8's is about a quarter of the difference).
constexpr double kGaussSigma = 0.5;

Truth gaussian_truth(const Scene &sc, const ContinuousImage &image, const View &v, int f) {
    constexpr int margin = 2;
    const View fine_view{v.view * f, (v.x0 - margin) * f, (v.y0 - margin) * f,
                         (v.size + 2 * margin) * f};
    const bool checker = sc.pattern == Pattern::checker;
    const Truth fine =
        ground_truth(sc, image, fine_view, checker ? TruthMethod{"exact", 0} : TruthMethod{"analytic", 1});
    // Taps: sub-pixel m (relative to the pixel's first) has its centre at (m + 1/2) / f - 1/2
    // pixels from the pixel's centre; those within 3 sigma count.
    std::vector<int> offsets;
    std::vector<double> weights;
    double total = 0;
    for (int m = -margin * f; m < (margin + 1) * f; ++m) {
        const double d = (m + 0.5) / f - 0.5;
        if (std::abs(d) > 3 * kGaussSigma) continue;
        offsets.push_back(m);
        weights.push_back(std::exp(-d * d / (2 * kGaussSigma * kGaussSigma)));
        total += weights.back();
    }
    for (double &w : weights)
        w /= total;
    const int fw = fine_view.size;
    // Along x into rows of the fine grid at output columns, then along y.
    std::vector<glm::dvec3> across(static_cast<size_t>(fw) * v.size, glm::dvec3(0.0));
    parallel_rows(fw, [&](int j) {
        for (int x = 0; x < v.size; ++x) {
            glm::dvec3 sum(0.0);
            for (size_t k = 0; k < offsets.size(); ++k)
                sum += weights[k] * fine.color[static_cast<size_t>(j) * fw + (x + margin) * f + offsets[k]];
            across[static_cast<size_t>(j) * v.size + x] = sum;
        }
    });
    Truth t;
    t.size = v.size;
    t.color.assign(static_cast<size_t>(v.size) * v.size, glm::dvec3(0.0));
    t.seconds = fine.seconds;
    parallel_rows(v.size, [&](int y) {
        for (int x = 0; x < v.size; ++x) {
            glm::dvec3 sum(0.0);
            for (size_t k = 0; k < offsets.size(); ++k)
                sum += weights[k] * across[static_cast<size_t>((y + margin) * f + offsets[k]) * v.size + x];
            t.color[static_cast<size_t>(y) * v.size + x] = sum;
        }
    });
    return t;
}

// The slide's "average of texels inside a pixel" (the theory made discrete): the mean of every
// level-0 texel whose centre lies inside the pixel's footprint (the pixel square mapped to
// texel space: a convex quadrilateral), or the nearest texel where none does (magnified).
// Returns the mean number of texels read per pixel.
double texel_average(const gt::ref::Texture &tex, const ProjectiveMap &map, int size,
                     std::vector<glm::dvec3> &color) {
    const gt::ref::Level &l0 = tex.level(0);
    std::vector<double> reads(size, 0);
    auto texel = [&](long i, long j) {
        const long w = l0.width, h = l0.height;
        const gt::ref::Texel &c = l0.at(static_cast<int>(((i % w) + w) % w),
                                        static_cast<int>(((j % h) + h) % h));
        return glm::dvec3(c.r, c.g, c.b);
    };
    parallel_rows(size, [&](int y) {
        for (int x = 0; x < size; ++x) {
            glm::dvec2 q[4];
            glm::dvec2 lo(1e300), hi(-1e300);
            const int order[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
            for (int c = 0; c < 4; ++c) {
                q[c] = glm::dvec2(map.at(x + order[c][0], y + order[c][1])) * double(kTexture);
                lo = glm::min(lo, q[c]);
                hi = glm::max(hi, q[c]);
            }
            const double orient =
                (q[1].x - q[0].x) * (q[2].y - q[0].y) - (q[1].y - q[0].y) * (q[2].x - q[0].x);
            if (orient < 0) std::swap(q[1], q[3]);
            glm::dvec3 sum(0.0);
            long count = 0;
            for (long j = static_cast<long>(std::ceil(lo.y - 0.5));
                 j <= static_cast<long>(std::floor(hi.y - 0.5)); ++j)
                for (long i = static_cast<long>(std::ceil(lo.x - 0.5));
                     i <= static_cast<long>(std::floor(hi.x - 0.5)); ++i) {
                    const glm::dvec2 p(i + 0.5, j + 0.5);
                    bool inside = true;
                    for (int e = 0; e < 4 && inside; ++e) {
                        const glm::dvec2 a = q[e], b = q[(e + 1) % 4];
                        inside = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x) >= 0;
                    }
                    if (!inside) continue;
                    sum += texel(i, j);
                    ++count;
                }
            if (count == 0) {
                const glm::dvec3 st = map.at(x + 0.5, y + 0.5);
                sum = texel(static_cast<long>(std::floor(st.x * kTexture)),
                            static_cast<long>(std::floor(st.y * kTexture)));
                count = 1;
            }
            color[static_cast<size_t>(y) * size + x] = sum / double(count);
            reads[y] += count;
        }
    });
    double mean = 0;
    for (double r : reads)
        mean += r / (double(size) * size);
    return mean;
}

gt::Image to_image(int size, const std::function<glm::dvec3(size_t)> &color) {
    gt::Image im(size, size);
    for (size_t p = 0; p < static_cast<size_t>(size) * size; ++p) {
        const glm::dvec3 c = color(p);
        for (int ch = 0; ch < 3; ++ch)
            im.rgba[p * 4 + ch] =
                static_cast<std::uint8_t>(std::lround(std::clamp(c[ch], 0.0, 255.0)));
        im.rgba[p * 4 + 3] = 255;
    }
    return im;
}

// The reference's image of method m: its ideal, rounded to bytes as a framebuffer would.
// texel_average: also the mean texels it read per pixel, into *reads.
gt::Image reference_image(const Scene &sc, const std::shared_ptr<const gt::ref::Texture> &tex,
                          const Method &m, const View &v, double *reads) {
    const int size = v.size;
    const gt::ref::Sampler smp = sampler(m);
    if (m.reference_only) {
        std::vector<glm::dvec3> c(static_cast<size_t>(size) * size);
        *reads = texel_average(*tex, view_map(sc, v), size, c);
        return to_image(size, [&](size_t p) { return c[p]; });
    }
    if (m.supersample == 1) {
        gt::ref::Expectation e(size, size);
        gt::ref::expect_projective(e, tex, smp, view_map(sc, v), 0, 0, size, size);
        return to_image(size, [&](size_t p) {
            return glm::dvec3(e.ideal(static_cast<int>(p % size), static_cast<int>(p / size)));
        });
    }
    const int n = m.supersample, big = size * n;
    const gt::ref::ProjectiveTexture model(tex, smp, view_map(sc, v, n));
    std::vector<glm::dvec3> sum(static_cast<size_t>(size) * size, glm::dvec3(0.0));
    parallel_rows(size, [&](int y) {
        std::vector<Color> row(big);
        for (int j = 0; j < n; ++j) {
            model.ideal_row(y * n + j, 0, big, row.data());
            for (int x = 0; x < big; ++x)
                sum[static_cast<size_t>(y) * size + x / n] += glm::dvec3(row[x]);
        }
    });
    return to_image(size, [&](size_t p) { return sum[p] / double(n * n); });
}

struct Errors {
    double rmse = 0, max = 0, mean_abs = 0;
};

Errors errors(const gt::Image &im, const Truth &t) {
    Errors e;
    double sq = 0, abs_sum = 0;
    for (size_t p = 0; p < t.color.size(); ++p)
        for (int ch = 0; ch < 3; ++ch) {
            const double d = im.rgba[p * 4 + ch] - t.color[p][ch];
            sq += d * d;
            abs_sum += std::abs(d);
            e.max = std::max(e.max, std::abs(d));
        }
    const double n = 3.0 * t.color.size();
    e.rmse = std::sqrt(sq / n);
    e.mean_abs = abs_sum / n;
    return e;
}

// Runs one driver's child; returns its frame times per (scene, method) and its renderer.
struct DriverRun {
    std::string renderer, version;
    std::map<std::pair<std::string, std::string>, std::vector<double>> times;
};

DriverRun run_driver(const char *self, const Options &o, const std::string &driver,
                     bool write_images) {
    std::string command = std::string("'") + self + "' --gl " + driver + " --size " +
                          std::to_string(o.v.size) + " --view " + std::to_string(o.v.view) +
                          " --x0 " + std::to_string(o.v.x0) + " --y0 " + std::to_string(o.v.y0) +
                          " --frames " + std::to_string(o.frames) +
                          " --warmup " + std::to_string(o.warmup) + " --budget " +
                          std::to_string(o.budget) + " --out-dir '" + o.out_dir + "'";
    if (!write_images) command += " --no-images";
    DriverRun run;
    FILE *pipe = popen(command.c_str(), "r");
    if (!pipe) throw std::runtime_error("cannot run " + command);
    char line[65536];
    while (std::fgets(line, sizeof line, pipe)) {
        std::string text(line);
        while (!text.empty() && (text.back() == '\n' || text.back() == '\r'))
            text.pop_back();
        const std::vector<std::string> f = split(text, '\t');
        if (f.size() == 3 && f[0] == "renderer") {
            run.renderer = f[1];
            const size_t mesa = f[2].find("Mesa ");
            run.version = mesa == std::string::npos ? f[2] : f[2].substr(mesa);
        } else if (f.size() == 4 && f[0] == "row") {
            auto &v = run.times[{f[1], f[2]}];
            for (const std::string &t : split(f[3], ';'))
                v.push_back(std::stod(t));
        }
    }
    if (pclose(pipe) != 0 || run.times.empty())
        throw std::runtime_error(command + " failed");
    return run;
}

std::string cpu_model() {
    std::ifstream in("/proc/cpuinfo");
    for (std::string line; std::getline(in, line);)
        if (line.rfind("model name", 0) == 0) {
            std::string m = line.substr(line.find(':') + 1);
            m.erase(0, m.find_first_not_of(' '));
            return m;
        }
    return "unknown";
}

std::string quoted(const std::string &text) {
    std::string q = "\"";
    for (char c : text)
        q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

struct Stats {
    double median = 0, min = 0, max = 0;
    size_t count = 0;
};
Stats stats(std::vector<double> v) {
    Stats s;
    if (v.empty()) return s;
    std::sort(v.begin(), v.end());
    s.count = v.size();
    s.median = v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
    s.min = v.front();
    s.max = v.back();
    return s;
}

int run_parent(const char *self, const Options &o) {
    std::filesystem::create_directories(o.out_dir);
    for (const Scene &sc : kScenes)
        std::filesystem::create_directories(o.out_dir + "/images/" + sc.name);
    const std::vector<Wave> waves = detail_waves();
    const std::string cpu = cpu_model();
    const unsigned cores = std::thread::hardware_concurrency();

    // Ground truth, and the checks that it has converged: the exact checkerboard against
    // 64 x 64 points per pixel; the analytic cosines at 4 x 4 sub-cells against 8 x 8, and
    // against 16 x 16 points per pixel (an independent brute-force sum).
    std::map<std::string, Truth> truths, gauss_truths;
    std::ofstream tcsv(o.out_dir + "/truth.csv");
    tcsv << "scene,size,truth,seconds,footprint_texels_per_pixel,check,check_seconds,"
            "rms_difference,max_difference\n";
    for (const Scene &sc : kScenes) {
        progress(std::string("bench_filters: ground truth ") + sc.name);
        const ContinuousImage image{sc.pattern, waves};
        const bool checker = sc.pattern == Pattern::checker;
        const TruthMethod how = checker ? TruthMethod{"exact", 0} : TruthMethod{"analytic", 4};
        Truth t = ground_truth(sc, image, o.v, how);
        const std::string truth_name =
            checker ? "exact area (polygon clipping)" : "analytic, 4x4 sub-cells per pixel";
        std::vector<std::pair<std::string, TruthMethod>> checks;
        if (checker)
            checks = {{"midpoint 64x64 points per pixel", {"sampled", 64}}};
        else
            checks = {{"analytic, 8x8 sub-cells per pixel", {"analytic", 8}},
                      {"midpoint 16x16 points per pixel", {"sampled", 16}}};
        for (const auto &[check_name, check_how] : checks) {
            progress(std::string("bench_filters: ground truth ") + sc.name + " against " +
                     check_name);
            const Truth check = ground_truth(sc, image, o.v, check_how);
            double sq = 0, worst = 0;
            for (size_t p = 0; p < t.color.size(); ++p)
                for (int ch = 0; ch < 3; ++ch) {
                    const double d = t.color[p][ch] - check.color[p][ch];
                    sq += d * d;
                    worst = std::max(worst, std::abs(d));
                }
            tcsv << sc.name << "," << o.v.size << "," << quoted(truth_name) << "," << t.seconds
                 << "," << t.footprint_texels << "," << quoted(check_name) << ","
                 << check.seconds << "," << std::sqrt(sq / (3.0 * t.color.size())) << ","
                 << worst << "\n";
        }
        progress(std::string("bench_filters: Gaussian ground truth ") + sc.name);
        Truth g = gaussian_truth(sc, image, o.v, 8);
        {
            progress(std::string("bench_filters: Gaussian ground truth ") + sc.name +
                     " against 4x4 sub-pixels");
            const Truth check = gaussian_truth(sc, image, o.v, 4);
            double sq = 0, worst = 0;
            for (size_t p = 0; p < g.color.size(); ++p)
                for (int ch = 0; ch < 3; ++ch) {
                    const double d = g.color[p][ch] - check.color[p][ch];
                    sq += d * d;
                    worst = std::max(worst, std::abs(d));
                }
            tcsv << sc.name << "," << o.v.size << ","
                 << quoted("Gaussian (sigma 0.5 px), 8x8 sub-pixels per pixel") << ","
                 << g.seconds << "," << t.footprint_texels << ","
                 << quoted("Gaussian, 4x4 sub-pixels per pixel (coarser)") << "," << check.seconds << ","
                 << std::sqrt(sq / (3.0 * g.color.size())) << "," << worst << "\n";
        }
        gt::write_png(image_path(o, sc, "reference", nullptr),
                      to_image(o.v.size, [&](size_t p) { return t.color[p]; }));
        gt::write_png(o.out_dir + "/images/" + sc.name + "/reference_truth_gauss.png",
                      to_image(o.v.size, [&](size_t p) { return g.color[p]; }));
        truths[sc.name] = std::move(t);
        gauss_truths[sc.name] = std::move(g);
    }
    tcsv.close();

    // Rounds: the reference in-process, then each driver's child; every engine's frame times
    // gathered over all rounds, so a load that drifts weighs on all of them alike.
    std::map<std::tuple<std::string, std::string, std::string>, std::vector<double>> times;
    std::map<std::string, DriverRun> runs;
    std::map<std::string, double> measured_fetches; // texel_average's, per scene
    for (int round = 0; round < o.rounds; ++round) {
        const std::string tag =
            "bench_filters: round " + std::to_string(round + 1) + "/" + std::to_string(o.rounds);
        if (o.reference) {
            size_t done = 0;
            for (const Scene &sc : kScenes) {
                const auto tex = make_texture({sc.pattern, waves});
                for (const Method &m : kMethods) {
                    progress(tag + " reference " + sc.name + " " + m.name + " (" +
                             std::to_string(++done) + "/" +
                             std::to_string(std::size(kScenes) * std::size(kMethods)) + ")");
                    gt::Image last;
                    Options ro = o;
                    ro.warmup = 0;
                    ro.frames = std::max(3, o.frames / 3); // it is deterministic and slow
                    double reads = 0;
                    const auto v = time_frames(
                        ro, [&] { last = reference_image(sc, tex, m, o.v, &reads); });
                    if (m.reference_only) measured_fetches[sc.name] = reads;
                    auto &all = times[{"reference", sc.name, m.name}];
                    all.insert(all.end(), v.begin(), v.end());
                    if (round == 0) gt::write_png(image_path(o, sc, "reference", &m), last);
                }
            }
        }
        for (const std::string &driver : o.drivers) {
            progress(tag + " " + driver);
            DriverRun r = run_driver(self, o, driver, round == 0 && o.write_images);
            for (const auto &[key, v] : r.times) {
                auto &all = times[{driver, key.first, key.second}];
                all.insert(all.end(), v.begin(), v.end());
            }
            runs[driver] = std::move(r);
        }
    }
    progress("bench_filters: errors\n");

    const std::string mesa = runs.empty() ? "" : runs.begin()->second.version;
    std::ofstream csv(o.out_dir + "/filters_measured.csv");
    csv << "cpu,cores,mesa,engine,renderer,scene,size,method,min_filter,mag_filter,anisotropy,"
           "supersample,texel_fetches_per_pixel,frames,rounds,ms_median,ms_min,ms_max,rmse,"
           "max_error,mean_abs_error,rmse_gauss,max_error_gauss,image\n";
    csv.precision(6);
    auto machine = [&] { return quoted(cpu) + "," + std::to_string(cores) + "," + quoted(mesa); };
    std::vector<std::string> engines;
    if (o.reference) engines.push_back("reference");
    for (const std::string &d : o.drivers)
        engines.push_back(d);
    for (const Scene &sc : kScenes) {
        const Truth &t = truths[sc.name];
        const std::string truth_png = image_path(o, sc, "reference", nullptr);
        for (const std::string &engine : engines) {
            const std::string renderer =
                engine == "reference" ? "gltexlab reference (CPU, double, " +
                                            std::to_string(cores) + " threads)"
                                      : runs[engine].renderer;
            for (const Method &m : kMethods) {
                if (m.reference_only && engine != "reference") continue;
                const std::string png = image_path(o, sc, engine, &m);
                const gt::Image im = gt::read_png(png);
                const Errors e = errors(im, t), eg = errors(im, gauss_truths[sc.name]);
                const Stats s = stats(times[{engine, sc.name, m.name}]);
                csv << machine() << "," << engine << "," << quoted(renderer) << "," << sc.name
                    << "," << o.v.size << "," << m.name << ","
                    << gt::ref::token_name(m.min_filter) << ","
                    << gt::ref::token_name(m.mag_filter) << "," << m.anisotropy << ","
                    << m.supersample << ","
                    << (m.reference_only ? measured_fetches[sc.name] : m.fetches) << "," << s.count << "," << o.rounds
                    << "," << s.median * 1e3 << "," << s.min * 1e3 << "," << s.max * 1e3 << ","
                    << e.rmse << "," << e.max << "," << e.mean_abs << "," << eg.rmse << ","
                    << eg.max << ","
                    << std::filesystem::relative(png, o.out_dir).string() << "\n";
            }
        }
        // The ground truth's row: its time, and the texels under a pixel (mean footprint area)
        // as its fetches; its convergence is in truth.csv.
        csv << machine() << ",reference,"
            << quoted("ground truth: box over the pixel, midpoint grid (truth.csv)")
            << "," << sc.name << "," << o.v.size << ",truth,,,,," << t.footprint_texels << ",1,1,"
            << t.seconds * 1e3 << "," << t.seconds * 1e3 << "," << t.seconds * 1e3 << ",0,0,0,,,"
            << std::filesystem::relative(truth_png, o.out_dir).string() << "\n";
    }
    if (!csv) {
        std::fprintf(stderr, "bench_filters: cannot write %s/filters_measured.csv\n",
                     o.out_dir.c_str());
        return 1;
    }
    std::printf("bench_filters: wrote %s/filters_measured.csv, truth.csv, images/\n",
                o.out_dir.c_str());
    return 0;
}

} // namespace

int main(int argc, char **argv) try {
    Options o;
    const char *me = "bench_filters";
    for (int k = 1; k < argc; ++k) {
        const std::string a = argv[k];
        auto value = [&]() -> const char * {
            if (k + 1 == argc) {
                std::fprintf(stderr, "%s: %s needs a value\n", me, a.c_str());
                std::exit(2);
            }
            return argv[++k];
        };
        if (a == "--quick") {
            o.v = {512, 224, 224, 64}; // the middle of the view
            o.frames = 3;
            o.rounds = 1;
            o.warmup = 1;
            o.budget = 0.2;
        } else if (a == "--size") {
            o.v.size = o.v.view = gt::bench::parse_count(value(), me, "--size");
        } else if (a == "--view") { // internal: the parent's view, crop and origin
            o.v.view = gt::bench::parse_count(value(), me, "--view");
        } else if (a == "--x0") {
            o.v.x0 = std::atoi(value());
        } else if (a == "--y0") {
            o.v.y0 = std::atoi(value());
        } else if (a == "--frames") {
            o.frames = gt::bench::parse_count(value(), me, "--frames");
        } else if (a == "--rounds") {
            o.rounds = gt::bench::parse_count(value(), me, "--rounds");
        } else if (a == "--warmup") {
            o.warmup = std::atoi(value());
        } else if (a == "--budget") {
            o.budget = std::atof(value());
        } else if (a == "--drivers") {
            o.drivers = split(value(), ',');
        } else if (a == "--no-reference") {
            o.reference = false;
        } else if (a == "--no-images") {
            o.write_images = false;
        } else if (a == "--out-dir") {
            o.out_dir = value();
        } else if (a == "--gl") {
            o.gl_driver = value();
        } else {
            std::fprintf(stderr,
                         "%s: unknown option %s (use --quick, --size N, --frames F, --rounds R, "
                         "--budget SECONDS, --drivers llvmpipe,softpipe, --no-reference, "
                         "--out-dir DIR)\n",
                         me, a.c_str());
            return 2;
        }
    }
    if (o.out_dir.empty()) o.out_dir = std::string(GT_BENCH_RESULTS) + "/filters";
    if (!o.gl_driver.empty()) return run_gl(o);
    return run_parent(argv[0], o);
} catch (const std::exception &e) {
    std::fprintf(stderr, "\nbench_filters: %s\n", e.what());
    return 1;
}
