#include "vk/commands.hpp"

#include "vk/check.hpp"
#include "vk/context.hpp"
#include "vk/handles.hpp"

namespace shadelab::vk {

void submitAndWait(const Context& context, const std::function<void(VkCommandBuffer)>& record) {
    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
    poolInfo.queueFamilyIndex = context.queueFamily();
    VkCommandPool rawPool = VK_NULL_HANDLE;
    VK_CHECK(vkCreateCommandPool(context.device(), &poolInfo, nullptr, &rawPool));
    const Unique<VkCommandPool> pool(context.device(), rawPool);

    VkCommandBufferAllocateInfo allocateInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    allocateInfo.commandPool = pool;
    allocateInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    allocateInfo.commandBufferCount = 1;
    VkCommandBuffer commands = VK_NULL_HANDLE;
    VK_CHECK(vkAllocateCommandBuffers(context.device(), &allocateInfo, &commands));

    VkCommandBufferBeginInfo beginInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    beginInfo.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(commands, &beginInfo));
    record(commands);
    VK_CHECK(vkEndCommandBuffer(commands));

    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence rawFence = VK_NULL_HANDLE;
    VK_CHECK(vkCreateFence(context.device(), &fenceInfo, nullptr, &rawFence));
    const Unique<VkFence> fence(context.device(), rawFence);

    VkCommandBufferSubmitInfo commandInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    commandInfo.commandBuffer = commands;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &commandInfo;
    VK_CHECK(vkQueueSubmit2(context.queue(), 1, &submit, fence));
    VK_CHECK(vkWaitForFences(context.device(), 1, &rawFence, VK_TRUE, kGpuWaitTimeoutNs));
}

VkRenderingAttachmentInfo colorAttachment(VkImageView view, VkAttachmentLoadOp load,
                                          VkAttachmentStoreOp store) {
    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = view;
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = load;
    color.storeOp = store;
    return color;
}

}  // namespace shadelab::vk
