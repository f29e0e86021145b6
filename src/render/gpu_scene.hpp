#pragma once

#include <vector>

#include "scene/scene.hpp"
#include "vk/memory.hpp"

namespace shadelab {

namespace vk {
class Context;
}

// A scene's geometry and materials in device-local memory.
struct GpuScene {
    vk::Buffer vertices;
    vk::Buffer indices;
    vk::Buffer materials;  // GpuMaterial[], all materials in one storage buffer
    std::vector<DrawRange> draws;
    std::vector<Bounds> drawBounds;  // of each draw's vertices, for front-to-back ordering
    std::uint32_t materialCount = 0;
};

// Copies the scene through one staging buffer into device-local buffers and waits for it.
GpuScene uploadScene(const vk::Context& context, const Scene& scene);

}  // namespace shadelab
