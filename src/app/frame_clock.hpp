#pragma once

#include <algorithm>

namespace shadelab {

// How far one viewer frame moves the camera and the animation, given the real time since the
// previous frame.
struct FrameStep {
    float cameraSeconds = 0.0f;     // at most kMaxCameraStepSeconds
    double animationSeconds = 0.0;  // the real time, uncapped
};

// Camera motion is capped: after a stall (a window drag, a breakpoint, a slow scene load) with a
// movement key held, the camera would otherwise jump by seconds' worth of flight in one frame.
// The animation clock is not: the lights' positions are a pure function of its time, so a long
// step is only a longer step, and lights keep their real-time speed at any frame rate (also
// below 4 frames per second, where a cap would slow them).
inline constexpr float kMaxCameraStepSeconds = 0.25f;

inline FrameStep frameStep(double realSeconds) {
    const double seconds = std::max(realSeconds, 0.0);
    return {float(std::min(seconds, double(kMaxCameraStepSeconds))), seconds};
}

}  // namespace shadelab
