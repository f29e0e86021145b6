#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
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
    vk::Buffer materials;  // GpuMaterial[], all materials in one storage and uniform buffer
    // Each triangle's material index (uint[]): the deferred path finds a pixel's material
    // through the triangle its visibility pass stored.
    vk::Buffer triangleMaterials;
    std::vector<DrawRange> draws;
    std::vector<Bounds> drawBounds;  // of each draw's vertices, for front-to-back ordering
    std::uint32_t materialCount = 0;
    std::uint64_t triangleCount = 0;
    // What the draw loop needs of each material: the pipeline (blended or not) and culling.
    struct DrawState {
        AlphaMode alphaMode = AlphaMode::Opaque;
        bool doubleSided = true;
        std::uint32_t textureSlots = 0;  // bit s: slot s has a map (SL_SPEC_TEXTURE_SLOTS)
    };
    std::vector<DrawState> materialStates;
    // Each material's texture-array element per slot (SL_NO_TEXTURE: absent), for the
    // per-material sets of devices without dynamic indexing (scene_descriptors.hpp).
    std::vector<std::array<std::uint32_t, SL_SLOT_COUNT>> materialTextures;
    GpuTextures textures;
};

// The GPU form of a material: factors, and each texture slot's array element (`textures`:
// GpuTextures::textures), channel and UV transform.
gpu::GpuMaterial toGpu(const Material& material, const std::vector<std::uint32_t>& textures);

// Throws UserError, naming the scene, if `materialCount` materials do not fit where the
// renderer binds them: all in one storage buffer of at most `maxStorageBufferRange` bytes, and
// each as a uniform block at a 32-bit dynamic offset into it.
void checkMaterialCount(const std::string& sceneName, std::size_t materialCount,
                        std::uint64_t maxStorageBufferRange);

// Copies the scene's geometry and materials through one staging buffer into device-local
// buffers, its textures through another (see uploadTextures), and waits for it.
GpuScene uploadScene(const vk::Context& context, const Scene& scene,
                     const TextureCapacity& capacity);

}  // namespace shadelab
