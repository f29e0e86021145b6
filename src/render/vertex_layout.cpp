#include "render/vertex_layout.hpp"

#include <cstddef>

#include "scene/scene.hpp"
#include "shared/gpu_types.h"

namespace shadelab {

// The deferred pass reads vertices as floats (SL_VERTEX_*).
static_assert(sizeof(Vertex) == SL_VERTEX_FLOATS * sizeof(float));
static_assert(offsetof(Vertex, position) == SL_VERTEX_POSITION * sizeof(float));
static_assert(offsetof(Vertex, normal) == SL_VERTEX_NORMAL * sizeof(float));
static_assert(offsetof(Vertex, uv) == SL_VERTEX_UV * sizeof(float));
static_assert(offsetof(Vertex, tangent) == SL_VERTEX_TANGENT * sizeof(float));
static_assert(offsetof(Vertex, color) == SL_VERTEX_COLOR * sizeof(float));

std::uint32_t meshVertexStride() {
    return sizeof(Vertex);
}

std::vector<VkVertexInputAttributeDescription> meshVertexAttributes() {
    return {
        {SL_ATTRIBUTE_POSITION, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
        {SL_ATTRIBUTE_NORMAL, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
        {SL_ATTRIBUTE_UV, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, uv)},
        {SL_ATTRIBUTE_TANGENT, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(Vertex, tangent)},
        {SL_ATTRIBUTE_COLOR, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(Vertex, color)},
    };
}

}  // namespace shadelab
