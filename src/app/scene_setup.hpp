#pragma once

#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace shadelab {

// Loads the OBJ at `path`, or the built-in material-test scene when `path` is empty.
Scene loadSceneOrBuiltin(const std::string& path);

// Scene ambient light c_ambient used unless --ambient says otherwise.
inline constexpr float kDefaultAmbient = 0.02f;

}  // namespace shadelab
