#pragma once

#include "scene/scene.hpp"

namespace shadelab {

// Prepares a loaded mesh for the GPU with meshoptimizer, in time linear in the mesh:
// merges bitwise-identical vertices (files often repeat a position/normal pair under
// different indices), orders each draw's triangles for the post-transform vertex cache, and
// orders vertices by first use so vertex fetches stay local. The rendered image is unchanged:
// only the order of triangles within a draw and of vertices in the buffer move.
void optimizeForGpu(Scene& scene);

}  // namespace shadelab
