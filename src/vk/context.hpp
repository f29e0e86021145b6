#pragma once

#include <volk.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "vk/handles.hpp"

namespace shadelab::vk {

// The uniform range a device must bind: the renderer's light block (all SL_MAX_LIGHTS
// lights, read as uniforms by every pixel) is this large. Above the 16 KiB the Vulkan
// specification guarantees; GPUs and lavapipe have 64 KiB or more.
inline constexpr std::uint32_t kRequiredUniformBufferRange = 32768;

// Every wait on the GPU is bounded, so a lost or wedged device ends in an error, not a hang.
inline constexpr std::uint64_t kGpuWaitTimeoutNs = 60ull * 1000 * 1000 * 1000;

// Counts (and prints) what the validation layer reports. Tests and --validation runs
// fail when the count is not zero.
class ValidationLog {
  public:
    void record(VkDebugUtilsMessageSeverityFlagBitsEXT severity, const char* message);
    std::uint32_t count() const { return count_.load(); }
    std::string lastMessage() const;

  private:
    std::atomic<std::uint32_t> count_{0};
    mutable std::mutex mutex_;
    std::string last_;
};

struct ContextOptions {
    bool validation = false;
    // Where validation messages are counted; outliving the context, it also sees the
    // messages of device and instance destruction (leaked objects). Created if null.
    std::shared_ptr<ValidationLog> log;
    std::string deviceSelector;                   // empty, an index, or a name substring
    std::vector<std::string> instanceExtensions;  // e.g. what GLFW needs for surfaces
    // Windowed use: creates the surface once the instance exists. Device choice then also
    // requires presentation support to that surface.
    std::function<VkSurfaceKHR(VkInstance)> createSurface;
};

struct DeviceInfo {
    std::string name;
    std::string driver;
    VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
    std::uint32_t apiVersion = 0;
    VkPhysicalDeviceLimits limits{};
    std::uint32_t timestampValidBits = 0;           // of the queue family we use; 0 = no timestamps
    bool samplerAnisotropy = false;                 // enabled on the device when it has it
    bool sampledImageArrayDynamicIndexing = false;  // likewise
    // What the deferred render path needs (render/deferred_pass.hpp), each enabled where the
    // device has it: the primitive ID in fragment shaders (the Geometry capability), storage
    // images written without a format qualifier, and texture-array indices that differ
    // between the invocations of one draw or dispatch.
    bool geometryShader = false;
    bool storageImageWriteWithoutFormat = false;
    bool sampledImageArrayNonUniformIndexing = false;
};

// Instance, validation, the chosen physical device, the logical device and its queue.
class Context {
  public:
    explicit Context(const ContextOptions& options);
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physicalDevice() const { return physicalDevice_; }
    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    std::uint32_t queueFamily() const { return queueFamily_; }
    VkSurfaceKHR surface() const { return surface_; }
    const DeviceInfo& info() const { return info_; }

    const std::shared_ptr<ValidationLog>& validationLog() const { return log_; }

    // Memory type index with all `required` flags among `typeBits`; throws if none.
    std::uint32_t memoryType(std::uint32_t typeBits, VkMemoryPropertyFlags required) const;

    // Names an object for validation messages and GPU debuggers (no-op without debug utils).
    template <typename T>
    void setName(T handle, const std::string& name) const {
        setObjectName(HandleTraits<T>::kObjectType, reinterpret_cast<std::uint64_t>(handle), name);
    }
    void setObjectName(VkObjectType type, std::uint64_t handle, const std::string& name) const;

    // Blocks until the device is idle (used before teardown and resize).
    void waitIdle() const;

  private:
    void createInstance(const ContextOptions& options);
    void pickPhysicalDevice(const std::string& selector);
    void createDevice();
    void destroy() noexcept;  // whatever exists so far, newest first

    bool validation_ = false;
    bool debugUtils_ = false;
    std::shared_ptr<ValidationLog> log_;
    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice_ = VK_NULL_HANDLE;
    DeviceInfo info_;
    VkPhysicalDeviceMemoryProperties memoryProperties_{};
    VkDevice device_ = VK_NULL_HANDLE;
    std::uint32_t queueFamily_ = 0;
    VkQueue queue_ = VK_NULL_HANDLE;
};

}  // namespace shadelab::vk
