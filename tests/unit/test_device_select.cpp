#include <gtest/gtest.h>

#include "util/errors.hpp"
#include "vk/device_select.hpp"

namespace shadelab::vk {
namespace {

std::vector<DeviceCandidate> machine() {
    return {
        {0, "llvmpipe (LLVM 15.0.6, 256 bits)", VK_PHYSICAL_DEVICE_TYPE_CPU, {}},
        {1, "Intel(R) UHD Graphics", VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU, {}},
        {2, "NVIDIA H100 80GB HBM3", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, {}},
        {3, "Old GPU", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, {"Vulkan 1.3 (has 1.1.0)"}},
    };
}

TEST(DeviceSelect, PrefersDiscreteThenIntegratedThenCpu) {
    auto devices = machine();
    EXPECT_EQ(chooseDevice(devices, ""), 2u);
    devices[2].missing = {"dynamicRendering"};
    EXPECT_EQ(chooseDevice(devices, ""), 1u);
    devices[1].missing = {"synchronization2"};
    EXPECT_EQ(chooseDevice(devices, ""), 0u);
}

TEST(DeviceSelect, SelectorTakesAnIndexOrANameSubstring) {
    const auto devices = machine();
    EXPECT_EQ(chooseDevice(devices, "0"), 0u);
    EXPECT_EQ(chooseDevice(devices, "llvmpipe"), 0u);
    EXPECT_EQ(chooseDevice(devices, "h100"), 2u);  // case-insensitive
    EXPECT_THROW(chooseDevice(devices, "7"), UserError);
    EXPECT_THROW(chooseDevice(devices, "radeon"), UserError);
}

TEST(DeviceSelect, AnUnfitChoiceSaysWhatIsMissing) {
    try {
        chooseDevice(machine(), "old");
        FAIL();
    } catch (const UserError& error) {
        EXPECT_NE(std::string(error.what()).find("Vulkan 1.3 (has 1.1.0)"), std::string::npos);
    }
}

TEST(DeviceSelect, NoFittingDeviceNamesEveryReason) {
    std::vector<DeviceCandidate> devices = {
        {0, "A", VK_PHYSICAL_DEVICE_TYPE_CPU, {"dynamicRendering"}},
        {1, "B", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, {"synchronization2"}},
    };
    try {
        chooseDevice(devices, "");
        FAIL();
    } catch (const UserError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("'A' lacks dynamicRendering"), std::string::npos) << message;
        EXPECT_NE(message.find("'B' lacks synchronization2"), std::string::npos) << message;
    }
    EXPECT_THROW(chooseDevice({}, ""), UserError);
}

}  // namespace
}  // namespace shadelab::vk
