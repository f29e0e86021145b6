#include "vk/barriers.hpp"

#include <cstdint>
#include <vector>

namespace shadelab::vk {

void barrier(VkCommandBuffer commands, std::initializer_list<ImageBarrier> images,
             std::initializer_list<BufferBarrier> buffers) {
    std::vector<VkImageMemoryBarrier2> imageBarriers;
    imageBarriers.reserve(images.size());
    for (const auto& image : images) {
        VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
        b.srcStageMask = image.srcStage;
        b.srcAccessMask = image.srcAccess;
        b.dstStageMask = image.dstStage;
        b.dstAccessMask = image.dstAccess;
        b.oldLayout = image.oldLayout;
        b.newLayout = image.newLayout;
        b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        b.image = image.image;
        b.subresourceRange = {image.aspect, 0, 1, 0, 1};
        imageBarriers.push_back(b);
    }
    std::vector<VkBufferMemoryBarrier2> bufferBarriers;
    bufferBarriers.reserve(buffers.size());
    for (const auto& buffer : buffers) {
        VkBufferMemoryBarrier2 b{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
        b.srcStageMask = buffer.srcStage;
        b.srcAccessMask = buffer.srcAccess;
        b.dstStageMask = buffer.dstStage;
        b.dstAccessMask = buffer.dstAccess;
        b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        b.buffer = buffer.buffer;
        b.offset = 0;
        b.size = VK_WHOLE_SIZE;
        bufferBarriers.push_back(b);
    }
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.imageMemoryBarrierCount = static_cast<std::uint32_t>(imageBarriers.size());
    dependency.pImageMemoryBarriers = imageBarriers.data();
    dependency.bufferMemoryBarrierCount = static_cast<std::uint32_t>(bufferBarriers.size());
    dependency.pBufferMemoryBarriers = bufferBarriers.data();
    vkCmdPipelineBarrier2(commands, &dependency);
}

}  // namespace shadelab::vk
