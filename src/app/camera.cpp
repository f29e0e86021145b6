#include "app/camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace shadelab {

namespace {
constexpr float kMaxPitch = glm::radians(89.0f);
}

glm::vec3 FlyCamera::forward() const {
    return {std::cos(pitch) * std::sin(yaw), std::sin(pitch), -std::cos(pitch) * std::cos(yaw)};
}

glm::vec3 FlyCamera::rightVector() const {
    return {std::cos(yaw), 0.0f, std::sin(yaw)};
}

void FlyCamera::lookAt(const glm::vec3& eye, const glm::vec3& target) {
    position = eye;
    const glm::vec3 direction = target - eye;
    const float length = glm::length(direction);
    if (length <= 0.0f) {
        return;  // keep the current orientation
    }
    const glm::vec3 d = direction / length;
    pitch = std::clamp(std::asin(std::clamp(d.y, -1.0f, 1.0f)), -kMaxPitch, kMaxPitch);
    yaw = std::atan2(d.x, -d.z);
}

void FlyCamera::frame(const Bounds& bounds, float fovYRadians) {
    fovY = fovYRadians;
    const float radius = std::max(0.5f * glm::length(bounds.size()), 1e-3f);
    // Close enough that a wide window is filled; the bounding sphere's top and bottom may
    // be cut off, but a flat scene like the material test fills the view.
    const float distance = 0.8f * radius / std::tan(0.5f * fovYRadians);
    const glm::vec3 direction = glm::normalize(glm::vec3(0.0f, 0.55f, 1.0f));
    lookAt(bounds.center() + direction * distance, bounds.center());
    // Near/far leave room to fly in close and back out; a 32-bit float depth buffer keeps
    // enough precision over this 1:2000 range.
    nearPlane = 0.005f * distance;
    farPlane = 10.0f * distance;
    speed = std::max(radius * 0.5f, 0.01f);
}

void FlyCamera::update(const CameraControls& controls, float seconds) {
    yaw += controls.look.x * kLookRadiansPerPixel;
    pitch = std::clamp(pitch - controls.look.y * kLookRadiansPerPixel, -kMaxPitch, kMaxPitch);
    float factor = 1.0f;
    if (controls.fast) {
        factor *= kFastFactor;
    }
    if (controls.slow) {
        factor *= kSlowFactor;
    }
    const glm::vec3 motion = controls.forward * forward() + controls.right * rightVector() +
                             controls.up * glm::vec3(0.0f, 1.0f, 0.0f);
    position += motion * (speed * factor * seconds);
}

glm::mat4 FlyCamera::view() const {
    // The rotation comes from the forward vector itself, then the translation is applied: the
    // shorter lookAt(position, position + forward) rounds the direction away once the position
    // is large (beyond about 1e6 units a float cannot hold position + forward precisely), and
    // the view turned off the scene or NaN.
    const glm::mat4 rotation = glm::lookAt(glm::vec3(0.0f), forward(), glm::vec3(0.0f, 1.0f, 0.0f));
    return glm::translate(rotation, -position);
}

glm::mat4 FlyCamera::projection(float aspect) const {
    return glm::perspective(fovY, aspect, nearPlane, farPlane);
}

void OrbitControl::reset(FlyCamera& camera, const Bounds& bounds, const glm::vec3& point) {
    target = point;
    distance = std::max(glm::length(camera.position - target), 1e-6f);
    minDistance = std::max(1e-3f * glm::length(bounds.size()), 1e-6f);
    camera.lookAt(camera.position, target);
}

void OrbitControl::frameAll(FlyCamera& camera, const Bounds& bounds) {
    camera.frame(bounds, camera.fovY);
    reset(camera, bounds, bounds.center());
}

void OrbitControl::orbit(FlyCamera& camera, const glm::vec2& pixels) const {
    camera.yaw += pixels.x * kRadiansPerPixel;
    camera.pitch = std::clamp(camera.pitch - pixels.y * kRadiansPerPixel, -kMaxPitch, kMaxPitch);
    // Dragging right moves the camera to the left around the target, so the model turns
    // with the mouse; the camera keeps looking at the target.
    camera.position = target - camera.forward() * distance;
}

void OrbitControl::zoom(FlyCamera& camera, float steps) {
    distance = std::max(distance * std::pow(kZoomPerStep, steps), minDistance);
    camera.position = target - camera.forward() * distance;
}

void OrbitControl::pan(FlyCamera& camera, const glm::vec2& pixels, float viewportHeight) {
    // World units per pixel at the target's depth.
    const float scale =
        2.0f * distance * std::tan(0.5f * camera.fovY) / std::max(viewportHeight, 1.0f);
    const glm::vec3 right = camera.rightVector();
    const glm::vec3 up = glm::cross(right, camera.forward());
    const glm::vec3 shift = (-pixels.x * right + pixels.y * up) * scale;
    target += shift;
    camera.position += shift;
}

void OrbitControl::follow(const FlyCamera& camera) {
    target = camera.position + camera.forward() * distance;
}

}  // namespace shadelab
