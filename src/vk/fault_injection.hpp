#pragma once

#include <volk.h>

#include <string>

namespace shadelab::vk {

// Deliberate failures for testing how the program copes, chosen by the environment variable
// SHADELAB_FAULTS: a comma-separated list of
//   acquire=out-of-date@N   acquire=suboptimal@N   present=out-of-date@N   present=suboptimal@N
//   submit=device-lost@N    allocate=out-of-device-memory@N    framebuffer=zero@N:COUNT
// where N counts calls from 1 (the N-th call of that function fails that way) and
// framebuffer=zero makes COUNT window-size queries from the N-th report 0x0, as a minimised
// window does. The failures replace entries of volk's function table, so every caller in the
// program sees them. Without the variable nothing changes.
void installFaultsFromEnvironment();

// The framebuffer size after injected faults (identity unless framebuffer=zero is active).
VkExtent2D faultAdjustedFramebuffer(VkExtent2D extent);

}  // namespace shadelab::vk
