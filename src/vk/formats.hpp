#pragma once

#include <volk.h>

namespace shadelab::vk {

// True for the 8-bit sRGB colour formats a swapchain or render target may have: writes to
// them are encoded from linear by the hardware.
bool isSrgb(VkFormat format);

}  // namespace shadelab::vk
