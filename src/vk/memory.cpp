#include "vk/memory.hpp"

#include "vk/check.hpp"
#include "vk/context.hpp"

namespace shadelab::vk {

namespace {

Unique<VkDeviceMemory> allocate(const Context& context, const VkMemoryRequirements& requirements,
                                VkMemoryPropertyFlags properties, const std::string& name) {
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = requirements.size;
    info.memoryTypeIndex = context.memoryType(requirements.memoryTypeBits, properties);
    VkDeviceMemory memory = VK_NULL_HANDLE;
    const VkResult result = vkAllocateMemory(context.device(), &info, nullptr, &memory);
    if (result != VK_SUCCESS) {
        // Name what did not fit: out-of-memory is a user-facing failure of big scenes.
        const std::string call = "vkAllocateMemory of " +
                                 std::to_string((requirements.size + (1 << 20) - 1) >> 20) +
                                 " MiB for " + name;
        throwVulkanError(call.c_str(), result, __FILE__, __LINE__);
    }
    context.setName(memory, name + " memory");
    return {context.device(), memory};
}

VkMemoryPropertyFlags propertiesFor(const Context& context, std::uint32_t typeBits, MemoryUse use) {
    switch (use) {
        case MemoryUse::DeviceLocal:
            return VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
        case MemoryUse::HostUpload:
            return VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
        case MemoryUse::HostReadback: {
            // Cached memory makes CPU reads fast; fall back to plain host-visible.
            const VkMemoryPropertyFlags cached =
                VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
            try {
                context.memoryType(typeBits, cached);
                return cached;
            } catch (const std::exception&) {
                return VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
            }
        }
    }
    return 0;
}

}  // namespace

Buffer createBuffer(const Context& context, VkDeviceSize size, VkBufferUsageFlags usage,
                    MemoryUse use, const std::string& name) {
    Buffer result;
    result.size = size;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VkBuffer buffer = VK_NULL_HANDLE;
    VK_CHECK(vkCreateBuffer(context.device(), &info, nullptr, &buffer));
    result.buffer = {context.device(), buffer};
    context.setName(buffer, name);

    VkMemoryRequirements requirements{};
    vkGetBufferMemoryRequirements(context.device(), buffer, &requirements);
    result.memory = allocate(context, requirements,
                             propertiesFor(context, requirements.memoryTypeBits, use), name);
    VK_CHECK(vkBindBufferMemory(context.device(), buffer, result.memory, 0));
    if (use != MemoryUse::DeviceLocal) {
        VK_CHECK(vkMapMemory(context.device(), result.memory, 0, VK_WHOLE_SIZE, 0, &result.mapped));
    }
    return result;
}

Image createImage(const Context& context, VkExtent2D extent, VkFormat format,
                  VkImageUsageFlags usage, VkImageAspectFlags aspect, const std::string& name,
                  std::uint32_t mipLevels, std::uint32_t layers, VkSampleCountFlagBits samples) {
    Image result;
    result.format = format;
    result.extent = extent;
    result.mipLevels = mipLevels;
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {extent.width, extent.height, 1};
    info.mipLevels = mipLevels;
    info.arrayLayers = layers;
    info.samples = samples;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImage image = VK_NULL_HANDLE;
    VK_CHECK(vkCreateImage(context.device(), &info, nullptr, &image));
    result.image = {context.device(), image};
    context.setName(image, name);

    VkMemoryRequirements requirements{};
    vkGetImageMemoryRequirements(context.device(), image, &requirements);
    result.memory = allocate(context, requirements, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, name);
    VK_CHECK(vkBindImageMemory(context.device(), image, result.memory, 0));

    VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    viewInfo.image = image;
    viewInfo.viewType = layers > 1 ? VK_IMAGE_VIEW_TYPE_2D_ARRAY : VK_IMAGE_VIEW_TYPE_2D;
    viewInfo.format = format;
    viewInfo.subresourceRange = {aspect, 0, mipLevels, 0, layers};
    VkImageView view = VK_NULL_HANDLE;
    VK_CHECK(vkCreateImageView(context.device(), &viewInfo, nullptr, &view));
    result.view = {context.device(), view};
    context.setName(view, name + " view");
    return result;
}

void invalidate(const Context& context, const Buffer& buffer) {
    VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
    range.memory = buffer.memory;
    range.offset = 0;
    range.size = VK_WHOLE_SIZE;
    VK_CHECK(vkInvalidateMappedMemoryRanges(context.device(), 1, &range));
}

}  // namespace shadelab::vk
