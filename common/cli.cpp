#include "cli.hpp"

#include "variants.hpp"

#include <cstdlib>
#include <cstring>
#include <filesystem>

#ifndef GT_REFERENCE_DIR
#define GT_REFERENCE_DIR "reference_images"
#endif

namespace gt {

std::string usage(const gt_demo &demo) {
    std::string u =
        std::string("usage: ") + demo.name + " [options]\n" + "  " + demo.title +
        "\n\n"
        "  (no options)            open a window; keys cycle the options below\n"
        "  --headless              render without a window\n"
        "  --backend egl|osmesa    headless backend (default egl)\n"
        "  --size WxH              framebuffer size\n"
        "  --set NAME=VALUE        choose an option value (repeatable)\n"
        "  --frames N              window: quit after N frames; headless: render frame N\n"
        "  --paused                window: the animation starts paused at frame 1 (Space)\n"
        "  --out FILE.png          write the rendered image\n"
        "  --verify                headless: check against the reference and golden image\n"
        "  --all-variants          headless: render and verify every combination\n"
        "  --out-dir DIR           where --all-variants writes images and report.csv\n"
        "  --references DIR        golden images (default " GT_REFERENCE_DIR "/NAME)\n"
        "  --update-references     accept renders that pass the reference as golden\n"
        "  --no-golden             verify against the reference only (golden images are at\n"
        "                          the default size)\n"
        "  --mutate-gl NAME=VALUE  draw with VALUE but verify against the declared one\n"
        "  --mutation-test         every one-option change must fail verification\n"
        "  --shader-mutation-test  every one-token change in its shaders must fail verification\n"
        "  --no-skips              headless: allocate, draw and verify everything (for timing\n"
        "                          what the skips save; also GLTEXLAB_NO_SKIPS=1)\n"
        "  --frame-times FILE.csv  window: each frame's time in ms (no vsync), with --frames\n"
        "  --describe              print the options and keys\n\n"
        "options:\n";
    for (int k = 0; k < demo.option_count; ++k) {
        const gt_option &o = demo.options[k];
        u += std::string("  ") + o.name + " (key " + static_cast<char>(o.key) + ", " + o.param +
             "): " + value_summary(o) + "\n";
    }
    return u;
}

static int parse_int(const std::string &flag, const std::string &text, int lo, int hi) {
    char *end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end || v < lo || v > hi)
        throw UsageError(flag + " '" + text + "': expected a whole number from " +
                         std::to_string(lo) + " to " + std::to_string(hi));
    return static_cast<int>(v);
}

// Only --update-references may write among the golden images (and only renders that pass):
// --out or --out-dir there would replace them with unverified, even --mutate-gl, renders.
// Paths are compared resolved (symlinks, "..") as far as they exist.
static void refuse_outputs_among_goldens(const Settings &s) {
    namespace fs = std::filesystem;
    auto resolved = [](const std::string &p) {
        std::error_code ec;
        fs::path r = fs::weakly_canonical(fs::absolute(p, ec), ec);
        return ec ? fs::absolute(p, ec).lexically_normal() : r;
    };
    auto inside = [](const fs::path &p, const fs::path &root) {
        auto q = p.begin();
        for (const fs::path &part : root) {
            if (part.empty()) break; // a trailing separator
            if (q == p.end() || *q != part) return false;
            ++q;
        }
        return true;
    };
    for (const std::string &root : {std::string(GT_REFERENCE_DIR), s.references}) {
        if (root.empty()) continue;
        const fs::path golden = resolved(root);
        if (!s.out.empty() && inside(resolved(s.out), golden))
            throw UsageError("--out " + s.out + ": lies among the golden images in " +
                             golden.string() + "; only --update-references writes there");
        if (!s.out_dir.empty() && inside(resolved(s.out_dir), golden))
            throw UsageError("--out-dir " + s.out_dir + ": lies among the golden images in " +
                             golden.string() + "; only --update-references writes there");
    }
}

