#include "vk/check.hpp"

#include <filesystem>

namespace shadelab::vk {

const char* resultName(VkResult result) {
    switch (result) {
#define SHADELAB_RESULT_CASE(name) \
    case name:                     \
        return #name;
        SHADELAB_RESULT_CASE(VK_SUCCESS)
        SHADELAB_RESULT_CASE(VK_NOT_READY)
        SHADELAB_RESULT_CASE(VK_TIMEOUT)
        SHADELAB_RESULT_CASE(VK_EVENT_SET)
        SHADELAB_RESULT_CASE(VK_EVENT_RESET)
        SHADELAB_RESULT_CASE(VK_INCOMPLETE)
        SHADELAB_RESULT_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
        SHADELAB_RESULT_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        SHADELAB_RESULT_CASE(VK_ERROR_INITIALIZATION_FAILED)
        SHADELAB_RESULT_CASE(VK_ERROR_DEVICE_LOST)
        SHADELAB_RESULT_CASE(VK_ERROR_MEMORY_MAP_FAILED)
        SHADELAB_RESULT_CASE(VK_ERROR_LAYER_NOT_PRESENT)
        SHADELAB_RESULT_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
        SHADELAB_RESULT_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
        SHADELAB_RESULT_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
        SHADELAB_RESULT_CASE(VK_ERROR_TOO_MANY_OBJECTS)
        SHADELAB_RESULT_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
        SHADELAB_RESULT_CASE(VK_ERROR_FRAGMENTED_POOL)
        SHADELAB_RESULT_CASE(VK_ERROR_UNKNOWN)
        SHADELAB_RESULT_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
        SHADELAB_RESULT_CASE(VK_ERROR_INVALID_EXTERNAL_HANDLE)
        SHADELAB_RESULT_CASE(VK_ERROR_FRAGMENTATION)
        SHADELAB_RESULT_CASE(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
        SHADELAB_RESULT_CASE(VK_PIPELINE_COMPILE_REQUIRED)
        SHADELAB_RESULT_CASE(VK_ERROR_SURFACE_LOST_KHR)
        SHADELAB_RESULT_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
        SHADELAB_RESULT_CASE(VK_SUBOPTIMAL_KHR)
        SHADELAB_RESULT_CASE(VK_ERROR_OUT_OF_DATE_KHR)
        SHADELAB_RESULT_CASE(VK_ERROR_INCOMPATIBLE_DISPLAY_KHR)
        SHADELAB_RESULT_CASE(VK_ERROR_VALIDATION_FAILED_EXT)
#undef SHADELAB_RESULT_CASE
        default:
            return "VK_RESULT_UNKNOWN";
    }
}

namespace {
std::string describe(const char* expression, VkResult result, const char* file, int line) {
    // Keep only the function name of the call: the full argument list is noise in one line.
    std::string call = expression;
    if (const auto paren = call.find('('); paren != std::string::npos) {
        call.resize(paren);
    }
    return call + " failed with " + resultName(result) + " (" +
           std::filesystem::path(file).filename().string() + ":" + std::to_string(line) + ")";
}
}  // namespace

VulkanError::VulkanError(const char* expression, VkResult result, const char* file, int line)
    : std::runtime_error(describe(expression, result, file, line)), result_(result) {}

void throwVulkanError(const char* expression, VkResult result, const char* file, int line) {
    throw VulkanError(expression, result, file, line);
}

}  // namespace shadelab::vk
