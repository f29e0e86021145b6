#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "render/renderer.hpp"
#include "vk/handles.hpp"

namespace shadelab {

namespace vk {
class Context;
}

// The window's swapchain. Recreated on resize and whenever acquire or present report
// OUT_OF_DATE or SUBOPTIMAL; while the window has zero size (minimized) no image is handed
// out and the caller skips the frame.
class Swapchain {
  public:
    // `framebufferSize` returns the window's current framebuffer size in pixels.
    Swapchain(const vk::Context& context, std::function<VkExtent2D()> framebufferSize, bool vsync);
    ~Swapchain();
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;

    struct Acquired {
        std::uint32_t index = 0;
        OutputTarget target;
        VkSemaphore renderFinished = VK_NULL_HANDLE;  // one per swapchain image
    };

    VkFormat format() const { return format_; }
    VkExtent2D extent() const { return extent_; }
    std::uint32_t imageCount() const { return static_cast<std::uint32_t>(images_.size()); }
    std::uint64_t recreations() const { return recreations_; }
    VkImageView view(std::uint32_t index) const { return views_[index]; }

    // Acquires the next image, signalling `acquired`. Returns nullopt when there is nothing
    // to draw into now (zero-size window, or the swapchain was out of date and recreated).
    std::optional<Acquired> acquire(VkSemaphore acquired);
    // The image goes from COLOR_ATTACHMENT_OPTIMAL to PRESENT_SRC_KHR.
    void recordPresentTransition(VkCommandBuffer commands, const Acquired& image) const;
    void present(const Acquired& image);
    // Call when the window was resized: the next acquire recreates the swapchain.
    void invalidate() { outOfDate_ = true; }

  private:
    bool recreate();  // false while the window has zero size

    const vk::Context& context_;
    std::function<VkExtent2D()> framebufferSize_;
    VkPresentModeKHR presentMode_ = VK_PRESENT_MODE_FIFO_KHR;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    VkColorSpaceKHR colorSpace_ = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
    VkExtent2D extent_{};
    bool copyDestination_ = false;  // the images take transfer writes
    vk::Unique<VkSwapchainKHR> swapchain_;
    std::vector<VkImage> images_;
    std::vector<vk::Unique<VkImageView>> views_;
    // Never destroyed before the swapchain object: a present may still wait on them.
    std::vector<vk::Unique<VkSemaphore>> renderFinished_;
    bool outOfDate_ = true;
    std::uint64_t recreations_ = 0;
};

}  // namespace shadelab
