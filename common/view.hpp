// The orbit the window's mouse sets (gt_current_view in gt_demo.h); headless never sets it.
#pragma once

#include "gt_demo.h"

namespace gt {

constexpr gt_view kInitialView{0.0, 0.0, 1.0};
void set_current_view(const gt_view &view);

} // namespace gt
