#pragma once

#include "scene/scene.hpp"

namespace shadelab {

// OBJ's map_Bump / bump names either a tangent-space normal map or a height map. An image is
// taken for a normal map when it is not grey (some texel has r, g, b differing by more than
// 2/255) and at least 90% of its texels decode, as n = 2 rgb - 1, to vectors of length 0.8 to
// 1.2 with z > 0 (pointing out of the surface), as every normal map's texels do. Anything else
// (grey images above all) is a height map.
bool looksLikeNormalMap(const TextureImage& image);

// Replaces a height map (height h in [0, 1] from the mean of r, g and b) by the 8-bit normal
// map of its slopes: with central differences over neighbouring texels (wrapping at the
// edges), a height step of 1 across one texel is a slope of `scale` (MTL's -bm):
// n = normalize(-scale dh/dx, -scale dh/dy, 1), x to the right (+u) and y up the image (-v).
void heightToNormalMap(TextureImage& image, float scale);

}  // namespace shadelab
