#pragma once

#include <array>

#include "render/renderer.hpp"
#include "vk/handles.hpp"

namespace shadelab {

namespace vk {
class Context;
}

// The per-frame synchronisation of kFramesInFlight frames: a command buffer, a fence and a
// swapchain-acquire semaphore for each. Render-finished semaphores belong to the swapchain
// (one per image), because a semaphore handed to present must not be reused until that
// image is acquired again.
class FrameLoop {
  public:
    explicit FrameLoop(const vk::Context& context);
    ~FrameLoop();
    FrameLoop(const FrameLoop&) = delete;
    FrameLoop& operator=(const FrameLoop&) = delete;

    struct Frame {
        VkCommandBuffer commands = VK_NULL_HANDLE;
        std::uint32_t slot = 0;
        VkSemaphore acquired = VK_NULL_HANDLE;  // for vkAcquireNextImageKHR to signal
    };

    // Waits (bounded) until the next slot's previous frame has finished and begins its
    // command buffer.
    Frame begin();

    struct Wait {
        VkSemaphore semaphore = VK_NULL_HANDLE;
        VkPipelineStageFlags2 stages = VK_PIPELINE_STAGE_2_NONE;
    };
    // Ends and submits the frame's commands; `signal` may be null (headless).
    void submit(const Frame& frame, Wait wait, VkSemaphore signal);
    // Abandons a begun frame without submitting (e.g. the swapchain went out of date).
    void cancel(const Frame& frame);

    // Waits for every submitted frame.
    void waitAll();

    std::uint64_t framesSubmitted() const { return submitted_; }

  private:
    struct Slot {
        vk::Unique<VkCommandPool> pool;
        VkCommandBuffer commands = VK_NULL_HANDLE;
        vk::Unique<VkFence> fence;
        vk::Unique<VkSemaphore> acquired;
    };

    const vk::Context& context_;
    std::array<Slot, kFramesInFlight> slots_;
    std::uint32_t next_ = 0;
    std::uint64_t submitted_ = 0;
};

}  // namespace shadelab
