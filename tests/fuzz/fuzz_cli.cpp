// Fuzz target: a command line (arguments separated by NUL bytes) through parse_command_line
// for a demo with wrap_modes' options. It returns settings or throws UsageError, a one-line
// reason naming the option; anything else is a finding.
#include "cli.hpp"
#include "fuzz_check.hpp"
#include "variants.hpp"

#include <GL/gl.h>

#include <string>
#include <vector>

namespace {
const gt_choice wraps[] = {{"repeat", GL_REPEAT},
                           {"mirrored_repeat", GL_MIRRORED_REPEAT},
                           {"clamp_to_edge", GL_CLAMP_TO_EDGE},
                           {"clamp_to_border", GL_CLAMP_TO_BORDER}};
const gt_choice filters[] = {{"nearest", GL_NEAREST}, {"linear", GL_LINEAR}};
const double biases[] = {0.0, -1.0, 1.5}; // a number option too, as demos declare them
const gt_option options[] = {{"wrap", 'w', "GL_TEXTURE_WRAP_S", GT_TOKENS(wraps)},
                             {"filter", 'f', "GL_TEXTURE_MIN_FILTER", GT_TOKENS(filters)},
                             {"bias", 'b', "GL_TEXTURE_LOD_BIAS", GT_NUMBER(-2, 4, 0.25, biases)}};
gt_demo make_demo() {
    gt_demo d{};
    d.name = "fuzz_demo";
    d.title = "the command line, fuzzed";
    d.options = options;
    d.option_count = GT_COUNT(options);
    d.width = d.height = 64;
    d.draw = [](const gt_value *, int, int) {};
    return d;
}
const gt_demo demo = make_demo();
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, size_t size) {
    std::vector<std::string> args{"fuzz_demo"};
    std::string arg;
    for (size_t i = 0; i < size && args.size() < 32; ++i) {
        if (data[i] == 0) {
            args.push_back(arg);
            arg.clear();
        } else {
            arg += static_cast<char>(data[i]);
        }
    }
    if (!arg.empty() && args.size() < 32) args.push_back(arg);
    bool newline = false; // a value with a line break is echoed as given, on two lines
    std::vector<char *> argv;
    for (auto &a : args) {
        argv.push_back(a.data());
        newline = newline || a.find_first_of("\r\n") != std::string::npos;
    }
    argv.push_back(nullptr);
    try {
        const gt::Settings s =
            gt::parse_command_line(demo, static_cast<int>(args.size()), argv.data());
        FUZZ_CHECK(s.width >= 0 && s.width <= 16384 && s.height >= 0 && s.height <= 16384);
        FUZZ_CHECK(!s.all_variants || !s.out_dir.empty());
        FUZZ_CHECK(s.backend == "egl" || s.backend == "osmesa");
    } catch (const gt::UsageError &e) {
        const std::string what = e.what();
        FUZZ_CHECK(!what.empty());
        FUZZ_CHECK(newline || what.find('\n') == std::string::npos);
    }
    return 0;
}
