// The student's window: GLFW, keys cycle the demo's options, the state is in the title.
#pragma once

#include "cli.hpp"

namespace gt {

int run_window(const gt_demo &demo, const Settings &settings);

} // namespace gt
