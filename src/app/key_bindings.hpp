#pragma once

#include <string_view>
#include <vector>

namespace shadelab {

// What a key press asks the viewer to do.
enum class KeyCommand {
    None,
    Quit,
    FrameModel,
    CycleModel,
    CycleView,
    CycleNdf,
    CycleMasking,
    CycleDiffuse,
    ToggleMultiscatter,
    SetLightCount,  // 1 ... 9: the key's digit
    ToggleAnimation,
    ToggleMarkers,
    ToggleSplit,
    TogglePanel,
    ToggleHelp,
    Screenshot,
    PrintCamera,
};

// One GLFW key and the command its press gives.
struct KeyPress {
    int key;
    KeyCommand command;
};

// Every key of the viewer, defined once: the help overlay and the README's controls table
// show `keys` and `action` (a test keeps the README in step), and the viewer's input handler
// maps a press through `presses`. Held keys and mouse buttons (camera motion, mouse-look)
// have no presses: the handler polls them each frame.
struct KeyBinding {
    std::string_view keys;
    std::string_view action;
    std::vector<KeyPress> presses;
};

const std::vector<KeyBinding>& keyBindings();
// The command a press of `key` (a GLFW key code) gives; KeyCommand::None for no binding.
KeyCommand commandForKey(int key);

}  // namespace shadelab
