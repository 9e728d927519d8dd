#include "backend.hpp"

#include <GL/gl.h>

namespace gt {

Image read_framebuffer(int width, int height) {
    Image image(width, height);
    glFinish();
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
    return image;
}

Image HeadlessContext::read_pixels() const {
    return read_framebuffer(width_, height_);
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
