// Headless modes: one variant, all variants (verified, with images and a report), and the
// mutation test.
#pragma once

#include "cli.hpp"

namespace gt {

// Each returns the process exit status: 0 when everything asked for passed.
int run_headless(const gt_demo &demo, const Settings &settings);

} // namespace gt
