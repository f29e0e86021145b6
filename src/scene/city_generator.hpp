#pragma once

#include <cstddef>

#include "scene/materialtest.hpp"

namespace shadelab {

// A large benchmark scene: a city of box-shaped buildings, some with domes (UV spheres, for
// curved surfaces and smooth normals), on a ground plane, with `materials` materials of varied
// colour, shininess and metalness. It has at least `triangles` triangles (within one building
// of it) and is deterministic. Not committed: `shadelab generate-city` writes it on demand.
GeneratedModel generateCity(std::size_t triangles, std::size_t materials);

inline constexpr const char* kCityName = "city";

}  // namespace shadelab
