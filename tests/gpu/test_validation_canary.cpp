// Proves the GPU tests' validation checks can fail: deliberate misuse must be reported,
// both by core validation and by synchronization validation.
#include <gtest/gtest.h>

#include <memory>

#include "gpu_fixture.hpp"
#include "vk/barriers.hpp"
#include "vk/commands.hpp"
#include "vk/context.hpp"
#include "vk/memory.hpp"

namespace shadelab::testing {
namespace {

std::unique_ptr<vk::Context> validatedContext(const std::shared_ptr<vk::ValidationLog>& log) {
    keepDriverLoaded();
    vk::ContextOptions options;
    options.validation = true;
    options.log = log;
    return std::make_unique<vk::Context>(options);
}

TEST(ValidationCanary, CoreValidationReportsAnInvalidCall) {
    const auto log = std::make_shared<vk::ValidationLog>();
    const auto context = validatedContext(log);
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = 0;  // VUID-VkBufferCreateInfo-size-00912
    info.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    VkBuffer buffer = VK_NULL_HANDLE;
    ::testing::internal::CaptureStderr();
    vkCreateBuffer(context->device(), &info, nullptr, &buffer);
    ::testing::internal::GetCapturedStderr();
    if (buffer != VK_NULL_HANDLE) {
        vkDestroyBuffer(context->device(), buffer, nullptr);
    }
    EXPECT_GE(log->count(), 1u);
}

TEST(ValidationCanary, SynchronizationValidationReportsAMissingBarrier) {
    const auto log = std::make_shared<vk::ValidationLog>();
    const auto context = validatedContext(log);
    const vk::Buffer buffer = vk::createBuffer(*context, 256, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                               vk::MemoryUse::DeviceLocal, "canary");
    ::testing::internal::CaptureStderr();
    vk::submitAndWait(*context, [&](VkCommandBuffer commands) {
        // Two transfer writes to the same range without a barrier: a write-after-write hazard.
        vkCmdFillBuffer(commands, buffer.get(), 0, 256, 1u);
        vkCmdFillBuffer(commands, buffer.get(), 0, 256, 2u);
    });
    const std::string messages = ::testing::internal::GetCapturedStderr();
    EXPECT_GE(log->count(), 1u);
    EXPECT_NE(messages.find("SYNC-HAZARD-WRITE-AFTER-WRITE"), std::string::npos) << messages;
}

}  // namespace
}  // namespace shadelab::testing
