#pragma once

#include <cstdint>
#include <vector>

#include "scene/scene.hpp"
#include "vk/handles.hpp"
#include "vk/memory.hpp"

namespace shadelab {

namespace vk {
class Context;
}

// How many textures (combined image samplers) the scene pass's array holds on this device.
// The array has this fixed size (the shaders get it as a specialization constant) and every
// element is written, so indexing it with the per-draw index needs only the core
// shaderSampledImageArrayDynamicIndexing feature, not descriptor indexing. Devices without
// that feature (lavapipe of Mesa 22) get shaders built with SL_CONSTANT_TEXTURE_INDICES,
// which read each material's textures from its own set (one element per slot, bound per
// draw); their array in set 0 has one element, which nothing reads.
struct TextureCapacity {
    std::uint32_t textures = 1;       // elements of the array in set 0
    std::uint32_t sceneTextures = 1;  // distinct (image, sampler) pairs a scene may have
    bool dynamicIndexing = false;
};
TextureCapacity textureCapacity(const vk::Context& context);

// One element of the texture array: an image with a sampler.
struct GpuTextureRef {
    std::uint32_t image = 0;    // index into GpuTextures::images
    std::uint32_t sampler = 0;  // index into GpuTextures::samplers
};

// A scene's textures on the GPU: one sampled image with its full mip chain per distinct
// (image, colour space) pair, one sampler per distinct SamplerSettings, one array element per
// distinct pair of both. Never empty: a scene without textures gets one 1x1 placeholder, so
// that every array element can be written (nothing samples it).
// Where uploadTextures spent its time (wall clock, milliseconds).
struct TextureUploadTimings {
    double cpuMipMs = 0.0;   // CPU box filtering, for formats the device cannot blit
    double stagingMs = 0.0;  // staging buffer, images and samplers created, texels copied in
    double copyMs = 0.0;     // the buffer-to-image copies, submitted and waited for
    double gpuMipMs = 0.0;   // the mip-chain blits (and final layout changes), likewise
    bool gpuMips = false;    // whether any chain was blitted
};

struct GpuTextures {
    TextureUploadTimings timings;
    std::vector<vk::Image> images;
    std::vector<vk::Unique<VkSampler>> samplers;
    std::vector<GpuTextureRef> elements;  // the texture array's used elements
    std::vector<std::uint32_t> textures;  // per Scene::textures entry: its array element
};

// The Vulkan format a texture is sampled as: R8G8B8A8_SRGB / _UNORM for 8-bit images,
// R16G16B16A16_UNORM for 16-bit ones (sRGB-encoded 16-bit images are decoded to linear on the
// CPU: there is no 16-bit sRGB format).
VkFormat textureFormat(const TextureImage& image, bool srgb);

// The number of levels of a full mip chain of a width x height image.
std::uint32_t mipLevelCount(std::uint32_t width, std::uint32_t height);

// Uploads every texture through one staging buffer and generates the mip chains (by linear
// blits on the GPU where the format supports them, else on the CPU); waits for it. Throws
// UserError if the scene needs more array elements than `capacity`.
GpuTextures uploadTextures(const vk::Context& context, const Scene& scene,
                           const TextureCapacity& capacity);

}  // namespace shadelab
