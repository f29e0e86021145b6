#pragma once

#include <cstddef>
#include <vector>

#include "render/frame_input.hpp"
#include "scene/scene.hpp"

namespace shadelab {

// The scene's point lights and their animation.
//
// Placement: light 0 is the spec's light, [0, 9.3, -3] with colour [1, 1, 0.8], wherever it
// lies outside the model's bounds (for the material test and models of its size); for a model
// whose bounds contain that point it moves straight up above the bounds. Lights 1-8 stand on a
// ring around the bounds' vertical axis, 10% outside the bounds horizontally and above their
// top, alternating between two heights, each with a distinct colour. Lights 9 and beyond
// (headless --lights up to 1024) are spread over the upper half of a sphere enclosing the
// bounds (a Fibonacci spiral), with hues spaced by the golden angle.
//
// Animation: every light orbits the vertical axis through the bounds' centre (the world Y
// axis for models centred on the origin, like the spec's), keeping its height and its
// distance from the axis, counter-clockwise seen from above, at kAngularSpeed radians per
// second. A light's phase is simply its starting angle. Positions are a function of the
// animation time alone, so any sequence of frame steps with the same total time gives the
// same positions.
class LightRig {
  public:
    static constexpr double kAngularSpeed = 0.5;  // radians per second: one orbit in 12.6 s
    static constexpr std::size_t kRingLights = 8;
    static constexpr std::size_t kMaxLights = shadelab::kMaxLights;

    explicit LightRig(const Bounds& bounds);
    // Explicit lights (--light) replace the generated ones.
    LightRig(const Bounds& bounds, std::vector<PointLight> explicitLights);

    std::size_t size() const { return start_.size(); }
    const std::vector<PointLight>& startLights() const { return start_; }
    // The first `count` lights at animation time `seconds`.
    std::vector<PointLight> lightsAt(double seconds, std::size_t count) const;
    // The same into `out`, reusing its storage (no allocation once it has the capacity).
    void lightsAt(double seconds, std::size_t count, std::vector<PointLight>& out) const;
    glm::vec3 axis() const { return axis_; }  // a point on the vertical orbit axis
    void setColor(std::size_t index, const glm::vec3& color) { start_.at(index).color = color; }

  private:
    glm::vec3 axis_;
    std::vector<PointLight> start_;
};

// The spec's light: at [0, 9.3, -3] with colour [1, 1, 0.8].
PointLight specLight();

}  // namespace shadelab
