// EGL on Mesa's surfaceless platform: no window system, no config (EGL_KHR_no_config_context),
// no default framebuffer, so the demo draws into an OffscreenFramebuffer. The future-proof
// headless path: OSMesa left Mesa in 25.1.
#include "backend.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace gt {
namespace {

const char *egl_error_name(EGLint code) {
    // clang-format off
#define GT_EGL_ERROR(e) {e, #e}
    // clang-format on
    static const struct {
        EGLint code;
        const char *name;
    } names[] = {GT_EGL_ERROR(EGL_SUCCESS),           GT_EGL_ERROR(EGL_NOT_INITIALIZED),
                 GT_EGL_ERROR(EGL_BAD_ACCESS),        GT_EGL_ERROR(EGL_BAD_ALLOC),
                 GT_EGL_ERROR(EGL_BAD_ATTRIBUTE),     GT_EGL_ERROR(EGL_BAD_CONFIG),
                 GT_EGL_ERROR(EGL_BAD_CONTEXT),       GT_EGL_ERROR(EGL_BAD_CURRENT_SURFACE),
                 GT_EGL_ERROR(EGL_BAD_DISPLAY),       GT_EGL_ERROR(EGL_BAD_MATCH),
                 GT_EGL_ERROR(EGL_BAD_NATIVE_PIXMAP), GT_EGL_ERROR(EGL_BAD_NATIVE_WINDOW),
                 GT_EGL_ERROR(EGL_BAD_PARAMETER),     GT_EGL_ERROR(EGL_BAD_SURFACE),
                 GT_EGL_ERROR(EGL_CONTEXT_LOST)};
#undef GT_EGL_ERROR
    for (const auto &n : names)
        if (n.code == code) return n.name;
    return "an unknown EGL error";
}

std::string egl_error(const char *what) {
    const EGLint code = eglGetError();
    char hex[16];
    snprintf(hex, sizeof hex, "0x%04x", static_cast<unsigned>(code));
    return std::string("EGL: ") + what + " failed: " + egl_error_name(code) + " (" + hex + ")";
}

class EglContext final : public HeadlessContext {
  public:
    EglContext(bool needs_depth, const std::string &driver) {
        auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
            eglGetProcAddress("eglGetPlatformDisplayEXT"));
        if (!get_platform_display)
            throw std::runtime_error("EGL: no eglGetPlatformDisplayEXT (EGL_EXT_platform_base)");
        display_ =
            get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        EGLint major = 0, minor = 0;
        // The driver check passed, so say which driver it was: it is what Mesa tried to load.
        if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, &major, &minor))
            throw std::runtime_error(
                egl_error("surfaceless display (EGL_MESA_platform_surfaceless)") + " with " +
                driver + (std::getenv("GALLIUM_DRIVER") ? "" : " (GALLIUM_DRIVER unset)"));
        if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(OpenGL)");
        const EGLint attribs[] = {EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                  EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT, EGL_NONE};
        context_ = eglCreateContext(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
        if (context_ == EGL_NO_CONTEXT) fail("compatibility context");
        if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
            fail("eglMakeCurrent");
        try {
            check_renderer(driver, "EGL");
        } catch (...) {
            release();
            throw;
        }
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
    return std::make_unique<EglContext>(needs_depth, check_gallium_driver());
}

} // namespace gt
