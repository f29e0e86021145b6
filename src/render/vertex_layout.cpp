#include "render/vertex_layout.hpp"

#include <cstddef>

#include "scene/scene.hpp"
#include "shared/gpu_types.h"

namespace shadelab {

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
