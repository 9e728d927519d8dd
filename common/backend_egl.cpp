// EGL on Mesa's surfaceless platform: no window system, no config (EGL_KHR_no_config_context),
// no default framebuffer, so the demo draws into an FBO. The future-proof headless path: OSMesa
// left Mesa in 25.1.
#include "backend.hpp"

#define GL_GLEXT_PROTOTYPES
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>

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
    explicit EglContext(bool needs_depth) : needs_depth_(needs_depth) {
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
        if (!eglBindAPI(EGL_OPENGL_API)) throw std::runtime_error(egl_error("eglBindAPI(OpenGL)"));
        const EGLint attribs[] = {EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                  EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT, EGL_NONE};
        context_ = eglCreateContext(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
        if (context_ == EGL_NO_CONTEXT)
            throw std::runtime_error(egl_error("compatibility context"));
        if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
            throw std::runtime_error(egl_error("eglMakeCurrent"));
    }

    ~EglContext() override {
        if (framebuffer_) {
            glDeleteFramebuffers(1, &framebuffer_);
            glDeleteRenderbuffers(2, renderbuffers_);
        }
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
        eglTerminate(display_);
    }

    void resize(int width, int height) override {
        if (width == width_ && height == height_) return;
        if (!framebuffer_) {
            glGenFramebuffers(1, &framebuffer_);
            glGenRenderbuffers(2, renderbuffers_);
        }
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
        glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[0]);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                  renderbuffers_[0]);
        if (needs_depth_) {
            glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[1]);
            glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
            glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                      renderbuffers_[1]);
        }
        const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE)
            throw std::runtime_error("EGL: framebuffer object incomplete (status 0x" +
                                     std::to_string(status) + ")");
        width_ = width;
        height_ = height;
    }

    const char *backend_name() const override { return "egl"; }

  private:
    bool needs_depth_;
    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
    GLuint framebuffer_ = 0;
    GLuint renderbuffers_[2] = {0, 0};
};

} // namespace

std::unique_ptr<HeadlessContext> make_egl_context(bool needs_depth) {
    return std::make_unique<EglContext>(needs_depth);
}

} // namespace gt
