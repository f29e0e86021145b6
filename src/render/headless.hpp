#pragma once

#include <functional>

#include "render/frame_loop.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"

namespace shadelab {

// Renders frames without a window: the same Renderer and FrameLoop as the viewer, with an
// OffscreenTarget in place of the swapchain.
class HeadlessRenderer {
  public:
    HeadlessRenderer(const vk::Context& context, const Scene& scene, VkExtent2D extent);

    // Renders `frameCount` frames (>= 1), frame i from `inputFor(i)`, and reads back the last.
    FrameImages render(const std::function<FrameInput(int frame)>& inputFor, int frameCount);
    FrameImages render(const FrameInput& input) {
        return render([&](int) { return input; }, 1);
    }

    Renderer& renderer() { return renderer_; }

  private:
    const vk::Context& context_;
    Renderer renderer_;
    OffscreenTarget target_;
    FrameLoop frames_;
};

}  // namespace shadelab
