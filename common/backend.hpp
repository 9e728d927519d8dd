// Headless GL contexts (EGL surfaceless and OSMesa), both drawing into the same kind of
// framebuffer object, so that they rasterize alike (see OffscreenFramebuffer).
#pragma once

#include "image.hpp"

#include <memory>
#include <optional>
#include <string>

namespace gt {

// An RGBA8 colour renderbuffer and, if asked, a 24-bit depth renderbuffer in a framebuffer
// object: the one kind of framebuffer every path draws into. Mesa's gallium drivers flip y for
// window-system framebuffers (an OSMesa buffer, an EGL pbuffer, a window) but not for FBOs:
// the rasterizer then evaluates the attribute planes from the other end of the frame and pairs
// other rows into 2x2 quads, which changes conforming renders at texel edges and mip-level
// boundaries. Drawing into one of these everywhere keeps every path byte-identical.
// Needs a current context for every call, the destructor included.
class OffscreenFramebuffer {
  public:
    explicit OffscreenFramebuffer(bool needs_depth);
    ~OffscreenFramebuffer();
    OffscreenFramebuffer(const OffscreenFramebuffer &) = delete;
    OffscreenFramebuffer &operator=(const OffscreenFramebuffer &) = delete;

    // (Re)allocates width x height storage if the size changed, then bind()s. Throws
    // std::runtime_error if the framebuffer is incomplete.
    void resize(int width, int height);
    // Binds it for drawing and reading and makes it target_framebuffer().
    void bind() const;
    // glFinish, then its pixels, rows bottom-up, whatever framebuffer is bound (the read
    // binding and pack alignment are restored).
    Image read_pixels() const;
    // Copies its colour pixels to (x, y, width, height) of target_fbo (0: the window), pixel
    // for pixel if width x height is its own size (GL_NEAREST scaling otherwise). The scissor
    // test and sRGB conversion, which apply to blits, are off for the copy; the bindings are
    // restored.
    void blit_to(unsigned target_fbo, int x, int y, int width, int height) const;

    unsigned name() const { return framebuffer_; }
    int width() const { return width_; }
    int height() const { return height_; }

  private:
    bool needs_depth_;
    unsigned framebuffer_ = 0;
    unsigned colour_ = 0, depth_ = 0;
    int width_ = 0, height_ = 0;
};

// The framebuffer a demo draws its frame into, in place of 0: the OffscreenFramebuffer bound
// last (0 before any). A demo that renders into its own FBO binds this one back, not 0.
unsigned target_framebuffer();

class HeadlessContext {
  public:
    virtual ~HeadlessContext() = default;
    // Gives the framebuffer width x height and binds it for drawing. The first call also sets
    // the viewport and scissor box to the whole frame, as a window's first binding does.
    void resize(int width, int height);
    virtual const char *backend_name() const = 0;
    // glFinish, then the framebuffer's pixels, rows bottom-up.
    Image read_pixels() const;
    const OffscreenFramebuffer &framebuffer() const { return *framebuffer_; }

  protected:
    // Made by the subclass once its context is current; reset while it still is.
    std::optional<OffscreenFramebuffer> framebuffer_;
};

// needs_depth: allocate a 24-bit depth buffer (3D demos only).
// Both check GALLIUM_DRIVER first and GL_RENDERER after (check_gallium_driver,
// check_renderer) and throw std::runtime_error with a one-line reason.
std::unique_ptr<HeadlessContext> make_egl_context(bool needs_depth);
std::unique_ptr<HeadlessContext> make_osmesa_context(bool needs_depth);

// The software rasterizer GALLIUM_DRIVER selects: "llvmpipe" (also when unset or empty) or
// "softpipe". Throws std::runtime_error naming GALLIUM_DRIVER for any other value: Mesa 22.3's
// OSMesa crashes (SIGSEGV) on a driver it cannot load, EGL fails with EGL_NOT_INITIALIZED.
std::string check_gallium_driver();
// Throws std::runtime_error unless the current context's GL_RENDERER names `driver`.
void check_renderer(const std::string &driver, const char *backend);

// The reasons the two checks above give, or "" when all is well (pure, for tests).
// value: GALLIUM_DRIVER's value, nullptr when unset.
std::string gallium_driver_problem(const char *value);
std::string renderer_problem(const std::string &driver, const std::string &renderer,
                             const char *backend);

// "llvmpipe (LLVM 15.0.6, 256 bits)" and "4.5 (Compatibility Profile) Mesa 22.3.6".
std::string gl_renderer();
std::string gl_version();

// Reads the framebuffer bound for reading: width x height RGBA8, rows bottom-up.
Image read_framebuffer(int width, int height);

} // namespace gt

// For the C demos: gt::target_framebuffer().
// gt_target_framebuffer() of gt_demo.h, for the C demos, is target_framebuffer().
