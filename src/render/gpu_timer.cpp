#include "render/gpu_timer.hpp"

#include <stdexcept>

#include "vk/check.hpp"
#include "vk/context.hpp"

namespace shadelab {

GpuTimer::GpuTimer(const vk::Context& context, std::uint32_t framesInFlight) : context_(context) {
    if (framesInFlight > pending_.size()) {
        throw std::invalid_argument("GpuTimer supports at most 8 frames in flight");
    }
    const vk::DeviceInfo& info = context.info();
    if (info.timestampValidBits == 0 || info.limits.timestampPeriod <= 0.0f) {
        return;
    }
    nanosecondsPerTick_ = info.limits.timestampPeriod;
    validMask_ = info.timestampValidBits >= 64 ? ~0ull : (1ull << info.timestampValidBits) - 1;
    VkQueryPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    poolInfo.queryType = VK_QUERY_TYPE_TIMESTAMP;
    poolInfo.queryCount = framesInFlight * kPointCount;
    VkQueryPool pool = VK_NULL_HANDLE;
    VK_CHECK(vkCreateQueryPool(context.device(), &poolInfo, nullptr, &pool));
    pool_ = {context.device(), pool};
    context.setName(pool, "frame timestamps");
}

void GpuTimer::begin(VkCommandBuffer commands, std::uint32_t slot) {
    if (!pool_) {
        return;
    }
    vkCmdResetQueryPool(commands, pool_, slot * kPointCount, kPointCount);
    vkCmdWriteTimestamp2(commands, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, pool_,
                         slot * kPointCount + kFrameStart);
    pending_[slot] = true;
}

void GpuTimer::mark(VkCommandBuffer commands, std::uint32_t slot, Point point) {
    if (!pool_) {
        return;
    }
    // Written once every earlier command of the frame has completed.
    vkCmdWriteTimestamp2(commands, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_,
                         slot * kPointCount + point);
}

std::optional<GpuFrameTimes> GpuTimer::collect(std::uint32_t slot) {
    if (!pool_ || !pending_[slot]) {
        return std::nullopt;
    }
    pending_[slot] = false;
    std::uint64_t ticks[kPointCount] = {};
    const VkResult result =
        vkGetQueryPoolResults(context_.device(), pool_, slot * kPointCount, kPointCount,
                              sizeof(ticks), ticks, sizeof(std::uint64_t), VK_QUERY_RESULT_64_BIT);
    if (result == VK_NOT_READY) {
        return std::nullopt;  // the frame was abandoned before it was submitted
    }
    VK_CHECK(result);
    const auto milliseconds = [&](Point from, Point to) {
        const std::uint64_t delta = (ticks[to] - ticks[from]) & validMask_;
        return double(delta) * nanosecondsPerTick_ * 1e-6;
    };
    return GpuFrameTimes{
        milliseconds(kFrameStart, kScenePassEnd), milliseconds(kFrameStart, kVisibilityPassEnd),
        milliseconds(kScenePassEnd, kOutputPassEnd), milliseconds(kFrameStart, kOutputPassEnd)};
}

}  // namespace shadelab
