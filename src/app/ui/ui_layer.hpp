#pragma once

#include <memory>

#include "render/swapchain.hpp"
#include "render/ui_overlay_pass.hpp"

namespace shadelab {

class Window;
namespace vk {
class Context;
}

// Dear ImGui on top of the swapchain image: the ImGui context, its style and the GLFW
// backend for input here; the drawing is render/'s UiOverlayPass.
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
    std::unique_ptr<UiOverlayPass> overlay_;  // made once the ImGui context exists
    bool frameStarted_ = false;
};

}  // namespace shadelab
