#pragma once

#include <string>
#include <vector>

#include "render/frame_input.hpp"
#include "scene/scene.hpp"

namespace shadelab {

// Loads the OBJ at `path`, or the built-in material-test scene when `path` is empty.
Scene loadSceneOrBuiltin(const std::string& path);

// The spec's light: at [0, 9.3, -3] with colour [1, 1, 0.8].
PointLight specLight();

// Scene ambient light c_ambient used unless --ambient says otherwise.
inline constexpr float kDefaultAmbient = 0.02f;

}  // namespace shadelab
