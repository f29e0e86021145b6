#include "render/scene_descriptors.hpp"

#include <deque>
#include <stdexcept>

#include "render/environment_resources.hpp"
#include "shared/gpu_types.h"
#include "vk/check.hpp"
#include "vk/context.hpp"
#include "vk/descriptors.hpp"

namespace shadelab {

std::vector<SceneBinding> sceneBindings(const TextureCapacity& capacity) {
    // The deferred path's compute pass shades with the fragment stage's resources.
    constexpr VkShaderStageFlags shading =
        VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT;
    constexpr VkShaderStageFlags both = VK_SHADER_STAGE_VERTEX_BIT | shading;
    return {
        {SL_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, both, false,
         "the vertex stage needs the view-projection matrix, the fragment stage the camera"},
        {SL_BINDING_LIGHTS, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, both, false,
         "every pixel reads every light: uniform loads (SL_MAX_LIGHTS lights need the 32 KiB "
         "uniform range the device check asks for); the light markers' vertex stage reads "
         "them too"},
        {SL_BINDING_MATERIALS, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, shading, true,
         "all materials in one buffer, indexed per pixel by the deferred pass"},
        {SL_BINDING_DRAW_MATERIAL, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1,
         VK_SHADER_STAGE_FRAGMENT_BIT, true,
         "the draw's material in the same buffer, at a dynamic offset set where the material "
         "changes between draws: uniform loads, which CPU devices vectorise and storage loads "
         "they run lane by lane"},
        {SL_BINDING_TEXTURES, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, capacity.textures, shading,
         true, "every (image, sampler) pair of the scene, indexed through the material"},
        // Image-based lighting (EnvironmentResources): images that never change, only their
        // contents, when the environment or a term choice does; written once per frame slot.
        {SL_BINDING_ENVIRONMENT, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, shading, false,
         "the environment's radiance, for the skybox (and mirror-like lobes)"},
        {SL_BINDING_IRRADIANCE, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, shading, false,
         "the diffuse lobes' environment light"},
        {SL_BINDING_PREFILTERED, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, SL_NDF_COUNT, shading,
         false, "the specular lobes' environment light, one mip chain per NDF"},
        {SL_BINDING_ALBEDO_LUT, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, shading, false,
         "the split-sum directional-albedo tables, one layer per model and term choice"},
    };
}

vk::Unique<VkDescriptorSetLayout> createSceneSetLayout(const vk::Context& context,
                                                       const std::vector<SceneBinding>& bindings) {
    std::vector<VkDescriptorSetLayoutBinding> layoutBindings;
    for (const SceneBinding& b : bindings) {
        layoutBindings.push_back({b.binding, b.type, b.count, b.stages, nullptr});
    }
    return vk::createSetLayout(context, layoutBindings, "scene set layout");
}

void addPoolSizes(const std::vector<SceneBinding>& bindings, std::uint32_t setCount,
                  std::vector<VkDescriptorPoolSize>& sizes) {
    for (const SceneBinding& b : bindings) {
        sizes.push_back({b.type, b.count * setCount});
    }
}

void writeSceneSet(VkDevice device, VkDescriptorSet set, const std::vector<SceneBinding>& bindings,
                   const SceneSetResources& resources, SceneSetWrite which) {
    // Stable storage for the infos the writes point at (a deque never moves its elements).
    std::deque<VkDescriptorBufferInfo> bufferInfos;
    std::vector<std::vector<VkDescriptorImageInfo>> imageInfos;
    imageInfos.reserve(bindings.size());
    std::vector<VkWriteDescriptorSet> writes;
    for (const SceneBinding& b : bindings) {
        if (which == SceneSetWrite::PerSceneOnly && !b.perScene) {
            continue;
        }
        VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        write.dstSet = set;
        write.dstBinding = b.binding;
        write.descriptorCount = b.count;
        write.descriptorType = b.type;
        switch (b.binding) {
            case SL_BINDING_FRAME:
                write.pBufferInfo = &bufferInfos.emplace_back(
                    VkDescriptorBufferInfo{resources.frameUniforms, 0, VK_WHOLE_SIZE});
                break;
            case SL_BINDING_LIGHTS:
                write.pBufferInfo = &bufferInfos.emplace_back(
                    VkDescriptorBufferInfo{resources.lights, 0, VK_WHOLE_SIZE});
                break;
            case SL_BINDING_MATERIALS:
                write.pBufferInfo = &bufferInfos.emplace_back(
                    VkDescriptorBufferInfo{resources.materials, 0, VK_WHOLE_SIZE});
                break;
            case SL_BINDING_DRAW_MATERIAL:
                write.pBufferInfo = &bufferInfos.emplace_back(
                    VkDescriptorBufferInfo{resources.materials, 0, SL_MATERIAL_STRIDE});
                break;
            case SL_BINDING_TEXTURES: {
                auto& infos = imageInfos.emplace_back(b.count);
                const GpuTextures& textures = *resources.textures;
                for (std::uint32_t i = 0; i < b.count; ++i) {
                    const GpuTextureRef& element =
                        textures.elements[i < textures.elements.size() ? i : 0];
                    infos[i] = {textures.samplers[element.sampler],
                                textures.images[element.image].view,
                                VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
                }
                write.pImageInfo = infos.data();
                break;
            }
            case SL_BINDING_ENVIRONMENT:
                imageInfos.push_back({resources.environment->environmentImage()});
                write.pImageInfo = imageInfos.back().data();
                break;
            case SL_BINDING_IRRADIANCE:
                imageInfos.push_back({resources.environment->irradianceImage()});
                write.pImageInfo = imageInfos.back().data();
                break;
            case SL_BINDING_PREFILTERED: {
                auto& infos = imageInfos.emplace_back(b.count);
                for (std::uint32_t ndf = 0; ndf < b.count; ++ndf) {
                    infos[ndf] = resources.environment->prefilteredImage(ndf);
                }
                write.pImageInfo = infos.data();
                break;
            }
            case SL_BINDING_ALBEDO_LUT:
                imageInfos.push_back({resources.environment->albedoTableImage()});
                write.pImageInfo = imageInfos.back().data();
                break;
            default:
                throw std::logic_error("scene binding without a write");
        }
        writes.push_back(write);
    }
    vkUpdateDescriptorSets(device, std::uint32_t(writes.size()), writes.data(), 0, nullptr);
}

vk::Unique<VkDescriptorSetLayout> createMaterialSetLayout(const vk::Context& context) {
    const VkDescriptorSetLayoutBinding binding{
        SL_BINDING_MATERIAL_TEXTURES, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, SL_SLOT_COUNT,
        VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    return vk::createSetLayout(context, {&binding, 1}, "material set layout");
}

MaterialSets createMaterialSets(const vk::Context& context, VkDescriptorSetLayout layout,
                                const GpuScene& scene) {
    const VkDevice device = context.device();
    const auto count = std::uint32_t(scene.materialTextures.size());
    MaterialSets result;
    const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                    count * SL_SLOT_COUNT};
    result.pool = vk::createDescriptorPool(context, count, {&size, 1}, "material descriptor pool");

    const std::vector<VkDescriptorSetLayout> layouts(count, layout);
    result.sets.resize(count);
    VkDescriptorSetAllocateInfo allocateInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    allocateInfo.descriptorPool = result.pool;
    allocateInfo.descriptorSetCount = count;
    allocateInfo.pSetLayouts = layouts.data();
    VK_CHECK(vkAllocateDescriptorSets(device, &allocateInfo, result.sets.data()));

    const GpuTextures& textures = scene.textures;
    std::vector<VkDescriptorImageInfo> infos(std::size_t(count) * SL_SLOT_COUNT);
    std::vector<VkWriteDescriptorSet> writes(count, {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET});
    for (std::uint32_t m = 0; m < count; ++m) {
        for (std::uint32_t slot = 0; slot < SL_SLOT_COUNT; ++slot) {
            const std::uint32_t index = scene.materialTextures[m][slot];
            const GpuTextureRef& element =
                textures.elements[index < textures.elements.size() ? index : 0];
            infos[m * SL_SLOT_COUNT + slot] = {textures.samplers[element.sampler],
                                               textures.images[element.image].view,
                                               VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        }
        writes[m].dstSet = result.sets[m];
        writes[m].dstBinding = SL_BINDING_MATERIAL_TEXTURES;
        writes[m].descriptorCount = SL_SLOT_COUNT;
        writes[m].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        writes[m].pImageInfo = &infos[m * SL_SLOT_COUNT];
    }
    vkUpdateDescriptorSets(device, count, writes.data(), 0, nullptr);
    return result;
}

}  // namespace shadelab
