#pragma once

#include <volk.h>

#include <stdexcept>
#include <string>

namespace shadelab::vk {

// The name of a VkResult, e.g. "VK_ERROR_DEVICE_LOST".
const char* resultName(VkResult result);

// A Vulkan call failed. Carries the call, the result name and where it happened, so the
// one line printed by main() says exactly what went wrong.
class VulkanError : public std::runtime_error {
  public:
    VulkanError(const char* expression, VkResult result, const char* file, int line);
    VkResult result() const { return result_; }

  private:
    VkResult result_;
};

[[noreturn]] void throwVulkanError(const char* expression, VkResult result, const char* file,
                                   int line);

}  // namespace shadelab::vk

// For calls that must succeed. Swapchain acquire/present results are handled explicitly
// where they occur, because OUT_OF_DATE and SUBOPTIMAL are expected there.
#define VK_CHECK(expr)                                                                   \
    do {                                                                                 \
        const VkResult vkCheckResult_ = (expr);                                          \
        if (vkCheckResult_ != VK_SUCCESS) {                                              \
            ::shadelab::vk::throwVulkanError(#expr, vkCheckResult_, __FILE__, __LINE__); \
        }                                                                                \
    } while (false)
