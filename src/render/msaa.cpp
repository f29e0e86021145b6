#include "render/msaa.hpp"

#include "util/errors.hpp"
#include "vk/context.hpp"

namespace shadelab {

namespace {

VkSampleCountFlags attachmentSampleCounts(VkPhysicalDevice device, VkFormat format,
                                          VkImageUsageFlags usage) {
    VkImageFormatProperties properties{};
    const VkResult result = vkGetPhysicalDeviceImageFormatProperties(
        device, format, VK_IMAGE_TYPE_2D, VK_IMAGE_TILING_OPTIMAL, usage, 0, &properties);
    return result == VK_SUCCESS ? properties.sampleCounts
                                : VkSampleCountFlags(VK_SAMPLE_COUNT_1_BIT);
}

}  // namespace

VkFormat hdrFormatOf(HdrPrecision precision) {
    return precision == HdrPrecision::Float16 ? VK_FORMAT_R16G16B16A16_SFLOAT
                                              : VK_FORMAT_R32G32B32A32_SFLOAT;
}

const char* hdrFormatName(HdrPrecision precision) {
    return precision == HdrPrecision::Float16 ? "rgba16f" : "rgba32f";
}

std::vector<std::uint32_t> supportedSampleCounts(const vk::Context& context, HdrPrecision precision,
                                                 VkFormat depthFormat) {
    const VkPhysicalDeviceLimits& limits = context.info().limits;
    // The multisampled colour target is only rendered to and resolved; the depth buffer only
    // rendered to. Both must allow the count, as must the framebuffer limits.
    const VkSampleCountFlags counts =
        limits.framebufferColorSampleCounts & limits.framebufferDepthSampleCounts &
        attachmentSampleCounts(
            context.physicalDevice(), hdrFormatOf(precision),
            VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT) &
        attachmentSampleCounts(context.physicalDevice(), depthFormat,
                               VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT);
    std::vector<std::uint32_t> supported;
    for (const std::uint32_t samples : kMsaaChoices) {
        if (samples == 1 || (counts & samples) != 0) {
            supported.push_back(samples);
        }
    }
    return supported;
}

bool supportsVisibilitySamples(const vk::Context& context, VkFormat format, std::uint32_t samples) {
    const VkPhysicalDeviceLimits& limits = context.info().limits;
    const VkSampleCountFlags counts =
        limits.framebufferColorSampleCounts & limits.sampledImageColorSampleCounts &
        attachmentSampleCounts(context.physicalDevice(), format,
                               VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT);
    return samples == 1 || (counts & samples) != 0;
}

void requireSampleCount(const vk::Context& context, HdrPrecision precision, VkFormat depthFormat,
                        std::uint32_t samples) {
    const std::vector<std::uint32_t> supported =
        supportedSampleCounts(context, precision, depthFormat);
    for (const std::uint32_t count : supported) {
        if (count == samples) {
            return;
        }
    }
    std::string list;
    for (const std::uint32_t count : supported) {
        list += (list.empty() ? "" : ", ") + std::to_string(count);
    }
    throw UserError("--msaa " + std::to_string(samples) + ": " + context.info().name +
                    " cannot render " + hdrFormatName(precision) +
                    " colour and depth with that many samples (supported: " + list + ")");
}

}  // namespace shadelab
