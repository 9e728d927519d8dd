#include "view.hpp"

namespace {
gt_view current = gt::kInitialView; // one demo, one window: the process holds one view
}

extern "C" gt_view gt_current_view(void) {
    return current;
}

namespace gt {
void set_current_view(const gt_view &view) {
    current = view;
}
} // namespace gt
