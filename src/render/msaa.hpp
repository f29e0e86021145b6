#pragma once

#include <volk.h>

#include <cstdint>
#include <string>
#include <vector>

#include "render/frame_input.hpp"

namespace shadelab {

namespace vk {
class Context;
}

// Multisample anti-aliasing of the scene pass (README, "Anti-aliasing"). The scene pass
// renders into a multisampled HDR colour target and depth buffer and resolves (averages)
// the colour samples into the single-sample HDR image the output pass reads.

// The sample counts the CLI and the panel offer.
inline constexpr std::uint32_t kMsaaChoices[] = {1, 2, 4, 8};

VkFormat hdrFormatOf(HdrPrecision precision);
// "rgba32f" or "rgba16f", as --hdr-format names it.
const char* hdrFormatName(HdrPrecision precision);

// The counts of kMsaaChoices the device can render with for the HDR colour format of
// `precision` together with `depthFormat` (framebuffer limits and the formats' own image
// limits for attachment use), ascending; always contains 1.
std::vector<std::uint32_t> supportedSampleCounts(const vk::Context& context, HdrPrecision precision,
                                                 VkFormat depthFormat);

// Whether the deferred path's visibility image (`format`, rendered to and then read per
// sample by the compute pass) can have `samples` samples on this device.
bool supportsVisibilitySamples(const vk::Context& context, VkFormat format, std::uint32_t samples);

// Throws UserError, naming the device and what it supports, if `samples` is not supported.
void requireSampleCount(const vk::Context& context, HdrPrecision precision, VkFormat depthFormat,
                        std::uint32_t samples);

}  // namespace shadelab
