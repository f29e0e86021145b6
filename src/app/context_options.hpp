#pragma once

#include <memory>
#include <utility>

#include "app/commands.hpp"
#include "vk/context.hpp"

namespace shadelab {

// The Vulkan context every command opens, as --validation and --device ask for it; the viewer
// adds what its window needs.
inline vk::ContextOptions contextOptionsFor(const DeviceOptions& device,
                                            std::shared_ptr<vk::ValidationLog> log) {
    vk::ContextOptions options;
    options.validation = device.validation;
    options.deviceSelector = device.device;
    options.log = std::move(log);
    return options;
}

// The exit code --validation promises: with validation on, prints how many validation
// messages there were and returns 1 if there were any, else 0. Call it after the context is
// destroyed, so that messages about objects leaked at teardown count too.
int validationExitCode(const DeviceOptions& device, const vk::ValidationLog& log);

}  // namespace shadelab
