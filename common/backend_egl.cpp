// EGL on Mesa's surfaceless platform: no window system, no config (EGL_KHR_no_config_context),
// no default framebuffer, so the demo draws into an OffscreenFramebuffer. The future-proof
// headless path: OSMesa left Mesa in 25.1.
#include "backend.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <stdexcept>
#include <string>

namespace gt {
namespace {

std::string egl_error(const char *what) {
    char hex[16];
    snprintf(hex, sizeof hex, "0x%04x", eglGetError());
    return std::string("EGL: ") + what + " failed (error " + hex + ")";
}

class EglContext final : public HeadlessContext {
  public:
    explicit EglContext(bool needs_depth) {
        auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
            eglGetProcAddress("eglGetPlatformDisplayEXT"));
        if (!get_platform_display)
            throw std::runtime_error("EGL: no eglGetPlatformDisplayEXT (EGL_EXT_platform_base)");
        display_ =
            get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        EGLint major = 0, minor = 0;
        if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, &major, &minor))
            throw std::runtime_error(
                egl_error("surfaceless display (EGL_MESA_platform_surfaceless)"));
        if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(OpenGL)");
        const EGLint attribs[] = {EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                  EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT, EGL_NONE};
        context_ = eglCreateContext(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
        if (context_ == EGL_NO_CONTEXT) fail("compatibility context");
        if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
            fail("eglMakeCurrent");
        framebuffer_.emplace(needs_depth);
    }

    ~EglContext() override {
        framebuffer_.reset(); // its GL objects go while the context is current
        release();
    }

    const char *backend_name() const override { return "egl"; }

  private:
    // Throws the failure of `what` after releasing what was made (no destructor runs for a
    // constructor that throws).
    [[noreturn]] void fail(const char *what) {
        const std::string message = egl_error(what); // before release() resets eglGetError
        release();
        throw std::runtime_error(message);
    }

    void release() {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
        context_ = EGL_NO_CONTEXT;
        eglTerminate(display_);
    }

    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
};

} // namespace

std::unique_ptr<HeadlessContext> make_egl_context(bool needs_depth) {
    return std::make_unique<EglContext>(needs_depth);
}

} // namespace gt
