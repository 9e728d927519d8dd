// OSMesa: gallium OSMesa, llvmpipe unless GALLIUM_DRIVER=softpipe. The demo draws into an
// OffscreenFramebuffer as under EGL, not into OSMesa's own buffer: that one is a window-system
// framebuffer, which Mesa rasterizes upside down (see OffscreenFramebuffer), so renders would
// differ from EGL's at texel edges and mip-level boundaries.
#include "backend.hpp"

#include <GL/osmesa.h>

#include <stdexcept>

namespace gt {
namespace {

class OsmesaContext final : public HeadlessContext {
  public:
    OsmesaContext(bool needs_depth, const std::string &driver) {
        // No depth here: the framebuffer object has its own.
        context_ = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
        if (!context_) throw std::runtime_error("OSMesa: OSMesaCreateContextExt failed");
        // OSMesa makes nothing current without a buffer; one pixel, since nothing draws to it.
        if (!OSMesaMakeCurrent(context_, placeholder_, GL_UNSIGNED_BYTE, 1, 1)) {
            OSMesaDestroyContext(context_);
            throw std::runtime_error("OSMesa: OSMesaMakeCurrent failed");
        }
        try {
            check_renderer(driver, "OSMesa");
        } catch (...) {
            OSMesaDestroyContext(context_);
            throw;
        }
        framebuffer_.emplace(needs_depth);
    }

    ~OsmesaContext() override {
        framebuffer_.reset(); // its GL objects go while the context is current
        OSMesaDestroyContext(context_);
    }

    const char *backend_name() const override { return "osmesa"; }

  private:
    OSMesaContext context_ = nullptr;
    unsigned char placeholder_[4] = {};
};

} // namespace

std::unique_ptr<HeadlessContext> make_osmesa_context(bool needs_depth) {
    return std::make_unique<OsmesaContext>(needs_depth, check_gallium_driver());
}

} // namespace gt
