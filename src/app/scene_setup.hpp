#pragma once

#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace shadelab {

// Loads the OBJ at `path`, or the built-in material-test scene when `path` is empty. Throws
// UserError for models that cannot be rendered, including coordinates beyond 1e16 units.
Scene loadSceneOrBuiltin(const std::string& path);

// Scene ambient light c_ambient used unless --ambient says otherwise.
inline constexpr float kDefaultAmbient = 0.02f;

}  // namespace shadelab
