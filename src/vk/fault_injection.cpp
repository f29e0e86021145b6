#include "vk/fault_injection.hpp"

#include <atomic>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "util/errors.hpp"

namespace shadelab::vk {

namespace {

struct Fault {
    std::uint64_t call = 0;  // 1-based call number
    std::uint64_t count = 1;
    VkResult result = VK_SUCCESS;
};

struct Faults {
    std::vector<Fault> acquire, present, submit, allocate, framebuffer;
    std::atomic<std::uint64_t> acquireCalls{0}, presentCalls{0}, submitCalls{0}, allocateCalls{0},
        framebufferCalls{0};
};

Faults& faults() {
    static Faults instance;
    return instance;
}

PFN_vkAcquireNextImageKHR realAcquire = nullptr;
PFN_vkQueuePresentKHR realPresent = nullptr;
PFN_vkQueueSubmit2 realSubmit = nullptr;
PFN_vkAllocateMemory realAllocate = nullptr;
bool parsed = false;
bool installed = false;

// The injected result for call number `call`, or VK_SUCCESS.
VkResult injected(const std::vector<Fault>& list, std::uint64_t call) {
    for (const Fault& fault : list) {
        if (call >= fault.call && call < fault.call + fault.count) {
            return fault.result;
        }
    }
    return VK_SUCCESS;
}

VKAPI_ATTR VkResult VKAPI_CALL faultyAcquire(VkDevice device, VkSwapchainKHR swapchain,
                                             std::uint64_t timeout, VkSemaphore semaphore,
                                             VkFence fence, std::uint32_t* index) {
    const VkResult fault = injected(faults().acquire, ++faults().acquireCalls);
    if (fault == VK_ERROR_OUT_OF_DATE_KHR) {
        return fault;  // nothing acquired, the semaphore stays unsignalled: as a real one
    }
    const VkResult result = realAcquire(device, swapchain, timeout, semaphore, fence, index);
    return result == VK_SUCCESS && fault != VK_SUCCESS ? fault : result;
}

VKAPI_ATTR VkResult VKAPI_CALL faultyPresent(VkQueue queue, const VkPresentInfoKHR* info) {
    const VkResult fault = injected(faults().present, ++faults().presentCalls);
    const VkResult result = realPresent(queue, info);  // the image is presented either way
    return result == VK_SUCCESS && fault != VK_SUCCESS ? fault : result;
}

VKAPI_ATTR VkResult VKAPI_CALL faultySubmit(VkQueue queue, std::uint32_t count,
                                            const VkSubmitInfo2* submits, VkFence fence) {
    const VkResult fault = injected(faults().submit, ++faults().submitCalls);
    return fault != VK_SUCCESS ? fault : realSubmit(queue, count, submits, fence);
}

VKAPI_ATTR VkResult VKAPI_CALL faultyAllocate(VkDevice device, const VkMemoryAllocateInfo* info,
                                              const VkAllocationCallbacks* allocator,
                                              VkDeviceMemory* memory) {
    const VkResult fault = injected(faults().allocate, ++faults().allocateCalls);
    return fault != VK_SUCCESS ? fault : realAllocate(device, info, allocator, memory);
}

[[noreturn]] void invalid(std::string_view entry) {
    throw UsageError("SHADELAB_FAULTS: cannot use '" + std::string(entry) +
                     "' (expected e.g. acquire=out-of-date@5 or framebuffer=zero@20:10)");
}

std::uint64_t number(std::string_view text, std::string_view entry) {
    std::uint64_t value = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size() || value == 0) {
        invalid(entry);
    }
    return value;
}

void parseEntry(std::string_view entry) {
    const std::size_t equals = entry.find('=');
    const std::size_t at = entry.find('@');
    if (equals == std::string_view::npos || at == std::string_view::npos || at < equals) {
        invalid(entry);
    }
    const std::string_view call = entry.substr(0, equals);
    const std::string_view what = entry.substr(equals + 1, at - equals - 1);
    std::string_view when = entry.substr(at + 1);
    Fault fault;
    if (const std::size_t colon = when.find(':'); colon != std::string_view::npos) {
        fault.count = number(when.substr(colon + 1), entry);
        when = when.substr(0, colon);
    }
    fault.call = number(when, entry);
    Faults& all = faults();
    if (call == "acquire" && (what == "out-of-date" || what == "suboptimal")) {
        fault.result = what == "out-of-date" ? VK_ERROR_OUT_OF_DATE_KHR : VK_SUBOPTIMAL_KHR;
        all.acquire.push_back(fault);
    } else if (call == "present" && (what == "out-of-date" || what == "suboptimal")) {
        fault.result = what == "out-of-date" ? VK_ERROR_OUT_OF_DATE_KHR : VK_SUBOPTIMAL_KHR;
        all.present.push_back(fault);
    } else if (call == "submit" && what == "device-lost") {
        fault.result = VK_ERROR_DEVICE_LOST;
        all.submit.push_back(fault);
    } else if (call == "allocate" && what == "out-of-device-memory") {
        fault.result = VK_ERROR_OUT_OF_DEVICE_MEMORY;
        all.allocate.push_back(fault);
    } else if (call == "framebuffer" && what == "zero") {
        all.framebuffer.push_back(fault);
    } else {
        invalid(entry);
    }
}

}  // namespace

void installFaultsFromEnvironment() {
    const char* spec = std::getenv("SHADELAB_FAULTS");
    if (spec == nullptr || *spec == '\0') {
        return;
    }
    if (!parsed) {
        std::string_view text(spec);
        while (!text.empty()) {
            const std::size_t comma = text.find(',');
            parseEntry(text.substr(0, comma));
            text = comma == std::string_view::npos ? std::string_view() : text.substr(comma + 1);
        }
        parsed = true;
        std::fprintf(stderr, "shadelab: warning: injecting faults: %s\n", spec);
    }
    // Every device load refills volk's table: wrap the fresh entry points again, keeping the
    // call counts.
    realAcquire = vkAcquireNextImageKHR;
    realPresent = vkQueuePresentKHR;
    realSubmit = vkQueueSubmit2;
    realAllocate = vkAllocateMemory;
    vkAcquireNextImageKHR = faultyAcquire;
    vkQueuePresentKHR = faultyPresent;
    vkQueueSubmit2 = faultySubmit;
    vkAllocateMemory = faultyAllocate;
    installed = true;
}

VkExtent2D faultAdjustedFramebuffer(VkExtent2D extent) {
    if (!installed) {
        return extent;
    }
    const std::uint64_t call = ++faults().framebufferCalls;
    for (const Fault& fault : faults().framebuffer) {
        if (call >= fault.call && call < fault.call + fault.count) {
            return {0, 0};
        }
    }
    return extent;
}

}  // namespace shadelab::vk
