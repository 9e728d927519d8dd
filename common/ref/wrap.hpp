// Texture coordinate wrapping and texel selection (GL 2.1 section 3.8.8, GL 4.6 compatibility
// section 8.14.2 and its table of wrap functions on integer texel coordinates).
#pragma once

namespace gt::ref {

// The texel index returned for "no texel here: use the border color".
constexpr int kBorderTexel = -1000000;

// GL_CLAMP clamps the coordinate itself to [0, 1] before u = s * size is formed; every other
// mode leaves it alone and wraps integer texel indices instead.
double wrap_coordinate(int wrap_mode, double s);

// Maps integer texel index i (from floor(u) or floor(u - 1/2)) into [0, size) or to
// kBorderTexel. linear tells GL_CLAMP which clamp the table gives it: [0, size-1] for NEAREST,
// [-1, size] for LINEAR, where -1 and size are border texels.
int wrap_index(int wrap_mode, int i, int size, bool linear);

// The slide's example: "to repeat textures, use just the fractional part: 5.3 -> 0.3".
double fractional_part(double s);

} // namespace gt::ref
