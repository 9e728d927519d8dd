// Headless GL contexts: EGL surfaceless rendering into an FBO, and OSMesa.
#pragma once

#include "image.hpp"

#include <memory>
#include <string>

namespace gt {

class HeadlessContext {
  public:
    virtual ~HeadlessContext() = default;
    // Makes the context current with a width x height RGBA8 framebuffer bound for drawing.
    virtual void resize(int width, int height) = 0;
    virtual const char *backend_name() const = 0;
    // glFinish, then the bound framebuffer's pixels, rows bottom-up.
    Image read_pixels() const;

  protected:
    int width_ = 0, height_ = 0;
};

// needs_depth: allocate a 24-bit depth buffer (3D demos only).
std::unique_ptr<HeadlessContext> make_egl_context(bool needs_depth);
std::unique_ptr<HeadlessContext> make_osmesa_context(bool needs_depth);

// "llvmpipe (LLVM 15.0.6, 256 bits)" and "4.5 (Compatibility Profile) Mesa 22.3.6".
std::string gl_renderer();
std::string gl_version();

// Reads the framebuffer bound for reading: width x height RGBA8, rows bottom-up.
Image read_framebuffer(int width, int height);

} // namespace gt
