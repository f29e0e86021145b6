#pragma once

#include <volk.h>

#include <cstdint>
#include <vector>

namespace shadelab {

// How shadelab::Vertex is read by the scene pass's vertex stage (SL_ATTRIBUTE_*): one
// interleaved binding.
std::uint32_t meshVertexStride();
std::vector<VkVertexInputAttributeDescription> meshVertexAttributes();

}  // namespace shadelab
