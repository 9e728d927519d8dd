// Text over the window's frame (stb_easy_font quads in GL 1.1 calls), drawn after the frame
// is final, so it is never part of what is verified or written to a PNG.
#pragma once

#include <string>
#include <vector>

namespace gt {

struct OverlayLine {
    std::string text;
    bool highlight = false; // the option the arrow keys change
};

// Draws lines top-left in a window of width x height pixels over a dark translucent panel;
// every GL state it touches is restored.
void draw_overlay(const std::vector<OverlayLine> &lines, int width, int height);

} // namespace gt
