#include "render/frame_loop.hpp"

#include <string>

#include "vk/check.hpp"
#include "vk/context.hpp"

namespace shadelab {

FrameLoop::FrameLoop(const vk::Context& context) : context_(context) {
    const VkDevice device = context.device();
    for (std::uint32_t i = 0; i < kFramesInFlight; ++i) {
        Slot& slot = slots_[i];
        const std::string suffix = " (frame " + std::to_string(i) + ")";
        VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        poolInfo.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
        poolInfo.queueFamilyIndex = context.queueFamily();
        VkCommandPool pool = VK_NULL_HANDLE;
        VK_CHECK(vkCreateCommandPool(device, &poolInfo, nullptr, &pool));
        slot.pool = {device, pool};
        context.setName(pool, "command pool" + suffix);

        VkCommandBufferAllocateInfo allocateInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        allocateInfo.commandPool = pool;
        allocateInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        allocateInfo.commandBufferCount = 1;
        VK_CHECK(vkAllocateCommandBuffers(device, &allocateInfo, &slot.commands));
        context.setName(slot.commands, "frame commands" + suffix);

        // Created signalled, so the first wait on each slot returns at once.
        VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        fenceInfo.flags = VK_FENCE_CREATE_SIGNALED_BIT;
        VkFence fence = VK_NULL_HANDLE;
        VK_CHECK(vkCreateFence(device, &fenceInfo, nullptr, &fence));
        slot.fence = {device, fence};
        context.setName(fence, "frame fence" + suffix);

        VkSemaphoreCreateInfo semaphoreInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        VkSemaphore semaphore = VK_NULL_HANDLE;
        VK_CHECK(vkCreateSemaphore(device, &semaphoreInfo, nullptr, &semaphore));
        slot.acquired = {device, semaphore};
        context.setName(semaphore, "image acquired" + suffix);
    }
}

FrameLoop::~FrameLoop() {
    // Fences, semaphores and command buffers must not be destroyed while in use.
    vkDeviceWaitIdle(context_.device());
}

FrameLoop::Frame FrameLoop::begin() {
    Slot& slot = slots_[next_];
    const VkFence fence = slot.fence;
    VK_CHECK(vkWaitForFences(context_.device(), 1, &fence, VK_TRUE, vk::kGpuWaitTimeoutNs));
    // The fence is reset only in submit(): a cancelled frame leaves it signalled, so the
    // next wait on this slot cannot block forever.
    VK_CHECK(vkResetCommandPool(context_.device(), slot.pool, 0));
    VkCommandBufferBeginInfo beginInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    beginInfo.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(slot.commands, &beginInfo));
    return {slot.commands, next_, slot.acquired};
}

void FrameLoop::submit(const Frame& frame, Wait wait, VkSemaphore signal) {
    Slot& slot = slots_[frame.slot];
    VK_CHECK(vkEndCommandBuffer(frame.commands));
    const VkFence fence = slot.fence;
    VK_CHECK(vkResetFences(context_.device(), 1, &fence));

    VkSemaphoreSubmitInfo waitInfo{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    waitInfo.semaphore = wait.semaphore;
    waitInfo.stageMask = wait.stages;
    VkSemaphoreSubmitInfo signalInfo{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    signalInfo.semaphore = signal;
    signalInfo.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;  // signal after everything
    VkCommandBufferSubmitInfo commandInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    commandInfo.commandBuffer = frame.commands;
    VkSubmitInfo2 submitInfo{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submitInfo.waitSemaphoreInfoCount = wait.semaphore ? 1 : 0;
    submitInfo.pWaitSemaphoreInfos = &waitInfo;
    submitInfo.signalSemaphoreInfoCount = signal ? 1 : 0;
    submitInfo.pSignalSemaphoreInfos = &signalInfo;
    submitInfo.commandBufferInfoCount = 1;
    submitInfo.pCommandBufferInfos = &commandInfo;
    VK_CHECK(vkQueueSubmit2(context_.queue(), 1, &submitInfo, fence));
    ++submitted_;
    next_ = (next_ + 1) % kFramesInFlight;
}

void FrameLoop::cancel(const Frame& frame) {
    VK_CHECK(vkEndCommandBuffer(frame.commands));
}

void FrameLoop::waitAll() {
    std::array<VkFence, kFramesInFlight> fences{};
    for (std::uint32_t i = 0; i < kFramesInFlight; ++i) {
        fences[i] = slots_[i].fence;
    }
    VK_CHECK(vkWaitForFences(context_.device(), kFramesInFlight, fences.data(), VK_TRUE,
                             vk::kGpuWaitTimeoutNs));
}

}  // namespace shadelab
