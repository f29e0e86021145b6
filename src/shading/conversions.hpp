#pragma once

#include "scene/scene.hpp"
#include "shading/types.hpp"

// A scene's float material in the reference's double-precision terms, for the GPU-vs-reference
// tests and the albedo tables.
namespace shadelab::reference {

MaterialParams toReference(const Material& material);

}  // namespace shadelab::reference
