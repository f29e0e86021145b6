#pragma once

#include <volk.h>

#include <cstdint>
#include <string>
#include <vector>

namespace shadelab::vk {

// What the device chooser knows of one physical device: enough to rank it and to say
// why it cannot be used.
struct DeviceCandidate {
    std::uint32_t index = 0;  // position in vkEnumeratePhysicalDevices order
    std::string name;
    VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
    std::vector<std::string> missing;  // empty when the device fits
};

// Higher is preferred: discrete > integrated > virtual > CPU > other.
int deviceTypeRank(VkPhysicalDeviceType type);
const char* deviceTypeName(VkPhysicalDeviceType type);

// Picks a device. `selector` is empty (best fitting device), a decimal index, or a
// case-insensitive substring of the device name. Throws UserError naming what is missing
// when nothing fits.
std::size_t chooseDevice(const std::vector<DeviceCandidate>& candidates,
                         const std::string& selector);

}  // namespace shadelab::vk
