#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "vk/handles.hpp"

namespace shadelab {

namespace vk {
class Context;
}

// GPU time of one frame's passes, in milliseconds.
struct GpuFrameTimes {
    double scenePass = 0.0;
    // The deferred path's visibility pass, the first part of scenePass (0 on the forward
    // path): what is left of scenePass is its compute shading and forward overlay.
    double visibilityPass = 0.0;
    double outputPass = 0.0;
    double total = 0.0;  // first to last timestamp of the frame
};

// Timestamp queries around the passes of each frame in flight. Results are read only after
// the caller has waited for that frame's fence, so reading never stalls. On devices whose
// queue has no timestamp bits (or a zero timestamp period) it does nothing and reports no
// times.
class GpuTimer {
  public:
    // kVisibilityPassEnd: after the deferred path's visibility pass; the forward path marks
    // it at the frame's start, so that every point is written in every frame.
    enum Point : std::uint32_t {
        kFrameStart,
        kVisibilityPassEnd,
        kScenePassEnd,
        kOutputPassEnd,
        kPointCount
    };

    GpuTimer(const vk::Context& context, std::uint32_t framesInFlight);

    bool available() const { return bool(pool_); }
    // At the start of a frame's commands: resets the slot's queries and writes kFrameStart.
    void begin(VkCommandBuffer commands, std::uint32_t slot);
    void mark(VkCommandBuffer commands, std::uint32_t slot, Point point);
    // The times of the frame last recorded in `slot`, once, if it had all its timestamps.
    std::optional<GpuFrameTimes> collect(std::uint32_t slot);

  private:
    const vk::Context& context_;
    vk::Unique<VkQueryPool> pool_;
    double nanosecondsPerTick_ = 0.0;
    std::uint64_t validMask_ = 0;
    std::array<bool, 8> pending_{};  // a frame with timestamps was recorded in the slot
};

}  // namespace shadelab
