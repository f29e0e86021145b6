#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "scene/scene.hpp"

namespace shadelab {

// Loads an OBJ file and the MTL files it names. Throws UserError with one line:
// "<path>:<line>: <what is wrong>" (line where known) for anything that is not a usable model.
// Non-fatal problems end up in Scene::warnings, one line each; nothing is printed.
Scene loadObjFile(const std::filesystem::path& path);
// The same, for the file's contents already read (the mesh cache has hashed them).
Scene loadObjFileText(const std::filesystem::path& path, std::string_view text);

// Same, from memory (the built-in scene): `mtlText` is the material library; mtllib lines in
// objText are ignored. `label` names the model in messages and becomes Scene::name; problems in
// the material text are reported as "<label>.mtl:<line>: ...".
Scene loadObjFromText(std::string_view objText, std::string_view mtlText, const std::string& label);

}  // namespace shadelab
