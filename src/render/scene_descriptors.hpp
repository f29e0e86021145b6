#pragma once

#include <volk.h>

#include <cstdint>
#include <vector>

#include "render/gpu_scene.hpp"
#include "render/gpu_textures.hpp"
#include "vk/handles.hpp"

namespace shadelab {

namespace vk {
class Context;
}
class EnvironmentResources;

// Descriptor set 0 of the scene pass, declared in one table (sceneBindings): the set layout,
// the pool sizes and every write of the set come from it, so a binding is added in one place.
struct SceneBinding {
    std::uint32_t binding = 0;  // SL_BINDING_*
    VkDescriptorType type = VK_DESCRIPTOR_TYPE_MAX_ENUM;
    std::uint32_t count = 1;  // array size
    VkShaderStageFlags stages = 0;
    // Per-scene bindings are rewritten when a scene is loaded; the others (per frame slot)
    // are written once when the set is allocated.
    bool perScene = false;
    const char* why = "";
};

std::vector<SceneBinding> sceneBindings(const TextureCapacity& capacity);

vk::Unique<VkDescriptorSetLayout> createSceneSetLayout(const vk::Context& context,
                                                       const std::vector<SceneBinding>& bindings);

// Adds what `setCount` sets of this layout need to `sizes`.
void addPoolSizes(const std::vector<SceneBinding>& bindings, std::uint32_t setCount,
                  std::vector<VkDescriptorPoolSize>& sizes);

// What the set's descriptors point at.
struct SceneSetResources {
    VkBuffer frameUniforms = VK_NULL_HANDLE;  // this frame slot's
    VkBuffer lights = VK_NULL_HANDLE;         // this frame slot's
    VkBuffer materials = VK_NULL_HANDLE;      // the scene's
    const GpuTextures* textures = nullptr;    // the scene's; array elements past its own
                                              // repeat the first one
    // The renderer's image-based lighting.
    const EnvironmentResources* environment = nullptr;
};

enum class SceneSetWrite { All, PerSceneOnly };

// One vkUpdateDescriptorSets call for the bindings `which` selects. Never called per frame.
void writeSceneSet(VkDevice device, VkDescriptorSet set, const std::vector<SceneBinding>& bindings,
                   const SceneSetResources& resources, SceneSetWrite which);

// Set 1 of the scene pass on devices without dynamic indexing of sampler arrays: one set per
// material with its SL_SLOT_COUNT slot textures (absent maps get the scene's first texture,
// which nothing samples), bound per draw. Allocated and written once per scene load.
vk::Unique<VkDescriptorSetLayout> createMaterialSetLayout(const vk::Context& context);

struct MaterialSets {
    vk::Unique<VkDescriptorPool> pool;
    std::vector<VkDescriptorSet> sets;  // per material
};

MaterialSets createMaterialSets(const vk::Context& context, VkDescriptorSetLayout layout,
                                const GpuScene& scene);

}  // namespace shadelab
