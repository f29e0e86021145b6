#pragma once

#include <cstdint>
#include <span>

#include "scene/scene.hpp"

namespace shadelab {

// Fills Vertex::tangent of the vertices the triangles `indices` use, from positions, normals and
// texture coordinates, in the convention glTF's TANGENT has (and MikkTSpace produces for files
// whose V runs upwards, as glTF exporters write them): xyz is the unit tangent along +u,
// orthogonal to the normal, and the bitangent cross(normal, tangent) * w points along -v (up the
// image, since v = 0 is its top row). Mirrored texture coordinates give w = -1.
//
// Not the MikkTSpace library itself (Debian has none): each triangle's tangent and bitangent
// (from its UV gradients, unnormalised, so larger triangles weigh more) are summed per vertex,
// the tangent is made orthogonal to the normal (Gram-Schmidt) and w is the sign of the summed
// bitangent against cross(normal, tangent). Vertices are not split where the handedness of
// their triangles differs; glTF and OBJ exporters already split vertices along UV seams.
// Vertices whose triangles have no UV area get any unit tangent orthogonal to the normal, w = 1.
void generateTangents(std::span<Vertex> vertices, std::span<const std::uint32_t> indices);

}  // namespace shadelab
