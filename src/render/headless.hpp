#pragma once

#include <functional>
#include <optional>

#include "render/frame_loop.hpp"
#include "render/offscreen_target.hpp"
#include "render/renderer.hpp"

namespace shadelab {

// Renders frames without a window: the same Renderer and FrameLoop as the viewer, with an
// OffscreenTarget in place of the swapchain.
class HeadlessRenderer {
  public:
    // `samples`: MSAA samples per pixel (1: none, as the reference tests need).
    HeadlessRenderer(const vk::Context& context, const Scene& scene, VkExtent2D extent,
                     HdrPrecision precision = HdrPrecision::Float32,
                     const ShaderCode& code = embeddedShaderCode(), std::uint32_t samples = 1);

    // What happened in one frame, for benchmarks.
    struct FrameReport {
        int frame = 0;
        double cpuMs = 0.0;  // recording and submitting its commands
        std::optional<GpuFrameTimes> gpu;
    };
    using FrameObserver = std::function<void(const FrameReport&)>;

    // Renders `frameCount` frames (>= 1), frame i from `inputFor(i)`, and reads back the last.
    // `observer`, if given, receives every frame's CPU and (when the device has timestamps)
    // GPU times, possibly a frame or two late, all before this returns.
    FrameImages render(const std::function<FrameInput(int frame)>& inputFor, int frameCount,
                       const FrameObserver& observer = {});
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
