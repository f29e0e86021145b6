#include "app/context_options.hpp"

#include <cstdio>

namespace shadelab {

int validationExitCode(const DeviceOptions& device, const vk::ValidationLog& log) {
    if (!device.validation) {
        return 0;
    }
    const std::uint32_t count = log.count();
    if (count == 0) {
        return 0;
    }
    std::fprintf(stderr, "shadelab: %u validation message%s\n", count, count == 1 ? "" : "s");
    return 1;
}

}  // namespace shadelab
