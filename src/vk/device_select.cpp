#include "vk/device_select.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <sstream>

#include "util/errors.hpp"

namespace shadelab::vk {

int deviceTypeRank(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
            return 4;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
            return 3;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
            return 2;
        case VK_PHYSICAL_DEVICE_TYPE_CPU:
            return 1;
        default:
            return 0;
    }
}

const char* deviceTypeName(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
            return "discrete GPU";
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
            return "integrated GPU";
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
            return "virtual GPU";
        case VK_PHYSICAL_DEVICE_TYPE_CPU:
            return "CPU";
        default:
            return "other";
    }
}

namespace {

std::string lower(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return text;
}

std::string joined(const std::vector<std::string>& items) {
    std::string out;
    for (const auto& item : items) {
        out += (out.empty() ? "" : ", ") + item;
    }
    return out;
}

std::string whyUnfit(const DeviceCandidate& candidate) {
    return "device " + std::to_string(candidate.index) + " '" + candidate.name + "' lacks " +
           joined(candidate.missing);
}

std::size_t checkedFit(const std::vector<DeviceCandidate>& candidates, std::size_t position) {
    if (!candidates[position].missing.empty()) {
        throw UserError("the chosen Vulkan " + whyUnfit(candidates[position]));
    }
    return position;
}

}  // namespace

std::size_t chooseDevice(const std::vector<DeviceCandidate>& candidates,
                         const std::string& selector) {
    if (candidates.empty()) {
        throw UserError(
            "no Vulkan device found (is a Vulkan driver installed? on Debian: "
            "mesa-vulkan-drivers)");
    }
    if (!selector.empty()) {
        std::uint32_t index = 0;
        const char* end = selector.data() + selector.size();
        const auto [ptr, ec] = std::from_chars(selector.data(), end, index);
        if (ec == std::errc() && ptr == end) {
            for (std::size_t i = 0; i < candidates.size(); ++i) {
                if (candidates[i].index == index) {
                    return checkedFit(candidates, i);
                }
            }
            throw UserError("--device " + selector + ": there are only " +
                            std::to_string(candidates.size()) + " Vulkan devices");
        }
        for (std::size_t i = 0; i < candidates.size(); ++i) {
            if (lower(candidates[i].name).find(lower(selector)) != std::string::npos) {
                return checkedFit(candidates, i);
            }
        }
        std::vector<std::string> names;
        for (const auto& candidate : candidates) {
            names.push_back("'" + candidate.name + "'");
        }
        throw UserError("--device " + selector + " matches no Vulkan device (have " +
                        joined(names) + ")");
    }

    std::size_t best = candidates.size();
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        if (!candidates[i].missing.empty()) {
            continue;
        }
        if (best == candidates.size() ||
            deviceTypeRank(candidates[i].type) > deviceTypeRank(candidates[best].type)) {
            best = i;
        }
    }
    if (best == candidates.size()) {
        std::vector<std::string> reasons;
        for (const auto& candidate : candidates) {
            reasons.push_back(whyUnfit(candidate));
        }
        std::string message = "no Vulkan device fits: ";
        for (std::size_t i = 0; i < reasons.size(); ++i) {
            message += (i ? "; " : "") + reasons[i];
        }
        throw UserError(message);
    }
    return best;
}

}  // namespace shadelab::vk
