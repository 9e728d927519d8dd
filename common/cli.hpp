// Command-line settings of a demo executable.
#pragma once

#include "gt_demo.h"

#include <string>
#include <vector>

namespace gt {

struct Settings {
    bool headless = false;
    std::string backend = "egl";
    int width = 0, height = 0;          // 0: the demo's default
    std::vector<std::string> sets;      // --set NAME=VALUE
    std::vector<std::string> mutations; // --mutate-gl NAME=VALUE
    int frames = 0;                     // window: quit after N frames; headless: render frame N
    bool paused = false;                // window: the animation starts paused at frame 1
    std::string out;                    // one PNG
    bool verify = false;
    bool all_variants = false;
    bool mutation_test = false;
    bool shader_mutation_test = false; // every one-token change in its shaders must fail
    std::string out_dir;
    std::string references; // golden images of this demo
    bool update_references = false;
    bool no_golden = false; // verify against the reference only (e.g. at another --size)
    // Every skip off (--no-skips or GLTEXLAB_NO_SKIPS=1), to measure what the skips save: a
    // depth and stencil buffer for every demo, a fresh context and init() per variant, every
    // animation frame drawn, bounds computed and checked on every pixel, the mask pass always.
    bool no_skips = false;
    // Window: write each drawn frame's time (ms since the previous swap) to this CSV, with the
    // swap interval 0 so the number is what the demo and driver take, not the display's rate.
    std::string frame_times;
    bool describe = false;
    bool help = false;
};

// Throws UsageError (variants.hpp) with a one-line reason for anything it does not accept.
Settings parse_command_line(const gt_demo &demo, int argc, char **argv);

std::string usage(const gt_demo &demo);

} // namespace gt
