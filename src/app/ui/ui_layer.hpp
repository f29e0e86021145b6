#pragma once

#include <vector>

#include "render/swapchain.hpp"
#include "vk/handles.hpp"

namespace shadelab {

class Window;
namespace vk {
class Context;
}

// Dear ImGui on top of the swapchain image: the GLFW backend for input, the Vulkan backend
// for drawing. The Vulkan backend of the Debian package (1.86) predates dynamic rendering,
// so the UI pass alone uses a classic render pass, loading what the output pass wrote.
class UiLayer {
  public:
    UiLayer(Window& window, const vk::Context& context, const Swapchain& swapchain);
    ~UiLayer();
    UiLayer(const UiLayer&) = delete;
    UiLayer& operator=(const UiLayer&) = delete;

    // Starts a UI frame; ImGui calls may follow until record().
    void beginFrame();
    // Ends the UI frame and records its drawing over `image` (COLOR_ATTACHMENT_OPTIMAL before
    // and after).
    void record(VkCommandBuffer commands, const Swapchain& swapchain,
                const Swapchain::Acquired& image);

    // True while ImGui uses the keyboard / mouse (a text field has focus, the pointer is over
    // a window): the viewer's own bindings then keep out of the way.
    bool wantsKeyboard() const;
    bool wantsMouse() const;

  private:
    void ensureFramebuffers(const Swapchain& swapchain);

    const vk::Context& context_;
    vk::Unique<VkDescriptorPool> pool_;
    vk::Unique<VkRenderPass> renderPass_;
    std::vector<vk::Unique<VkFramebuffer>> framebuffers_;
    std::uint64_t framebufferGeneration_ = ~0ull;
    std::uint32_t imageCount_ = 0;
    bool frameStarted_ = false;
};

}  // namespace shadelab
