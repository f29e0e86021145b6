#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "scene/scene.hpp"

namespace shadelab {

// Welds vertices by exact position: result[v] is the same for every vertex at v's position
// (loaders split vertices at normal and UV seams, so indices alone do not tell which triangles
// share a corner). -0 and +0 weld. Time O(V log V).
std::vector<std::uint32_t> weldByPosition(std::span<const Vertex> vertices);

// True if the triangles `indices` (into the vertices that `welded` was made from) form closed,
// consistently oriented, outward-facing surfaces: every edge, between welded positions, is used
// by exactly two triangles, once in each direction; no triangle has zero area or a repeated
// position; and each edge-connected component encloses a positive signed volume with
// counter-clockwise front faces. Seen from outside such surfaces, only front faces can be
// visible, so culling back faces cannot change the image. (A component that passes through
// itself inside-out would fool the volume test; loaders do not produce those on purpose.)
bool formsClosedOutwardSurfaces(std::span<const Vertex> vertices,
                                std::span<const std::uint32_t> welded,
                                std::span<const std::uint32_t> indices);

// Sets DrawRange::closed for every draw of the scene. Linear-logarithmic in the index count.
void markClosedDraws(Scene& scene);

}  // namespace shadelab
