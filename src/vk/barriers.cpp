#include "vk/barriers.hpp"

#include <array>
#include <cstdint>
#include <stdexcept>

namespace shadelab::vk {

void barrier(VkCommandBuffer commands, std::initializer_list<ImageBarrier> images,
             std::initializer_list<BufferBarrier> buffers) {
    // Fixed-size arrays: recording a frame must not allocate.
    if (images.size() > kMaxBarriers || buffers.size() > kMaxBarriers) {
        throw std::invalid_argument("too many barriers in one vk::barrier call");
    }
    std::array<VkImageMemoryBarrier2, kMaxBarriers> imageBarriers{};
    std::uint32_t imageCount = 0;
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
        imageBarriers[imageCount++] = b;
    }
    std::array<VkBufferMemoryBarrier2, kMaxBarriers> bufferBarriers{};
    std::uint32_t bufferCount = 0;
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
        bufferBarriers[bufferCount++] = b;
    }
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.imageMemoryBarrierCount = imageCount;
    dependency.pImageMemoryBarriers = imageBarriers.data();
    dependency.bufferMemoryBarrierCount = bufferCount;
    dependency.pBufferMemoryBarriers = bufferBarriers.data();
    vkCmdPipelineBarrier2(commands, &dependency);
}

}  // namespace shadelab::vk
