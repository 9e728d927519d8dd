// What a mipmap chain costs in memory (mipmap.hpp; the slide "Mipmapping: Memory
// requirements": a third more for a square 2D chain).
#include "mipmap.hpp"

#include <algorithm>
#include <stdexcept>

namespace gt::ref {

// ---- public: memory -------------------------------------------------------------------------

double MipMemory::overhead() const {
    return static_cast<double>(total_texels) / static_cast<double>(base_texels) - 1.0;
}

int mip_level_count(int width, int height, int depth) {
    int largest = std::max({width, height, depth}), count = 1;
    while (largest > 1) {
        largest /= 2;
        ++count;
    }
    return count;
}

MipMemory mip_memory(int width, int height, int depth, MipChain chain) {
    if (width <= 0 || height <= 0 || depth <= 0)
        throw std::invalid_argument("mip_memory: sizes must be positive");
    MipMemory m;
    m.base_texels = static_cast<size_t>(width) * height * depth;
    glm::ivec3 size{width, height, depth};
    if (chain == MipChain::glu_power_of_two) size = glu_power_of_two_size(width, height, depth);
    for (;;) {
        m.total_texels += static_cast<size_t>(size.x) * size.y * size.z;
        if (size == glm::ivec3(1)) break;
        size = glm::max(size / 2, glm::ivec3(1));
    }
    return m;
}

} // namespace gt::ref
