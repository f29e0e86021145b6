#pragma once

#include <string>
#include <string_view>

#include "scene/scene.hpp"

namespace shadelab::fuzz {

// A fuzz input is "OBJ text", a NUL byte, then "MTL text" (everything after the first NUL;
// without one the MTL part is empty). NUL is the separator because the OBJ check rejects any
// NUL byte before tinyobjloader sees the text, so keeping it out of the OBJ part loses nothing
// that reaches the parser; later NULs still reach the MTL check.
struct ObjFuzzInput {
    std::string_view obj;
    std::string_view mtl;
};
ObjFuzzInput splitObjFuzzInput(std::string_view data);

// The name the fuzz cases load under: messages start with "fuzz:" or "fuzz.mtl:".
inline constexpr const char* kFuzzLabel = "fuzz";

struct ObjFuzzResult {
    bool loaded = false;    // a Scene came back; otherwise a UserError was thrown
    std::string error;      // the UserError's message when !loaded
    std::string violation;  // empty when the loader kept its contract, else what it broke
};

// Loads one fuzz input with loadObjFromText and checks the loader's contract: either a
// UserError whose message is one non-empty line naming the model, or a Scene that everything
// downstream (upload, camera framing, shading) can use as is. Exceptions other than UserError
// are bugs and propagate.
ObjFuzzResult runObjFuzzCase(std::string_view data);

// The first broken invariant of a loaded scene, or "" when there is none. Warnings must name
// the model as the OBJ cases do, or, with `warningPrefix`, start with it.
std::string sceneViolation(const Scene& scene, std::string_view warningPrefix = {});

}  // namespace shadelab::fuzz
