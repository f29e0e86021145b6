#include "render/headless.hpp"

#include <array>
#include <chrono>
#include <stdexcept>

namespace shadelab {

HeadlessRenderer::HeadlessRenderer(const vk::Context& context, const Scene& scene,
                                   VkExtent2D extent, HdrPrecision precision,
                                   const ShaderCode& code, std::uint32_t samples)
    : context_(context),
      renderer_(context, scene, OffscreenTarget::kFormat, precision, code, samples),
      target_(context, extent, precision),
      frames_(context) {}

FrameImages HeadlessRenderer::render(const std::function<FrameInput(int)>& inputFor, int frameCount,
                                     const FrameObserver& observer) {
    if (frameCount < 1) {
        throw std::invalid_argument("frameCount must be at least 1");
    }
    using Clock = std::chrono::steady_clock;
    // The frame each slot last held, so late GPU times reach the right report.
    std::array<FrameReport, kFramesInFlight> inFlight{};
    std::array<bool, kFramesInFlight> occupied{};
    const auto finish = [&](std::uint32_t slot) {
        if (occupied[slot]) {
            inFlight[slot].gpu = renderer_.collectGpuTimes(slot);
            if (observer) {
                observer(inFlight[slot]);
            }
            occupied[slot] = false;
        }
    };
    for (int i = 0; i < frameCount; ++i) {
        const FrameLoop::Frame frame = frames_.begin();  // waits for the slot's last frame
        finish(frame.slot);
        const auto start = Clock::now();
        const FrameInput input = inputFor(i);
        renderer_.record(frame.commands, frame.slot, input, target_.target());
        if (i + 1 == frameCount) {
            target_.recordReadback(frame.commands, renderer_);
        }
        frames_.submit(frame, {}, VK_NULL_HANDLE);
        inFlight[frame.slot] = {
            i, std::chrono::duration<double, std::milli>(Clock::now() - start).count(),
            std::nullopt};
        occupied[frame.slot] = true;
    }
    frames_.waitAll();
    // Report the remaining frames in the order they were rendered.
    const std::uint32_t next = std::uint32_t(frameCount) % kFramesInFlight;
    for (std::uint32_t k = 0; k < kFramesInFlight; ++k) {
        finish((next + k) % kFramesInFlight);
    }
    return target_.read();
}

}  // namespace shadelab
