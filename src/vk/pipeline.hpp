#pragma once

#include <volk.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "vk/handles.hpp"

namespace shadelab::vk {

class Context;

Unique<VkShaderModule> createShaderModule(const Context& context,
                                          std::span<const std::uint32_t> spirv,
                                          const std::string& name);

struct GraphicsPipelineDesc {
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkShaderModule vertexShader = VK_NULL_HANDLE;
    VkShaderModule fragmentShader = VK_NULL_HANDLE;
    // Fragment-stage specialization constants: constant_id i gets value i of this list.
    std::vector<std::uint32_t> fragmentConstants;
    // The vertex layout, as the caller's vertex type defines it; empty for passes that
    // generate their vertices (fullscreen triangles).
    std::vector<VkVertexInputBindingDescription> vertexBindings;
    std::vector<VkVertexInputAttributeDescription> vertexAttributes;
    // Straight-alpha blending over the colour target (src a, 1 - src a), with depth test but
    // no depth writes: for transparent surfaces drawn after the opaque ones.
    bool alphaBlend = false;
    // The cull mode is set per draw (vkCmdSetCullMode); else nothing is culled.
    bool dynamicCullMode = false;
    VkFormat colorFormat = VK_FORMAT_UNDEFINED;
    // Further colour attachments (locations 1, 2, ...), written without blending.
    std::vector<VkFormat> extraColorFormats;
    VkFormat depthFormat = VK_FORMAT_UNDEFINED;  // UNDEFINED: no depth attachment
    bool depthTest = true;  // false: neither tests nor writes depth (a background pass)
    // With depthTest: the test, and whether passing fragments write their depth (never
    // with alphaBlend).
    VkCompareOp depthCompare = VK_COMPARE_OP_LESS;
    bool depthWrite = true;
    // Samples per pixel of the attachments (MSAA). Shading stays once per pixel and
    // primitive: no sample shading, so fully covered pixels shade exactly as without MSAA.
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
};

// A pipeline for dynamic rendering with dynamic viewport and scissor.
Unique<VkPipeline> createGraphicsPipeline(const Context& context, VkPipelineCache cache,
                                          const GraphicsPipelineDesc& desc,
                                          const std::string& name);

// A compute pipeline; specialization constant i gets value i of `constants`.
Unique<VkPipeline> createComputePipeline(const Context& context, VkPipelineCache cache,
                                         VkPipelineLayout layout, VkShaderModule shader,
                                         const std::vector<std::uint32_t>& constants,
                                         const std::string& name);

}  // namespace shadelab::vk
