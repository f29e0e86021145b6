#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "render/frame_capture.hpp"

namespace shadelab {

namespace vk {
class Context;
}

// A frame's swapchain image (and optionally the HDR image), captured while the frame is
// recorded and written as shadelab-<date>-<time>.png / .pfm once the frame has completed.
class ScreenshotCapture {
  public:
    explicit ScreenshotCapture(const vk::Context& context) : capture_(context) {}

    // Records the copies. `target` is in COLOR_ATTACHMENT_OPTIMAL before and after. With
    // `linear`, the renderer's HDR image is copied too (after its output pass).
    void record(VkCommandBuffer commands, const OutputTarget& target, VkFormat format,
                const Renderer* linear);
    // Writes what record() copied; the caller has waited for that frame. Returns the paths.
    std::vector<std::string> write(const std::filesystem::path& directory);

  private:
    FrameCapture capture_;
};

}  // namespace shadelab
