#pragma once

#include <volk.h>

#include <cstddef>
#include <cstdint>
#include <string>

#include "vk/handles.hpp"

namespace shadelab::vk {

class Context;

// A buffer with its own memory allocation. Scenes here have a handful of buffers, far
// below maxMemoryAllocationCount, so a general sub-allocator would buy nothing.
struct Buffer {
    Unique<VkDeviceMemory> memory;  // declared first: freed after the buffer is destroyed
    Unique<VkBuffer> buffer;
    VkDeviceSize size = 0;
    void* mapped = nullptr;  // persistently mapped when host-visible, else null

    VkBuffer get() const { return buffer.get(); }
};

struct Image {
    Unique<VkDeviceMemory> memory;
    Unique<VkImage> image;
    Unique<VkImageView> view;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkExtent2D extent{};
    std::uint32_t mipLevels = 1;

    VkImage get() const { return image.get(); }
};

enum class MemoryUse {
    DeviceLocal,   // filled by a transfer from a staging buffer
    HostUpload,    // written by the CPU every frame (host-visible, coherent, mapped)
    HostReadback,  // read by the CPU after a copy (host-visible, mapped; cached if possible)
};

Buffer createBuffer(const Context& context, VkDeviceSize size, VkBufferUsageFlags usage,
                    MemoryUse use, const std::string& name);

// `mipLevels` and `layers` above 1 give a mip chain and a 2D-array view of every layer;
// `samples` above 1 a multisampled image (one level, one layer).
Image createImage(const Context& context, VkExtent2D extent, VkFormat format,
                  VkImageUsageFlags usage, VkImageAspectFlags aspect, const std::string& name,
                  std::uint32_t mipLevels = 1, std::uint32_t layers = 1,
                  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);

// Makes CPU writes to a non-coherent mapped range visible, or GPU writes readable
// (both are no-ops on coherent memory, which is what HostUpload picks).
void invalidate(const Context& context, const Buffer& buffer);

}  // namespace shadelab::vk
