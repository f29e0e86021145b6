#pragma once

#include "render/frame_capture.hpp"
#include "render/renderer.hpp"
#include "vk/memory.hpp"

namespace shadelab {

namespace vk {
class Context;
}

// The headless "presenter": an sRGB colour image the output pass writes, and a FrameCapture
// that copies a frame's display and HDR images back.
class OffscreenTarget {
  public:
    static constexpr VkFormat kFormat = VK_FORMAT_R8G8B8A8_SRGB;

    OffscreenTarget(const vk::Context& context, VkExtent2D extent, HdrPrecision precision);

    OutputTarget target() const;
    // Records copies of the display image and the renderer's HDR image into the readback
    // buffers (after Renderer::record for the same frame).
    void recordReadback(VkCommandBuffer commands, const Renderer& renderer);
    // Reads what the last recorded readback copied; the caller has waited for that frame.
    FrameImages read() const { return capture_.read(); }

  private:
    vk::Image image_;
    FrameCapture capture_;
};

}  // namespace shadelab
