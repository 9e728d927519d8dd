// What the harness checks about the GL context a demo runs in: the version and extensions the
// demo declares, and every GL error its calls raise (named by the call, through KHR_debug).
#pragma once

#include "gt_demo.h"

#include <string>
#include <vector>

namespace gt {

// Throws std::runtime_error naming what is missing: "needs OpenGL 2.0; this context has 1.1
// (Mesa ...)" or "needs GL_ARB_multitexture, which this context lacks".
void check_requirements(const gt_demo &demo);

// Collects GL errors while it lives: Mesa's KHR_debug messages name the call ("GL_INVALID_ENUM
// in glTexParameter(param=0x1234)"); glGetError backs them up. One per context at a time.
class GlErrorLog {
  public:
    GlErrorLog();
    ~GlErrorLog();
    GlErrorLog(const GlErrorLog &) = delete;
    GlErrorLog &operator=(const GlErrorLog &) = delete;
    // The errors since the last call, "" if none; `where` names the demo's function.
    std::string take(const char *where);

  private:
    std::vector<std::string> messages_;
    bool debug_output_ = false;
    static void on_message(unsigned source, unsigned type, unsigned id, unsigned severity,
                           int length, const char *message, const void *self);
};

} // namespace gt
