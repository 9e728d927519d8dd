// OSMesa: Mesa renders into a buffer we own. Gallium OSMesa, llvmpipe unless
// GALLIUM_DRIVER=softpipe. It copies into the buffer only on glFinish/glFlush; we read back with
// glReadPixels like the EGL path, so both return the same bytes the same way.
#include "backend.hpp"

#include <GL/osmesa.h>

#include <stdexcept>
#include <vector>

namespace gt {
namespace {

class OsmesaContext final : public HeadlessContext {
  public:
    explicit OsmesaContext(bool needs_depth) {
        context_ = OSMesaCreateContextExt(OSMESA_RGBA, needs_depth ? 24 : 0, 0, 0, nullptr);
        if (!context_) throw std::runtime_error("OSMesa: OSMesaCreateContextExt failed");
    }
    ~OsmesaContext() override { OSMesaDestroyContext(context_); }

    void resize(int width, int height) override {
        if (width == width_ && height == height_) return;
        buffer_.assign(static_cast<size_t>(width) * height * 4, 0);
        if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height))
            throw std::runtime_error("OSMesa: OSMesaMakeCurrent failed for " +
                                     std::to_string(width) + "x" + std::to_string(height));
        width_ = width;
        height_ = height;
    }

    const char *backend_name() const override { return "osmesa"; }

  private:
    OSMesaContext context_ = nullptr;
    std::vector<unsigned char> buffer_;
};

} // namespace

std::unique_ptr<HeadlessContext> make_osmesa_context(bool needs_depth) {
    return std::make_unique<OsmesaContext>(needs_depth);
}

} // namespace gt
