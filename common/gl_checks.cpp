#define GL_GLEXT_PROTOTYPES // before any header includes GL/gl.h
#include "gl_checks.hpp"

#include <GL/gl.h>
#include <GL/glext.h>

#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace gt {

static std::string gl_string(GLenum name) {
    const GLubyte *s = glGetString(name);
    return s ? reinterpret_cast<const char *>(s) : "";
}

static bool has_extension(const std::string &name) {
    std::istringstream all(gl_string(GL_EXTENSIONS)); // compatibility contexts keep the string
    for (std::string e; all >> e;)
        if (e == name) return true;
    return false;
}

void check_requirements(const gt_demo &demo) {
    const std::string version = gl_string(GL_VERSION);
    if (demo.gl_version) {
        int need_major = 0, need_minor = 0, major = 0, minor = 0;
        if (sscanf(demo.gl_version, "%d.%d", &need_major, &need_minor) != 2)
            throw std::logic_error(std::string("demo declaration of ") + demo.name +
                                   ": gl_version '" + demo.gl_version + "' is not MAJOR.MINOR");
        sscanf(version.c_str(), "%d.%d", &major, &minor);
        if (major < need_major || (major == need_major && minor < need_minor))
            throw std::runtime_error("needs OpenGL " + std::string(demo.gl_version) +
                                     "; this context has " + version +
                                     " (is MESA_GL_VERSION_OVERRIDE set?)");
    }
    if (demo.gl_extensions) {
        std::istringstream wanted(demo.gl_extensions);
        for (std::string e; wanted >> e;)
            if (!has_extension(e))
                throw std::runtime_error("needs " + e + ", which this context (" + version + ", " +
                                         gl_string(GL_RENDERER) + ") lacks");
    }
}

void GlErrorLog::on_message(unsigned, unsigned type, unsigned, unsigned, int length,
                            const char *message, const void *self) {
    if (type != GL_DEBUG_TYPE_ERROR) return; // performance notes and the like are not errors
    auto *log = static_cast<GlErrorLog *>(const_cast<void *>(self));
    log->messages_.emplace_back(message, length < 0 ? std::string(message).size() : length);
}

GlErrorLog::GlErrorLog() {
    while (glGetError() != GL_NO_ERROR) {
    }
    debug_output_ = has_extension("GL_KHR_debug");
    if (!debug_output_) return;
    // Synchronous, so the message arrives inside the call that raised it.
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(reinterpret_cast<GLDEBUGPROC>(&GlErrorLog::on_message), this);
}

GlErrorLog::~GlErrorLog() {
    if (debug_output_) glDebugMessageCallback(nullptr, nullptr);
}

std::string GlErrorLog::take(const char *where) {
    std::string out;
    for (const auto &m : messages_)
        out += (out.empty() ? "" : "; ") + m;
    messages_.clear();
    bool any_code = false;
    for (GLenum e; (e = glGetError()) != GL_NO_ERROR;) {
        if (!out.empty()) continue; // the debug message already named it
        char hex[16];
        snprintf(hex, sizeof hex, "0x%04x", e);
        out += std::string(any_code ? ", " : "") + "GL error " + hex;
        any_code = true;
    }
    return out.empty() ? out : std::string("GL error in ") + where + ": " + out;
}

} // namespace gt
