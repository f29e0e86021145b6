#pragma once

#include <vector>

#include "shared/gpu_types.h"

#include "render/gpu_textures.hpp"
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
    // What the draw loop needs of each material: the pipeline (blended or not) and culling.
    struct DrawState {
        AlphaMode alphaMode = AlphaMode::Opaque;
        bool doubleSided = true;
    };
    std::vector<DrawState> materialStates;
    GpuTextures textures;
};

// The GPU form of a material: factors, and each texture slot's array element (`textures`:
// GpuTextures::textures), channel and UV transform.
gpu::GpuMaterial toGpu(const Material& material, const std::vector<std::uint32_t>& textures);

// Copies the scene's geometry and materials through one staging buffer into device-local
// buffers, its textures through another (see uploadTextures), and waits for it.
GpuScene uploadScene(const vk::Context& context, const Scene& scene,
                     const TextureCapacity& capacity);

}  // namespace shadelab
