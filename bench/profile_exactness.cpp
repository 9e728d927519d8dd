// How exactly the llvmpipe precision profile (common/ref/llvmpipe_profile.hpp) predicts
// llvmpipe's bytes: thousands of 16x16 tiles, each a random texture with a full mip chain,
// random sampler state (every min filter with both mag filters, all wrap modes but GL_CLAMP,
// border color, LOD bias, MIN/MAX_LOD, BASE/MAX_LEVEL) and random projective texcoords, drawn
// with GL_QUADS under GL_REPLACE (as tests/gl_differential_test.cpp draws them); every channel
// predicted by the profile. Reports per min filter (and, for tiles every conforming
// implementation magnifies, per mag filter) the fraction predicted exactly, within 1, and the
// worst miss; writes profile.csv and profile_chart.csv (bench/results/, or the directory
// GT_BENCH_OUT names); bench/plot.py profile draws the chart.
// Each modelled detail is also put back to the spec's ideal in turn (ablations), to show which
// channels it decides.
//   GALLIUM_DRIVER=llvmpipe ./bench_profile [frames of 1024 tiles]   (GT_PROFILE_DUMP=n prints
//   the first n pixels the profile misses; --quick: one frame of 16 tiles, for the test that
//   the outputs are well formed)
#include "backend.hpp"
#include "bench_args.hpp"
#include "gl_state.hpp"
#include "random_tiles.hpp"
#include "ref/filter.hpp"
#include "ref/gl_tokens.hpp"
#include "ref/llvmpipe_profile.hpp"
#include "ref/lod.hpp"
#include "ref/projective.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

using gt::ref::Color;
using gt::ref::Sampler;

constexpr int kTile = 16;
int g_tiles_per_side = 32; // --quick: 4 (16 tiles a frame, for the test of the outputs)
int frame_size() { return kTile * g_tiles_per_side; }
constexpr int kDefaultFrames = 6; // 6 x 1024 tiles

const int kWraps[] = {GL_REPEAT, GL_MIRRORED_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER};
using gt::random_tiles::kMagFilters;
using gt::random_tiles::kMinFilters;
using gt::random_tiles::pick;
const auto &kFormats = gt::random_tiles::kReplaceFormats;

struct Tile {
    int format = GL_RGBA;
    std::shared_ptr<gt::ref::Texture> texture;
    Sampler sampler;
    gt::ref::llvmpipe::QuadPrimitive quad;
};

// The parts of a tile's state that select llvmpipe's shader variant (lp_state_fs.c: the
// sampler's wrap modes, filters and which LOD adjustments apply; the texture's format and
// power-of-two sizes). Frame 0 draws them at random; later frames keep them per tile and draw
// everything else anew, so llvmpipe compiles about one variant per tile once.
struct VariantChoice {
    int format, wrap_s, wrap_t;
    bool pot_width, pot_height, bias, lod_clamp, level_range;
};

VariantChoice random_variant(std::mt19937 &rng) {
    VariantChoice v;
    v.format = pick(rng, kFormats);
    v.wrap_s = pick(rng, kWraps);
    v.wrap_t = pick(rng, kWraps);
    v.pot_width = rng() % 2;
    v.pot_height = rng() % 2;
    v.bias = rng() % 3 == 0;
    v.lod_clamp = rng() % 4 == 0;
    v.level_range = rng() % 4 == 0;
    return v;
}

int random_size(std::mt19937 &rng, bool pot) {
    if (pot) return 1 << (rng() % 7);
    for (;;) { // any size up to 64 that is not a power of two
        const int n = 2 + static_cast<int>(rng() % 63);
        if (n & (n - 1)) return n;
    }
}

void random_texture(std::mt19937 &rng, const VariantChoice &v, Tile &c) {
    c.format = v.format;
    const int w = random_size(rng, v.pot_width), h = random_size(rng, v.pot_height);
    c.texture = gt::random_tiles::random_mip_texture(rng, c.format, w, h);
}

// Filters by tile index, so every min/mag pair gets the same share; the rest at random.
void random_sampler(std::mt19937 &rng, const VariantChoice &v, Tile &c, int index) {
    Sampler &s = c.sampler;
    s.min_filter = kMinFilters[index % 6];
    s.mag_filter = kMagFilters[(index / 6) % 2];
    s.wrap_s = v.wrap_s;
    s.wrap_t = v.wrap_t;
    s.border = Color(rng() % 256, rng() % 256, rng() % 256, rng() % 256);
    gt::random_tiles::set_lod_state(rng, {v.bias, v.lod_clamp, v.level_range},
                                    c.texture->level_count(), s);
}

// The differential test's maps.
void random_map(std::mt19937 &rng, Tile &c) {
    const gt::ref::Level &base = c.texture->level(c.sampler.base_level);
    c.quad.map =
        gt::random_tiles::projective_map(rng, base.width, base.height, c.quad.x0, c.quad.y0, kTile);
}

