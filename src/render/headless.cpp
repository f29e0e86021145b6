#include "render/headless.hpp"

#include <stdexcept>

namespace shadelab {

HeadlessRenderer::HeadlessRenderer(const vk::Context& context, const Scene& scene,
                                   VkExtent2D extent)
    : context_(context),
      renderer_(context, scene, OffscreenTarget::kFormat),
      target_(context, extent),
      frames_(context) {}

FrameImages HeadlessRenderer::render(const std::function<FrameInput(int)>& inputFor,
                                     int frameCount) {
    if (frameCount < 1) {
        throw std::invalid_argument("frameCount must be at least 1");
    }
    for (int i = 0; i < frameCount; ++i) {
        const FrameInput input = inputFor(i);
        const FrameLoop::Frame frame = frames_.begin();
        renderer_.record(frame.commands, frame.slot, input, target_.target());
        if (i + 1 == frameCount) {
            target_.recordReadback(frame.commands, renderer_);
        }
        frames_.submit(frame, {}, VK_NULL_HANDLE);
    }
    frames_.waitAll();
    return target_.read();
}

}  // namespace shadelab
