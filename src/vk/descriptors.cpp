#include "vk/descriptors.hpp"

#include "vk/check.hpp"
#include "vk/context.hpp"

namespace shadelab::vk {

namespace {

// Takes ownership of a handle just created and names it.
template <typename T>
Unique<T> owned(const Context& context, T handle, const std::string& name) {
    Unique<T> result(context.device(), handle);
    context.setName(handle, name);
    return result;
}

}  // namespace

Unique<VkDescriptorSetLayout> createSetLayout(
    const Context& context, std::span<const VkDescriptorSetLayoutBinding> bindings,
    const std::string& name) {
    VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    info.bindingCount = std::uint32_t(bindings.size());
    info.pBindings = bindings.data();
    VkDescriptorSetLayout layout = VK_NULL_HANDLE;
    VK_CHECK(vkCreateDescriptorSetLayout(context.device(), &info, nullptr, &layout));
    return owned(context, layout, name);
}

Unique<VkPipelineLayout> createPipelineLayout(const Context& context,
                                              std::span<const VkDescriptorSetLayout> sets,
                                              const VkPushConstantRange& constants,
                                              const std::string& name) {
    VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    info.setLayoutCount = std::uint32_t(sets.size());
    info.pSetLayouts = sets.data();
    info.pushConstantRangeCount = 1;
    info.pPushConstantRanges = &constants;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VK_CHECK(vkCreatePipelineLayout(context.device(), &info, nullptr, &layout));
    return owned(context, layout, name);
}

Unique<VkDescriptorPool> createDescriptorPool(const Context& context, std::uint32_t maxSets,
                                              std::span<const VkDescriptorPoolSize> sizes,
                                              const std::string& name,
                                              VkDescriptorPoolCreateFlags flags) {
    VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    info.flags = flags;
    info.maxSets = maxSets;
    info.poolSizeCount = std::uint32_t(sizes.size());
    info.pPoolSizes = sizes.data();
    VkDescriptorPool pool = VK_NULL_HANDLE;
    VK_CHECK(vkCreateDescriptorPool(context.device(), &info, nullptr, &pool));
    return owned(context, pool, name);
}

VkDescriptorSet allocateSet(const Context& context, VkDescriptorPool pool,
                            VkDescriptorSetLayout layout, const std::string& name) {
    VkDescriptorSetAllocateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    info.descriptorPool = pool;
    info.descriptorSetCount = 1;
    info.pSetLayouts = &layout;
    VkDescriptorSet set = VK_NULL_HANDLE;
    VK_CHECK(vkAllocateDescriptorSets(context.device(), &info, &set));
    context.setName(set, name);
    return set;
}

namespace {
VkWriteDescriptorSet oneDescriptor(VkDescriptorSet set, std::uint32_t binding,
                                   VkDescriptorType type) {
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = set;
    write.dstBinding = binding;
    write.descriptorCount = 1;
    write.descriptorType = type;
    return write;
}
}  // namespace

VkWriteDescriptorSet imageWrite(VkDescriptorSet set, std::uint32_t binding, VkDescriptorType type,
                                const VkDescriptorImageInfo& info) {
    VkWriteDescriptorSet write = oneDescriptor(set, binding, type);
    write.pImageInfo = &info;
    return write;
}

VkWriteDescriptorSet bufferWrite(VkDescriptorSet set, std::uint32_t binding, VkDescriptorType type,
                                 const VkDescriptorBufferInfo& info) {
    VkWriteDescriptorSet write = oneDescriptor(set, binding, type);
    write.pBufferInfo = &info;
    return write;
}

}  // namespace shadelab::vk
