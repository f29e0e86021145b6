#pragma once

#include <volk.h>

#include <cstdint>
#include <span>
#include <string>

#include "vk/handles.hpp"

namespace shadelab::vk {

class Context;

// Creation of descriptor set layouts, pipeline layouts and descriptor pools, each named for
// the validation layer's messages and owned by a Unique.
Unique<VkDescriptorSetLayout> createSetLayout(
    const Context& context, std::span<const VkDescriptorSetLayoutBinding> bindings,
    const std::string& name);

// `constants`: the one push-constant range of every layout shadelab uses.
Unique<VkPipelineLayout> createPipelineLayout(const Context& context,
                                              std::span<const VkDescriptorSetLayout> sets,
                                              const VkPushConstantRange& constants,
                                              const std::string& name);

Unique<VkDescriptorPool> createDescriptorPool(const Context& context, std::uint32_t maxSets,
                                              std::span<const VkDescriptorPoolSize> sizes,
                                              const std::string& name,
                                              VkDescriptorPoolCreateFlags flags = 0);

// One set of `layout` from `pool`, freed with the pool.
VkDescriptorSet allocateSet(const Context& context, VkDescriptorPool pool,
                            VkDescriptorSetLayout layout, const std::string& name);

// A write of one descriptor of `set` at `binding`, for vkUpdateDescriptorSets; `info` must
// outlive that call.
VkWriteDescriptorSet imageWrite(VkDescriptorSet set, std::uint32_t binding, VkDescriptorType type,
                                const VkDescriptorImageInfo& info);
VkWriteDescriptorSet bufferWrite(VkDescriptorSet set, std::uint32_t binding, VkDescriptorType type,
                                 const VkDescriptorBufferInfo& info);

}  // namespace shadelab::vk
