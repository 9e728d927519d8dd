// What the backends share: the framebuffer object every path draws into, read-back, and the
// driver checks.
#include "backend.hpp"
#include "gt_demo.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace gt {
namespace {

// One context is current at a time in a demo or test process, so one name suffices.
GLuint g_target_framebuffer = 0;

GLint get_integer(GLenum name) {
    GLint value = 0;
    glGetIntegerv(name, &value);
    return value;
}

std::string hex(unsigned value) {
    char s[16];
    snprintf(s, sizeof s, "0x%04x", value);
    return s;
}

} // namespace

OffscreenFramebuffer::OffscreenFramebuffer(bool needs_depth) : needs_depth_(needs_depth) {
    glGenFramebuffers(1, &framebuffer_);
    glGenRenderbuffers(1, &colour_);
    if (needs_depth_) glGenRenderbuffers(1, &depth_);
}

OffscreenFramebuffer::~OffscreenFramebuffer() {
    if (g_target_framebuffer == framebuffer_) g_target_framebuffer = 0;
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteRenderbuffers(1, &colour_);
    if (depth_) glDeleteRenderbuffers(1, &depth_);
}

void OffscreenFramebuffer::resize(int width, int height) {
    if (width != width_ || height != height_) {
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
        glBindRenderbuffer(GL_RENDERBUFFER, colour_);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
        if (depth_) {
            glBindRenderbuffer(GL_RENDERBUFFER, depth_);
            glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
            glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
        }
        glBindRenderbuffer(GL_RENDERBUFFER, 0);
        const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE)
            throw std::runtime_error("framebuffer object " + std::to_string(width) + "x" +
                                     std::to_string(height) + " incomplete (status " + hex(status) +
                                     ")");
        width_ = width;
        height_ = height;
    }
    bind();
}

void OffscreenFramebuffer::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    g_target_framebuffer = framebuffer_;
}

Image OffscreenFramebuffer::read_pixels() const {
    // A demo may leave its own FBO bound for reading: the frame is ours whatever it did.
    const GLint read = get_integer(GL_READ_FRAMEBUFFER_BINDING);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
    Image image = read_framebuffer(width_, height_);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read));
    return image;
}

void OffscreenFramebuffer::blit_to(unsigned target_fbo, int x, int y, int width, int height) const {
    const GLint read = get_integer(GL_READ_FRAMEBUFFER_BINDING);
    const GLint draw = get_integer(GL_DRAW_FRAMEBUFFER_BINDING);
    const GLboolean scissor = glIsEnabled(GL_SCISSOR_TEST);
    const GLboolean srgb = glIsEnabled(GL_FRAMEBUFFER_SRGB);
    glDisable(GL_SCISSOR_TEST);     // a demo's scissor box would clip the copy
    glDisable(GL_FRAMEBUFFER_SRGB); // an sRGB window would re-encode the bytes
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target_fbo);
    glBlitFramebuffer(0, 0, width_, height_, x, y, x + width, y + height, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read));
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw));
    if (scissor) glEnable(GL_SCISSOR_TEST);
    if (srgb) glEnable(GL_FRAMEBUFFER_SRGB);
}

unsigned target_framebuffer() {
    return g_target_framebuffer;
}

void HeadlessContext::resize(int width, int height) {
    const bool first = framebuffer_->width() == 0;
    framebuffer_->resize(width, height);
    if (first) {
        // There is no window whose size GL would take for these: without it EGL starts at
        // 0 x 0 and OSMesa at its placeholder buffer's size.
        glViewport(0, 0, width, height);
        glScissor(0, 0, width, height);
    }
}

Image HeadlessContext::read_pixels() const {
    return framebuffer_->read_pixels();
}

Image read_framebuffer(int width, int height) {
    Image image(width, height);
    glFinish();
    const GLint alignment = get_integer(GL_PACK_ALIGNMENT);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    glPixelStorei(GL_PACK_ALIGNMENT, alignment);
    return image;
}

std::string gallium_driver_problem(const char *value) {
    // Mesa reads an empty GALLIUM_DRIVER as unset. Its software screen (sw_screen_create)
    // compares the name exactly; of the others this Mesa knows, zink runs only under EGL with
    // LIBGL_ALWAYS_SOFTWARE=1 on a Vulkan CPU driver, virpipe wants a virgl server, d3d12 a
    // WSL GPU, and the reference models llvmpipe and softpipe only.
    if (!value || !*value) return "";
    const std::string v = value;
    if (v == "llvmpipe" || v == "softpipe") return "";
    return "GALLIUM_DRIVER=" + v +
           ": this Mesa's software rasterizers are llvmpipe and softpipe; unset GALLIUM_DRIVER "
           "or set it to one of them";
}

std::string check_gallium_driver() {
    const char *value = std::getenv("GALLIUM_DRIVER");
    const std::string problem = gallium_driver_problem(value);
    if (!problem.empty()) throw std::runtime_error(problem);
    return value && *value ? value : "llvmpipe";
}

std::string renderer_problem(const std::string &driver, const std::string &renderer,
                             const char *backend) {
    // "llvmpipe (LLVM 15.0.6, 256 bits)", "softpipe": the driver's name comes first.
    if (renderer.compare(0, driver.size(), driver) == 0 &&
        (renderer.size() == driver.size() || renderer[driver.size()] == ' '))
        return "";
    std::string s = std::string(backend) + " made its context on '" + renderer + "', not on " +
                    driver + " as GALLIUM_DRIVER asks (unset: llvmpipe)";
    // Mesa's surfaceless EGL takes a GPU's render node first, where GALLIUM_DRIVER does not
    // apply; LIBGL_ALWAYS_SOFTWARE sends it to the software rasterizers.
    if (std::string(backend) == "EGL") s += "; set LIBGL_ALWAYS_SOFTWARE=1 to render in software";
    return s;
}

void check_renderer(const std::string &driver, const char *backend) {
    const std::string problem = renderer_problem(driver, gl_renderer(), backend);
    if (!problem.empty()) throw std::runtime_error(problem);
}

static std::string gl_string(GLenum name) {
    const GLubyte *s = glGetString(name);
    return s ? reinterpret_cast<const char *>(s) : "(none)";
}

std::string gl_renderer() {
    return gl_string(GL_RENDERER);
}
std::string gl_version() {
    return gl_string(GL_VERSION);
}

} // namespace gt

extern "C" unsigned gt_target_framebuffer(void) {
    return gt::target_framebuffer();
}
