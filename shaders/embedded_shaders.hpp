#pragma once

#include <cstdint>
#include <span>

namespace shadelab::shaders {

// How the scene's fragment shaders index the texture array: with the per-draw index
// (shaderSampledImageArrayDynamicIndexing), or through a switch over constant indices.
enum class TextureIndexing { Dynamic, Constant };

// SPIR-V of each shader stage, compiled at build time and linked into the binary.
std::span<const std::uint32_t> blinnPhongVert();
std::span<const std::uint32_t> blinnPhongFrag(TextureIndexing indexing);
std::span<const std::uint32_t> pbrVert();
std::span<const std::uint32_t> pbrFrag(TextureIndexing indexing);
std::span<const std::uint32_t> fullscreenVert();
std::span<const std::uint32_t> outputFrag();
std::span<const std::uint32_t> lightMarkerVert();
std::span<const std::uint32_t> lightMarkerFrag();

}  // namespace shadelab::shaders
