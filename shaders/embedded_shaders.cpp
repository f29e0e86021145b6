// Embeds the SPIR-V that glslc wrote as C initializer lists (-mfmt=c) at build time.
#include "embedded_shaders.hpp"

#include <iterator>

namespace shadelab::shaders {

namespace {
// Written by the build from kShaderModules: kEmbeddedSpirv, one entry per row, in table order.
#include "embedded_shader_list.inc"

static_assert(std::size(kEmbeddedSpirv) == kShaderModuleCount,
              "the build's list of embedded shaders must be generated from kShaderModules");
}  // namespace

std::span<const std::uint32_t> embeddedSpirv(ShaderId id) {
    return kEmbeddedSpirv[id.index];
}

}  // namespace shadelab::shaders
