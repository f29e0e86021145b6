#pragma once

#include <cstdint>
#include <span>

namespace shadelab::shaders {

// SPIR-V of each shader stage, compiled at build time and linked into the binary.
std::span<const std::uint32_t> blinnPhongVert();
std::span<const std::uint32_t> blinnPhongFrag();
std::span<const std::uint32_t> pbrVert();
std::span<const std::uint32_t> pbrFrag();
std::span<const std::uint32_t> fullscreenVert();
std::span<const std::uint32_t> outputFrag();
std::span<const std::uint32_t> lightMarkerVert();
std::span<const std::uint32_t> lightMarkerFrag();
std::span<const std::uint32_t> skyboxFrag();
std::span<const std::uint32_t> environmentPrefilterComp();
std::span<const std::uint32_t> environmentIrradianceComp();
std::span<const std::uint32_t> albedoLutComp();

}  // namespace shadelab::shaders
