#pragma once

#include <cstdint>
#include <vector>

#include "render/swapchain.hpp"
#include "vk/handles.hpp"

struct ImDrawData;

namespace shadelab {

namespace vk {
class Context;
}

// Draws Dear ImGui's draw lists over the swapchain image, through ImGui's Vulkan backend. The
// backend of the Debian package (1.86) predates dynamic rendering, so this pass alone uses a
// classic render pass, loading what the output pass wrote. Needs a current ImGui context
// for its whole life (the viewer's UiLayer owns it).
class UiOverlayPass {
  public:
    UiOverlayPass(const vk::Context& context, const Swapchain& swapchain);
    ~UiOverlayPass();
    UiOverlayPass(const UiOverlayPass&) = delete;
    UiOverlayPass& operator=(const UiOverlayPass&) = delete;

    // Starts the backend's part of a UI frame (before ImGui::NewFrame).
    static void newFrame();
    // Records `drawData` over `image` (COLOR_ATTACHMENT_OPTIMAL before and after).
    void record(VkCommandBuffer commands, const Swapchain& swapchain,
                const Swapchain::Acquired& image, ImDrawData* drawData);

  private:
    void ensureFramebuffers(const Swapchain& swapchain);

    const vk::Context& context_;
    vk::Unique<VkDescriptorPool> pool_;
    vk::Unique<VkRenderPass> renderPass_;
    std::vector<vk::Unique<VkFramebuffer>> framebuffers_;
    std::uint64_t framebufferGeneration_ = ~0ull;
    std::uint32_t imageCount_ = 0;
};

}  // namespace shadelab