std::vector<Tile> random_tiles(std::mt19937 &rng, const std::vector<VariantChoice> &variants) {
    std::vector<Tile> tiles(static_cast<size_t>(g_tiles_per_side) * g_tiles_per_side);
    for (size_t k = 0; k < tiles.size(); ++k) {
        Tile &c = tiles[k];
        c.quad.x0 = static_cast<int>(k % g_tiles_per_side) * kTile;
        c.quad.y0 = static_cast<int>(k / g_tiles_per_side) * kTile;
        c.quad.width = c.quad.height = kTile;
        random_texture(rng, variants[k], c);
        random_sampler(rng, variants[k], c, static_cast<int>(k));
        random_map(rng, c);
    }
    return tiles;
}

gt::Image render(const std::vector<Tile> &tiles, gt::HeadlessContext &ctx) {
    std::vector<gt::GlTile> gl_tiles;
    for (const Tile &c : tiles)
        gl_tiles.push_back({c.texture.get(), &c.sampler, &c.quad.map, c.quad.x0, c.quad.y0,
                            c.quad.width, c.quad.height});
    return gt::gl_render_tiles(gl_tiles, frame_size(), frame_size(), ctx);
}

// Whether every conforming implementation magnifies the whole tile: the largest lambda any of
// them may use (lod.hpp: every rho approximation, quad differences, bias and clamps) is <= 0.
bool magnified_only(const Tile &c) {
    const gt::ref::Level &base = c.texture->level(c.sampler.base_level);
    gt::ref::TexelDerivatives d[5];
    for (int y = c.quad.y0; y < c.quad.y0 + c.quad.height; ++y)
        for (int x = c.quad.x0; x < c.quad.x0 + c.quad.width; ++x) {
            const int n = gt::ref::derivative_candidates(c.quad.map, x, y, 2,
                                                         {base.width, base.height, 1}, d);
            if (gt::ref::lambda_range(d, n, c.sampler).hi > 0) return false;
        }
    return true;
}

struct Tally {
    long channels = 0, exact = 0, within_one = 0;
    int worst = 0;
    void add(int miss) {
        ++channels;
        exact += miss == 0;
        within_one += miss <= 1;
        worst = std::max(worst, miss);
    }
    double exact_fraction() const { return channels ? double(exact) / channels : 0; }
    double within_one_fraction() const { return channels ? double(within_one) / channels : 0; }
};

std::string describe(const Tile &c) {
    const Sampler &s = c.sampler;
    char text[400];
    std::snprintf(text, sizeof text,
                  "%s %dx%d, wrap %s/%s, min %s, mag %s, bias %.3f, lod [%.3f, %.3f], levels "
                  "[%d, %d]",
                  gt::ref::token_name(c.format).c_str(), c.texture->level(0).width,
                  c.texture->level(0).height, gt::ref::token_name(s.wrap_s).c_str(),
                  gt::ref::token_name(s.wrap_t).c_str(), gt::ref::token_name(s.min_filter).c_str(),
                  gt::ref::token_name(s.mag_filter).c_str(), s.lod_bias, s.min_lod, s.max_lod,
                  s.base_level, s.max_level);
    return text;
}

bool uses_float_path(const Sampler &s) {
    auto simple = [](int w) { return w == GL_REPEAT || w == GL_CLAMP_TO_EDGE; };
    return !simple(s.wrap_s) || !simple(s.wrap_t);
}

using gt::ref::llvmpipe::Ablation;

// Each part of the model put back to the spec's ideal in turn: how many channels it decides.
const std::pair<Ablation, const char *> kAblations[] = {
    {Ablation::ideal_planes, "texcoord planes from the map; not llvmpipe's setup"},
    {Ablation::divide_once, "s = S / Q; not S * (1 / Q)"},
    {Ablation::exact_derivatives, "rho from exact per-pixel derivatives"},
    {Ablation::other_quad_pixels, "quad differences along the other row and column"},
    {Ablation::exact_log2, "lambda from log2; not fast_log2"},
    {Ablation::unquantized_bias, "LOD bias not rounded to 1/256"},
    {Ablation::float_filter, "float filter on every wrap mode; not 8.8"},
    {Ablation::float_mip_weight, "8.8 path: float mip weight; not 8 bits"},
    {Ablation::soa_true_nearest, "float path: NEAREST beside LINEAR not emulated"}};
constexpr size_t kAblationCount = std::size(kAblations);

struct Results {
    std::map<std::string, Tally> by_min, by_mag, by_path;
    Tally by_ablation[kAblationCount];
    // Per ablation, keyed like by_min and by_mag (mag keys prefixed "mag "), for the chart.
    std::map<std::string, Tally> ablation_by_filter[kAblationCount];
    long tiles = 0, magnified_tiles = 0;
    int dumps_left = 0; // GT_PROFILE_DUMP: misses still to print
};

