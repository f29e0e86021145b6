#pragma once

#include <volk.h>

#include <atomic>
#include <cstdint>
#include <utility>

namespace shadelab::vk {

// How many device-level Vulkan objects the program's Unique owners hold right now: incremented
// when a Unique takes a handle, decremented when it destroys one. Every object shadelab creates
// itself lives in a Unique (descriptor sets and command buffers are freed with their pools,
// which do), so a count that keeps growing while the viewer runs is an object kept too long.
// What the ImGui backend creates through its own function pointers is not counted; the
// validation layer reports anything left at device destruction. Atomic: headless renders and
// tests may create objects from several threads.
inline std::atomic<std::int64_t>& liveObjectCount() {
    static std::atomic<std::int64_t> count{0};
    return count;
}

// How each device-level handle type is destroyed, and its object type for debug names.
template <typename T>
struct HandleTraits;

#define SHADELAB_DEVICE_HANDLE(Type, destroyCall, objectType)   \
    template <>                                                 \
    struct HandleTraits<Type> {                                 \
        static constexpr VkObjectType kObjectType = objectType; \
        static void destroy(VkDevice device, Type handle) {     \
            destroyCall(device, handle, nullptr);               \
        }                                                       \
    };

SHADELAB_DEVICE_HANDLE(VkBuffer, vkDestroyBuffer, VK_OBJECT_TYPE_BUFFER)
SHADELAB_DEVICE_HANDLE(VkImage, vkDestroyImage, VK_OBJECT_TYPE_IMAGE)
SHADELAB_DEVICE_HANDLE(VkImageView, vkDestroyImageView, VK_OBJECT_TYPE_IMAGE_VIEW)
SHADELAB_DEVICE_HANDLE(VkDeviceMemory, vkFreeMemory, VK_OBJECT_TYPE_DEVICE_MEMORY)
SHADELAB_DEVICE_HANDLE(VkSampler, vkDestroySampler, VK_OBJECT_TYPE_SAMPLER)
SHADELAB_DEVICE_HANDLE(VkFence, vkDestroyFence, VK_OBJECT_TYPE_FENCE)
SHADELAB_DEVICE_HANDLE(VkSemaphore, vkDestroySemaphore, VK_OBJECT_TYPE_SEMAPHORE)
SHADELAB_DEVICE_HANDLE(VkCommandPool, vkDestroyCommandPool, VK_OBJECT_TYPE_COMMAND_POOL)
SHADELAB_DEVICE_HANDLE(VkDescriptorPool, vkDestroyDescriptorPool, VK_OBJECT_TYPE_DESCRIPTOR_POOL)
SHADELAB_DEVICE_HANDLE(VkDescriptorSetLayout, vkDestroyDescriptorSetLayout,
                       VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT)
SHADELAB_DEVICE_HANDLE(VkPipelineLayout, vkDestroyPipelineLayout, VK_OBJECT_TYPE_PIPELINE_LAYOUT)
SHADELAB_DEVICE_HANDLE(VkPipeline, vkDestroyPipeline, VK_OBJECT_TYPE_PIPELINE)
SHADELAB_DEVICE_HANDLE(VkPipelineCache, vkDestroyPipelineCache, VK_OBJECT_TYPE_PIPELINE_CACHE)
SHADELAB_DEVICE_HANDLE(VkShaderModule, vkDestroyShaderModule, VK_OBJECT_TYPE_SHADER_MODULE)
SHADELAB_DEVICE_HANDLE(VkQueryPool, vkDestroyQueryPool, VK_OBJECT_TYPE_QUERY_POOL)
SHADELAB_DEVICE_HANDLE(VkSwapchainKHR, vkDestroySwapchainKHR, VK_OBJECT_TYPE_SWAPCHAIN_KHR)
SHADELAB_DEVICE_HANDLE(VkRenderPass, vkDestroyRenderPass, VK_OBJECT_TYPE_RENDER_PASS)
SHADELAB_DEVICE_HANDLE(VkFramebuffer, vkDestroyFramebuffer, VK_OBJECT_TYPE_FRAMEBUFFER)

#undef SHADELAB_DEVICE_HANDLE

// Handles freed with their pool: named for debugging, never owned by Unique.
template <>
struct HandleTraits<VkDescriptorSet> {
    static constexpr VkObjectType kObjectType = VK_OBJECT_TYPE_DESCRIPTOR_SET;
};
template <>
struct HandleTraits<VkCommandBuffer> {
    static constexpr VkObjectType kObjectType = VK_OBJECT_TYPE_COMMAND_BUFFER;
};

// A move-only owner of one device-level Vulkan handle. Declare members in creation order:
// C++ destroys them in reverse, which is the order Vulkan requires.
template <typename T>
class Unique {
  public:
    Unique() = default;
    Unique(VkDevice device, T handle) : device_(device), handle_(handle) {
        if (handle_ != VK_NULL_HANDLE) {
            liveObjectCount().fetch_add(1, std::memory_order_relaxed);
        }
    }
    Unique(const Unique&) = delete;
    Unique& operator=(const Unique&) = delete;
    Unique(Unique&& other) noexcept
        : device_(other.device_), handle_(std::exchange(other.handle_, VK_NULL_HANDLE)) {}
    Unique& operator=(Unique&& other) noexcept {
        if (this != &other) {
            reset();
            device_ = other.device_;
            handle_ = std::exchange(other.handle_, VK_NULL_HANDLE);
        }
        return *this;
    }
    ~Unique() { reset(); }

    void reset() {
        if (handle_ != VK_NULL_HANDLE) {
            HandleTraits<T>::destroy(device_, handle_);
            handle_ = VK_NULL_HANDLE;
            liveObjectCount().fetch_sub(1, std::memory_order_relaxed);
        }
    }

    T get() const { return handle_; }
    operator T() const { return handle_; }  // NOLINT: handles pass straight into Vulkan calls
    explicit operator bool() const { return handle_ != VK_NULL_HANDLE; }

  private:
    VkDevice device_ = VK_NULL_HANDLE;
    T handle_ = VK_NULL_HANDLE;
};

}  // namespace shadelab::vk
