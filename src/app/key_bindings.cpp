#include "app/key_bindings.hpp"

namespace shadelab {

const std::vector<KeyBinding>& keyBindings() {
    static const std::vector<KeyBinding> bindings = {
        {"W / A / S / D", "move forward / left / back / right"},
        {"E / Q", "move up / down"},
        {"Shift / Ctrl (held)", "move 5x faster / 5x slower"},
        {"right mouse button", "toggle mouse-look"},
        {"left drag",
         "orbit around the target (the scene's centre at load; near the split divider: drag it)"},
        {"mouse wheel",
         "zoom towards / away from the target (in steps proportional to its distance)"},
        {"middle drag / Shift+left drag", "pan camera and target"},
        {"F", "frame the whole model again (target: its centre)"},
        {"M / Shift+M", "next / previous shading model (blinn-phong, pbr, pbr-custom)"},
        {"V / Shift+V", "next / previous debug view of the current model"},
        {"N / G / B (Shift: backwards)",
         "pbr-custom's NDF / masking term / diffuse term (switches to pbr-custom)"},
        {"1 ... 9", "number of active lights"},
        {"Space", "start / stop the light animation"},
        {"L", "light markers on / off"},
        {"X", "A/B split view on / off (drag the divider with the left mouse button)"},
        {"F1", "control panel on / off"},
        {"H", "help overlay listing every key, on / off"},
        {"F12",
         "screenshot of the scene as PNG (Shift+F12: also a linear PFM; Ctrl+F12: the "
         "window with the panel)"},
        {"C", "print the camera as --camera-pos ... --camera-target ..."},
        {"Escape", "quit"},
    };
    return bindings;
}

}  // namespace shadelab