Settings parse_command_line(const gt_demo &demo, int argc, char **argv) {
    Settings s;
    s.references = std::string(GT_REFERENCE_DIR) + "/" + demo.name;
    // The environment reaches every demo that ./gltexlab run starts, unchanged.
    const char *no_skips = std::getenv("GLTEXLAB_NO_SKIPS");
    s.no_skips = no_skips && *no_skips && std::string(no_skips) != "0";
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw UsageError(a + ": needs a value (see --help)");
            return argv[++i];
        };
        if (a == "--headless")
            s.headless = true;
        else if (a == "--backend") {
            s.backend = value();
            if (s.backend != "egl" && s.backend != "osmesa")
                throw UsageError("--backend " + s.backend + ": valid: egl, osmesa");
        } else if (a == "--size") {
            const std::string v = value();
            const auto x = v.find('x');
            if (x == std::string::npos)
                throw UsageError("--size " + v + ": expected WxH, e.g. 256x256");
            s.width = parse_int("--size " + v + ": width", v.substr(0, x), 1, 16384);
            s.height = parse_int("--size " + v + ": height", v.substr(x + 1), 1, 16384);
        } else if (a == "--set")
            s.sets.push_back(value());
        else if (a == "--mutate-gl")
            s.mutations.push_back(value());
        else if (a == "--frames")
            s.frames = parse_int(a, value(), 1, 1000000);
        else if (a == "--paused")
            s.paused = true;
        else if (a == "--out") {
            s.out = value();
            if (s.out.size() < 5 || s.out.compare(s.out.size() - 4, 4, ".png") != 0)
                throw UsageError("--out " + s.out + ": the file name must end in .png");
        } else if (a == "--verify")
            s.verify = true;
        else if (a == "--all-variants")
            s.all_variants = true;
        else if (a == "--mutation-test")
            s.mutation_test = true;
        else if (a == "--shader-mutation-test")
            s.shader_mutation_test = true;
        else if (a == "--out-dir")
            s.out_dir = value();
        else if (a == "--references")
            s.references = value();
        else if (a == "--update-references")
            s.update_references = true;
        else if (a == "--no-golden")
            s.no_golden = true;
        else if (a == "--no-skips")
            s.no_skips = true;
        else if (a == "--frame-times")
            s.frame_times = value();
        else if (a == "--describe")
            s.describe = true;
        else if (a == "--help" || a == "-h")
            s.help = true;
        else
            throw UsageError(a + ": unknown option; valid: --headless --backend --size --set "
                                 "--frames --paused --out --verify --all-variants --out-dir "
                                 "--references --update-references --no-golden --mutate-gl "
                                 "--mutation-test --shader-mutation-test --no-skips --frame-times "
                                 "--describe --help");
    }
    if (!s.frame_times.empty() && (s.headless || s.frames == 0))
        throw UsageError("--frame-times " + s.frame_times +
                         ": times a window's frames; give --frames N, without --headless");
    // Validate the assignments now, so a typo fails before any context is made.
    Choices scratch = default_choices(demo);
    for (const auto &a : s.sets)
        apply_assignment(demo, scratch, a, "--set");
    for (const auto &a : s.mutations)
        apply_assignment(demo, scratch, a, "--mutate-gl");
    const bool batch = s.all_variants || s.mutation_test || s.shader_mutation_test;
    if (s.paused && s.headless)
        throw UsageError("--paused is for the window; headless, --frames N picks the frame");
    if (batch && !s.headless)
        throw UsageError("--all-variants and --mutation-test need --headless");
    if (s.all_variants && s.out_dir.empty()) throw UsageError("--all-variants needs --out-dir DIR");
    if (s.update_references && !s.all_variants)
        throw UsageError("--update-references goes with --all-variants");
    if (s.update_references && s.no_golden)
        throw UsageError("--update-references and --no-golden exclude each other");
    if (batch && (!s.sets.empty() || !s.out.empty()))
        throw UsageError("--set and --out name one variant; --all-variants renders them all");
    refuse_outputs_among_goldens(s);
    return s;
}

} // namespace gt