void dump_miss(const Tile &c, int x, int y, const std::uint8_t *gl, const Color &p) {
    const glm::dvec3 st = c.quad.map.at(x + 0.5, y + 0.5);
    std::printf("miss at (%d, %d) s, t %.6f %.6f: GL %d %d %d %d, profile %g %g %g %g; %s\n", x, y,
                st.x, st.y, gl[0], gl[1], gl[2], gl[3], p[0], p[1], p[2], p[3],
                describe(c).c_str());
}

// Every channel of tile c: the profile's prediction and each ablation against GL's byte.
void tally_tile(const Tile &c, const gt::Image &image, Results &r) {
    ++r.tiles;
    const bool magnified = magnified_only(c);
    r.magnified_tiles += magnified;
    Tally &min_tally = r.by_min[gt::ref::token_name(c.sampler.min_filter)];
    Tally *mag_tally = magnified ? &r.by_mag[gt::ref::token_name(c.sampler.mag_filter)] : nullptr;
    Tally &path_tally =
        r.by_path[uses_float_path(c.sampler) ? "float (SoA): MIRRORED_REPEAT or CLAMP_TO_BORDER"
                                             : "8.8 (AoS): REPEAT and CLAMP_TO_EDGE"];
    for (int y = c.quad.y0; y < c.quad.y0 + c.quad.height; ++y)
        for (int x = c.quad.x0; x < c.quad.x0 + c.quad.width; ++x) {
            const std::uint8_t *gl = image.pixel(x, y);
            const Color p = gt::ref::llvmpipe::sample(*c.texture, c.sampler, c.quad, x, y);
            bool missed = false;
            for (int ch = 0; ch < 4; ++ch) {
                const int miss = std::abs(gl[ch] - static_cast<int>(p[ch]));
                missed |= miss > 0;
                min_tally.add(miss);
                path_tally.add(miss);
                if (mag_tally) mag_tally->add(miss);
            }
            for (size_t a = 0; a < kAblationCount; ++a) {
                const Color pa = gt::ref::llvmpipe::sample(*c.texture, c.sampler, c.quad, x, y,
                                                           kAblations[a].first);
                Tally &by_filter =
                    r.ablation_by_filter[a][gt::ref::token_name(c.sampler.min_filter)];
                Tally *by_mag =
                    magnified ? &r.ablation_by_filter[a]["mag " +
                                                         gt::ref::token_name(c.sampler.mag_filter)]
                              : nullptr;
                for (int ch = 0; ch < 4; ++ch) {
                    const int miss = std::abs(gl[ch] - static_cast<int>(pa[ch]));
                    r.by_ablation[a].add(miss);
                    by_filter.add(miss);
                    if (by_mag) by_mag->add(miss);
                }
            }
            if (missed && r.dumps_left > 0) {
                --r.dumps_left;
                dump_miss(c, x, y, gl, p);
            }
        }
}

struct Row {
    std::string group, name;
    const Tally *tally;
};

std::vector<Row> result_rows(Results &r) {
    std::vector<Row> rows;
    for (int f : kMinFilters)
        rows.push_back({"min filter", gt::ref::token_name(f), &r.by_min[gt::ref::token_name(f)]});
    for (int f : kMagFilters)
        rows.push_back({"mag filter (magnified tiles)", gt::ref::token_name(f),
                        &r.by_mag[gt::ref::token_name(f)]});
    for (const auto &[name, tally] : r.by_path)
        rows.push_back({"filter path", name, &tally});
    for (size_t a = 0; a < kAblationCount; ++a)
        rows.push_back({"ablation", kAblations[a].second, &r.by_ablation[a]});
    return rows;
}

void print_table(const std::vector<Row> &rows) {
    std::printf("%-70s %9s %9s %9s %6s\n", "group: name", "channels", "exact", "within 1", "worst");
    for (const Row &r : rows)
        std::printf("%-70s %9ld %8.4f%% %8.4f%% %6d\n", (r.group + ": " + r.name).c_str(),
                    r.tally->channels, 100 * r.tally->exact_fraction(),
                    100 * r.tally->within_one_fraction(), r.tally->worst);
}

bool write_csv(const std::vector<Row> &rows, const std::string &path) {
    std::ofstream csv(path);
    csv << "group,name,channels,exact_fraction,within_one_fraction,worst_miss\n";
    csv.precision(8);
    for (const Row &r : rows)
        csv << r.group << ",\"" << r.name << "\"," << r.tally->channels << ","
            << r.tally->exact_fraction() << "," << r.tally->within_one_fraction() << ","
            << r.tally->worst << "\n";
    return static_cast<bool>(csv);
}

