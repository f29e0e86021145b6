#pragma once

#include <glm/glm.hpp>

#include "scene/scene.hpp"

namespace shadelab {

// What the fly camera reads from the input devices in one frame.
struct CameraControls {
    float forward = 0.0f;  // +1 W, -1 S
    float right = 0.0f;    // +1 D, -1 A
    float up = 0.0f;       // +1 E, -1 Q
    bool fast = false;     // Shift
    bool slow = false;     // Ctrl
    glm::vec2 look{0.0f};  // mouse motion in pixels while mouse-look is on
};

// A first-person camera: yaw about world +Y, pitch about the camera's right axis. Motion is
// speed times real elapsed time, so it does not depend on the frame rate.
class FlyCamera {
  public:
    static constexpr float kFastFactor = 5.0f;
    static constexpr float kSlowFactor = 0.2f;
    static constexpr float kLookRadiansPerPixel = 0.0025f;

    FlyCamera() = default;

    // Places the camera at `position` looking at `target`.
    void lookAt(const glm::vec3& position, const glm::vec3& target);
    // A view of the whole of `bounds`, from the front and above, for a vertical field of view.
    void frame(const Bounds& bounds, float fovYRadians);

    void update(const CameraControls& controls, float seconds);

    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;
    glm::vec3 forward() const;
    glm::vec3 rightVector() const;

    glm::vec3 position{0.0f, 0.0f, 5.0f};
    float yaw = 0.0f;    // radians; 0 looks along -Z
    float pitch = 0.0f;  // radians, clamped to +-89 degrees
    float fovY = glm::radians(50.0f);
    float nearPlane = 0.05f;
    float farPlane = 500.0f;
    float speed = 3.0f;  // world units per second
};

// Model-viewer controls on top of the fly camera: left-drag orbits the camera around a
// target, the wheel zooms towards it, middle-drag (or Shift+left-drag) pans camera and target
// together. The camera's position and orientation stay the one state the renderer reads; the
// orbit adds the target, at `distance` straight ahead, so fly motion (WASD, mouse-look) moves
// the target along (follow()). Zoom and pan scale with the distance, so scenes in metres and
// in millimetres feel the same.
class OrbitControl {
  public:
    static constexpr float kRadiansPerPixel = 0.005f;
    static constexpr float kZoomPerStep = 0.85f;  // distance factor per wheel step (in)

    // Targets `point` (at load: the scene's centre, or --camera-target) from where the camera
    // is, turning it to look there; `bounds` sets how close zooming may get.
    void reset(FlyCamera& camera, const Bounds& bounds, const glm::vec3& point);
    // Frames the whole of `bounds` again (key F): the camera as at load, the target its centre.
    void frameAll(FlyCamera& camera, const Bounds& bounds);
    // Turns the camera around the target by a mouse motion in pixels (right: to the right,
    // down: from above); the target stays in the centre of the view.
    void orbit(FlyCamera& camera, const glm::vec2& pixels) const;
    // Moves the camera towards the target (steps > 0) or away, by kZoomPerStep per step.
    void zoom(FlyCamera& camera, float steps);
    // Moves camera and target so that the point under the cursor follows it, for a view
    // `viewportHeight` pixels high.
    void pan(FlyCamera& camera, const glm::vec2& pixels, float viewportHeight);
    // After fly motion: the target is again `distance` ahead of the camera.
    void follow(const FlyCamera& camera);

    glm::vec3 target{0.0f};
    float distance = 5.0f;
    float minDistance = 1e-4f;  // zoom stops here (a fraction of the scene's size)
};

}  // namespace shadelab
