#pragma once

#include <volk.h>

#include <cstddef>
#include <initializer_list>

namespace shadelab::vk {

// One image layout transition / memory dependency (synchronization2). Callers spell out the
// stages and accesses on both sides, and say in a comment why the dependency exists.
struct ImageBarrier {
    VkImage image = VK_NULL_HANDLE;
    VkImageLayout oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImageLayout newLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkPipelineStageFlags2 srcStage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 srcAccess = VK_ACCESS_2_NONE;
    VkPipelineStageFlags2 dstStage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 dstAccess = VK_ACCESS_2_NONE;
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
};

struct BufferBarrier {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkPipelineStageFlags2 srcStage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 srcAccess = VK_ACCESS_2_NONE;
    VkPipelineStageFlags2 dstStage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 dstAccess = VK_ACCESS_2_NONE;
};

inline constexpr std::size_t kMaxBarriers = 6;  // of each kind per call

void barrier(VkCommandBuffer commands, std::initializer_list<ImageBarrier> images,
             std::initializer_list<BufferBarrier> buffers = {});

}  // namespace shadelab::vk
