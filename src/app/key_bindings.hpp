#pragma once

#include <string_view>
#include <vector>

namespace shadelab {

// Every key of the viewer, for the help overlay; the README's controls table lists the same
// (a test keeps the two in step).
struct KeyBinding {
    std::string_view keys;
    std::string_view action;
};

const std::vector<KeyBinding>& keyBindings();

}  // namespace shadelab
