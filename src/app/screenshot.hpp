#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "render/renderer.hpp"
#include "vk/memory.hpp"

namespace shadelab {

namespace vk {
class Context;
}

// Copies a frame's swapchain image (and optionally the HDR image) into host memory while the
// frame is recorded, then writes them as shadelab-<date>-<time>.png / .pfm once the frame has
// completed.
class ScreenshotCapture {
  public:
    explicit ScreenshotCapture(const vk::Context& context) : context_(context) {}

    // Records the copies. `image` is in COLOR_ATTACHMENT_OPTIMAL before and after. With
    // `linear`, the renderer's HDR image is copied too (after its output pass).
    void record(VkCommandBuffer commands, VkImage image, VkFormat format, VkExtent2D extent,
                const Renderer* linear);
    // Writes what record() copied; the caller has waited for that frame. Returns the paths.
    std::vector<std::string> write(const std::filesystem::path& directory);

  private:
    const vk::Context& context_;
    vk::Buffer display_;
    vk::Buffer linear_;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    VkExtent2D extent_{};
    bool withLinear_ = false;
    HdrPrecision precision_ = HdrPrecision::Float32;
};

}  // namespace shadelab
