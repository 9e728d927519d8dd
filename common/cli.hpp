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
    std::string out_dir;
    std::string references; // golden images of this demo
    bool update_references = false;
    bool no_golden = false; // verify against the reference only (e.g. at another --size)
    bool describe = false;
    bool help = false;
};

// Throws UsageError (variants.hpp) with a one-line reason for anything it does not accept.
Settings parse_command_line(const gt_demo &demo, int argc, char **argv);

std::string usage(const gt_demo &demo);

} // namespace gt
