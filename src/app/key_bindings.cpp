#include "app/key_bindings.hpp"

#include <GLFW/glfw3.h>

namespace shadelab {

const std::vector<KeyBinding>& keyBindings() {
    using enum KeyCommand;
    static const std::vector<KeyBinding> bindings = {
        {"W / A / S / D", "move forward / left / back / right", {}},
        {"E / Q", "move up / down", {}},
        {"Shift / Ctrl (held)", "move 5x faster / 5x slower", {}},
        {"right mouse button", "toggle mouse-look", {}},
        {"left drag",
         "orbit around the target (the scene's centre at load; near the split divider: drag it)",
         {}},
        {"mouse wheel",
         "zoom towards / away from the target (in steps proportional to its distance)",
         {}},
        {"middle drag / Shift+left drag", "pan camera and target", {}},
        {"F", "frame the whole model again (target: its centre)", {{GLFW_KEY_F, FrameModel}}},
        {"M / Shift+M",
         "next / previous shading model (blinn-phong, pbr, pbr-custom)",
         {{GLFW_KEY_M, CycleModel}}},
        {"V / Shift+V",
         "next / previous debug view of the current model",
         {{GLFW_KEY_V, CycleView}}},
        {"N / G / B (Shift: backwards)",
         "pbr-custom's NDF / masking term / diffuse term (switches to pbr-custom)",
         {{GLFW_KEY_N, CycleNdf}, {GLFW_KEY_G, CycleMasking}, {GLFW_KEY_B, CycleDiffuse}}},
        {"K",
         "pbr-custom's multiple-scattering compensation on / off (switches to pbr-custom)",
         {{GLFW_KEY_K, ToggleMultiscatter}}},
        {"1 ... 9",
         "number of active lights",
         {{GLFW_KEY_1, SetLightCount},
          {GLFW_KEY_2, SetLightCount},
          {GLFW_KEY_3, SetLightCount},
          {GLFW_KEY_4, SetLightCount},
          {GLFW_KEY_5, SetLightCount},
          {GLFW_KEY_6, SetLightCount},
          {GLFW_KEY_7, SetLightCount},
          {GLFW_KEY_8, SetLightCount},
          {GLFW_KEY_9, SetLightCount}}},
        {"Space", "start / stop the light animation", {{GLFW_KEY_SPACE, ToggleAnimation}}},
        {"L", "light markers on / off", {{GLFW_KEY_L, ToggleMarkers}}},
        {"X",
         "A/B split view on / off (drag the divider with the left mouse button)",
         {{GLFW_KEY_X, ToggleSplit}}},
        {"F1", "control panel on / off", {{GLFW_KEY_F1, TogglePanel}}},
        {"H", "help overlay listing every key, on / off", {{GLFW_KEY_H, ToggleHelp}}},
        {"F12",
         "screenshot of the scene as PNG (Shift+F12: also a linear PFM; Ctrl+F12: the "
         "window with the panel)",
         {{GLFW_KEY_F12, Screenshot}}},
        {"C",
         "print the camera as --camera-pos ... --camera-target ...",
         {{GLFW_KEY_C, PrintCamera}}},
        {"Escape", "quit", {{GLFW_KEY_ESCAPE, Quit}}},
    };
    return bindings;
}

KeyCommand commandForKey(int key) {
    for (const KeyBinding& binding : keyBindings()) {
        for (const KeyPress& press : binding.presses) {
            if (press.key == key) {
                return press.command;
            }
        }
    }
    return KeyCommand::None;
}

}  // namespace shadelab
