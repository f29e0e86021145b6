#pragma once

#include <cstdint>
#include <span>

#include "shader_modules.hpp"

namespace shadelab::shaders {

// SPIR-V of a row of kShaderModules, compiled at build time and linked into the binary.
std::span<const std::uint32_t> embeddedSpirv(ShaderId id);

}  // namespace shadelab::shaders