// The exact fraction per min filter and, for magnified tiles, per mag filter: the profile's,
// and beside it those of the ablations that decide the most channels (the chart's data).
bool write_chart_csv(const std::vector<Row> &rows, Results &r, const std::string &renderer,
                     const std::string &path) {
    auto index_of = [](Ablation a) {
        size_t k = 0;
        while (kAblations[k].first != a)
            ++k;
        return k;
    };
    const size_t shown[] = {index_of(Ablation::exact_derivatives), index_of(Ablation::exact_log2),
                            index_of(Ablation::float_filter)};
    const char *legend[] = {"exact derivatives", "log2 for fast_log2", "float, not 8.8"};
    std::ofstream csv(path);
    csv << "renderer,filter,series,exact_fraction\n";
    csv.precision(8);
    for (const Row &row : rows) {
        const bool mag = row.group == "mag filter (magnified tiles)";
        if (row.group != "min filter" && !mag) continue;
        const std::string filter = mag ? row.name + " (mag)" : row.name;
        csv << "\"" << renderer << "\"," << filter << ",profile," << row.tally->exact_fraction()
            << "\n";
        for (size_t k = 0; k < std::size(shown); ++k)
            csv << "\"" << renderer << "\"," << filter << ",\"" << legend[k] << "\","
                << r.ablation_by_filter[shown[k]][mag ? "mag " + row.name : row.name]
                       .exact_fraction()
                << "\n";
    }
    return static_cast<bool>(csv);
}

} // namespace

int main(int argc, char **argv) try {
    const char *driver = std::getenv("GALLIUM_DRIVER");
    if (!driver || std::strcmp(driver, "llvmpipe") != 0) {
        std::fprintf(stderr, "bench_profile: set GALLIUM_DRIVER=llvmpipe (the profile models "
                             "llvmpipe only)\n");
        return 1;
    }
    if (argc > 2) {
        std::fprintf(stderr, "bench_profile: usage: bench_profile [FRAMES | --quick]\n");
        return 2;
    }
    const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
    if (quick) g_tiles_per_side = 4;
    const int frames = quick      ? 1
                       : argc > 1 ? gt::bench::parse_count(argv[1], "bench_profile", "FRAMES")
                                  : kDefaultFrames;
    Results results;
    if (const char *dump = std::getenv("GT_PROFILE_DUMP"))
        results.dumps_left = gt::bench::parse_count(dump, "bench_profile", "GT_PROFILE_DUMP");

    auto ctx = gt::make_egl_context(false);
    ctx->resize(frame_size(), frame_size());
    const std::string renderer = gt::gl_renderer();
    if (renderer.find("llvmpipe") == std::string::npos) {
        std::fprintf(stderr, "bench_profile: the renderer is \"%s\", not llvmpipe\n",
                     renderer.c_str());
        return 1;
    }

    const auto start = std::chrono::steady_clock::now();
    double render_seconds = 0;
    std::mt19937 rng(20261213);
    std::vector<VariantChoice> variants(static_cast<size_t>(g_tiles_per_side) * g_tiles_per_side);
    for (auto &v : variants)
        v = random_variant(rng);
    for (int frame = 0; frame < frames; ++frame) {
        const std::vector<Tile> tiles = random_tiles(rng, variants);
        const auto r0 = std::chrono::steady_clock::now();
        const gt::Image image = render(tiles, *ctx);
        render_seconds +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - r0).count();
        for (const Tile &c : tiles)
            tally_tile(c, image, results);
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    std::printf("llvmpipe precision profile vs %s: %ld tiles of %dx%d (%ld magnified only), "
                "%.1f s (%.1f s rendering)\n",
                renderer.c_str(), results.tiles, kTile, kTile, results.magnified_tiles, seconds,
                render_seconds);
    const std::vector<Row> rows = result_rows(results);
    print_table(rows);
    const char *out_env = std::getenv("GT_BENCH_OUT");
    const std::string out_dir = out_env && *out_env ? out_env : GT_BENCH_RESULTS;
    std::filesystem::create_directories(out_dir);
    const std::string csv_path = out_dir + "/profile.csv";
    if (!write_csv(rows, csv_path)) {
        std::fprintf(stderr, "bench_profile: cannot write %s\n", csv_path.c_str());
        return 1;
    }
    if (!write_chart_csv(rows, results, renderer, out_dir + "/profile_chart.csv")) {
        std::fprintf(stderr, "bench_profile: cannot write %s/profile_chart.csv\n", out_dir.c_str());
        return 1;
    }
    std::printf("wrote %s and profile_chart.csv (plot: bench/plot.py profile %s)\n",
                csv_path.c_str(), out_dir.c_str());
    return 0;
} catch (const std::exception &e) {
    std::fprintf(stderr, "bench_profile: %s\n", e.what());
    return 1;
}
