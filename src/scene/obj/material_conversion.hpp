#pragma once

#include <string>
#include <vector>

#include <tiny_obj_loader.h>

#include "scene/obj/mtl_text_check.hpp"
#include "scene/obj/mtl_textures.hpp"
#include "scene/scene.hpp"

namespace shadelab {

// Maps a parsed MTL material onto the shading models' parameters: Kd -> diffuse, Ks -> specular,
// Ke -> emissive, Pm -> metalness, and shininess from Pr, else Ns, else the default. `info` says
// which keys the text actually set (tinyobjloader cannot tell "Pr 0" from no Pr) and where.
// Finite but out-of-range values are clamped, with one warning per material and key, named
// "<mtlLabel>:<line>: material '<name>': ...". d (or Tr) -> opacity, and alphaMode Blend where
// opacity < 1 or map_d is given. Texture maps (map_Kd, map_Ks, map_Ke, map_Pr, map_Pm, map_d,
// norm, map_Bump / bump) go into `textures` when `folders` says where their files are (MTL
// text from memory has none: its texture lines are ignored). OBJ materials are double-sided.
Material convertMaterial(const tinyobj::material_t& parsed, const MtlMaterialInfo& info,
                         const std::string& mtlLabel, std::vector<std::string>& warnings,
                         MtlTextureSet* textures = nullptr,
                         const MtlTextureFolders* folders = nullptr);

}  // namespace shadelab
