#pragma once

#include <cstdint>
#include <vector>

#include "render/renderer.hpp"
#include "vk/memory.hpp"

namespace shadelab {

namespace vk {
class Context;
}

// What a frame produced, read back to the CPU.
struct FrameImages {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::vector<std::uint8_t> display;  // RGBA8, sRGB-encoded: exactly what a window shows
    std::vector<float> linear;          // RGBA floats: the scene pass's unclamped output
};

// Converts tightly packed RGBA texels of the HDR target (of `precision`) into floats; `out`
// holds four floats per texel.
void copyLinear(const void* texels, HdrPrecision precision, std::vector<float>& out);

// An image to copy to the host: where it is now, and what must happen to it afterwards.
struct ReadbackSource {
    VkImage image = VK_NULL_HANDLE;
    VkExtent2D extent{};
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
    // The image's last use before the copy, which the copy must wait for.
    VkPipelineStageFlags2 lastStages = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 lastWrites = VK_ACCESS_2_NONE;
    // Where further drawing expects the image after the copy; without it the image stays in
    // TRANSFER_SRC_OPTIMAL, and its next user waits for VK_PIPELINE_STAGE_2_COPY_BIT.
    bool restoreForDrawing = false;
};

// Records the copy of `source` into `buffer` as tightly packed texels, visible to host reads
// once the frame's fence has signalled. Every GPU readback of shadelab goes through it.
void recordReadback(VkCommandBuffer commands, const ReadbackSource& source, VkBuffer buffer);

// Captures a frame: the image the output pass wrote (a swapchain image, after the UI for a
// full-window shot, or the headless target) and, if asked, the renderer's HDR image, copied
// into host buffers while the frame is recorded and read once it has completed. Serves
// headless rendering and the viewer's screenshots alike.
class FrameCapture {
  public:
    explicit FrameCapture(const vk::Context& context) : context_(context) {}

    // Makes the host buffers for `extent` now; record() makes them when needed otherwise.
    // Headless rendering calls it up front, so its frames allocate nothing.
    void reserve(VkExtent2D extent, bool linear);

    // Records the copies after the frame's passes: `target` holds what the output pass (or
    // the UI) wrote, in COLOR_ATTACHMENT_OPTIMAL, and `format` is its format (8-bit RGBA or
    // BGRA, else a UserError). With `linear`, its HDR image is copied too. With
    // `restoreForDrawing`, `target` is left in COLOR_ATTACHMENT_OPTIMAL for more drawing.
    void record(VkCommandBuffer commands, const OutputTarget& target, VkFormat format,
                const Renderer* linear, bool restoreForDrawing);

    // The images of the last record(); the caller has waited for that frame. The display
    // image is RGBA whatever the target's channel order; `linear` is empty without it.
    FrameImages read() const;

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
