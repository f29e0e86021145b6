#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "render/gpu_timer.hpp"

namespace shadelab {

class Session;

// Frame timings the panel shows, smoothed over recent frames.
struct ViewerStats {
    double frameMs = 0.0;  // CPU time from one frame to the next
    std::optional<GpuFrameTimes> gpu;
    std::array<float, 120> frameHistory{};  // ms, oldest first
};

// What the panel asks the viewer to do that the session cannot do itself.
struct PanelRequests {
    std::optional<std::string> loadScene;  // a path typed into the panel
    bool rebuildEnvironment = false;       // its kind, colour or sun changed
};

struct PanelState {
    bool visible = true;
    bool help = false;
    char loadPath[1024] = {};
    std::string loadError;                  // shown in red until the next successful load
    std::string environmentError;           // why the last environment change failed
    std::string shaderDir;                  // --shader-dir, empty without it
    std::vector<std::string> shaderErrors;  // of the last shader compile that failed
    // The MSAA sample counts the device supports (the viewer fills it in).
    std::vector<std::uint32_t> msaaChoices{1};
};

// The control panel: shading model, each PBR term, view, split view, lights (count, colours,
// animation), ambient light, anti-aliasing, exposure and tone mapping, camera, scene
// statistics and timings.
PanelRequests drawControlPanel(Session& session, const ViewerStats& stats, PanelState& state);

// The help overlay: every key binding.
void drawHelpOverlay(PanelState& state);

}  // namespace shadelab
