#pragma once

#include <cstdint>
#include <vector>

#include "render/renderer.hpp"
#include "vk/memory.hpp"

namespace shadelab {

namespace vk {
class Context;
}

// What a headless frame produced, read back to the CPU.
struct FrameImages {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::vector<std::uint8_t> display;  // RGBA8, sRGB-encoded: exactly what a window shows
    std::vector<float> linear;          // RGBA floats: the scene pass's unclamped output
};

// Converts tightly packed RGBA texels of the HDR target (of `precision`) into floats; `out`
// holds four floats per texel.
void copyLinear(const void* texels, HdrPrecision precision, std::vector<float>& out);

// The headless "presenter": an sRGB colour image the output pass writes, plus host-visible
// buffers into which a frame's display and HDR images are copied.
class OffscreenTarget {
  public:
    static constexpr VkFormat kFormat = VK_FORMAT_R8G8B8A8_SRGB;

    OffscreenTarget(const vk::Context& context, VkExtent2D extent, HdrPrecision precision);

    OutputTarget target() const;
    // Records copies of the display image and the renderer's HDR image into the readback
    // buffers (after Renderer::record for the same frame).
    void recordReadback(VkCommandBuffer commands, const Renderer& renderer) const;
    // Reads what the last recorded readback copied; the caller has waited for that frame.
    FrameImages read() const;

  private:
    const vk::Context& context_;
    vk::Image image_;
    vk::Buffer displayReadback_;
    vk::Buffer linearReadback_;
    HdrPrecision precision_;
};

}  // namespace shadelab
