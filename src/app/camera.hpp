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

}  // namespace shadelab
