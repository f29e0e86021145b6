#include "app/light_rig.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace shadelab {

namespace {

// Distinct, saturated colours for the ring lights (light 0 is the spec's warm white), at 60%
// intensity: without distance falloff, nine full-strength lights wash out the scene.
const glm::vec3 kRingColors[LightRig::kRingLights] = {
    {0.6f, 0.15f, 0.12f},  // red
    {0.15f, 0.6f, 0.18f},  // green
    {0.18f, 0.27f, 0.6f},  // blue
    {0.6f, 0.18f, 0.6f},   // magenta
    {0.12f, 0.6f, 0.6f},   // cyan
    {0.6f, 0.36f, 0.06f},  // orange
    {0.36f, 0.18f, 0.6f},  // violet
    {0.42f, 0.6f, 0.06f},  // lime
};

glm::vec3 hueColor(double hue) {
    const double h = 6.0 * (hue - std::floor(hue));
    auto channel = [&](double offset) {
        const double k = std::fmod(h + offset, 6.0);
        return float(1.0 - std::clamp(std::min(k, 4.0 - k), 0.0, 1.0));
    };
    return {channel(5.0), channel(3.0), channel(1.0)};
}

// Whether a light starting at p passes through the bounds (grown by margin) at some time of
// its orbit around the vertical axis through the bounds' centre. The orbit is a horizontal
// circle centred on the footprint's centre, so it enters the footprint exactly when its
// radius is at most the footprint's half diagonal.
bool orbitCrosses(const Bounds& bounds, const glm::vec3& p, float margin) {
    if (p.y < bounds.min.y - margin || p.y > bounds.max.y + margin) {
        return false;
    }
    const glm::vec2 center(bounds.center().x, bounds.center().z);
    const glm::vec2 halfSize = 0.5f * glm::vec2(bounds.size().x, bounds.size().z) + margin;
    return glm::length(glm::vec2(p.x, p.z) - center) <= glm::length(halfSize);
}

}  // namespace

PointLight specLight() {
    return {{0.0f, 9.3f, -3.0f}, {1.0f, 1.0f, 0.8f}};
}

LightRig::LightRig(const Bounds& bounds) : axis_(bounds.center().x, 0.0f, bounds.center().z) {
    const glm::vec3 size = bounds.size();
    const float extent = std::max({size.x, size.y, size.z, 1e-3f});
    const float margin = 0.05f * extent;

    // Light 0 keeps the spec's position unless its orbit would take it into the model.
    PointLight first = specLight();
    if (orbitCrosses(bounds, first.position, margin)) {
        first.position.y = bounds.max.y + 0.5f * extent;
    }
    start_.push_back(first);

    // Outside the bounds horizontally, and wide enough that the ring lights of a tall, thin
    // model are still far apart relative to its size.
    const float ringRadius = std::max(
        1.1f * 0.5f * std::sqrt(size.x * size.x + size.z * size.z) + margin, 0.5f * extent);
    for (std::size_t i = 0; i < kRingLights; ++i) {
        const double angle = 2.0 * std::numbers::pi * (double(i) + 0.5) / double(kRingLights);
        const float height = bounds.max.y + (i % 2 == 0 ? 0.35f : 0.6f) * extent;
        start_.push_back({{axis_.x + ringRadius * float(std::cos(angle)), height,
                           axis_.z + ringRadius * float(std::sin(angle))},
                          kRingColors[i]});
    }

    // Upper half of a sphere around the bounds: every point is outside the box.
    const float domeRadius = 0.5f * glm::length(size) + 2.0f * margin;
    const glm::vec3 center = bounds.center();
    const std::size_t domeCount = kMaxLights - start_.size();
    const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
    for (std::size_t i = 0; i < domeCount; ++i) {
        const double y = 1.0 - (double(i) + 0.5) / double(domeCount);  // (0, 1): upper half
        const double r = std::sqrt(1.0 - y * y);
        const double angle = golden * double(i);
        const glm::vec3 direction(float(r * std::cos(angle)), float(y), float(r * std::sin(angle)));
        // Dim enough that hundreds of lights add up to a sensible exposure.
        start_.push_back({center + domeRadius * direction, 0.05f * hueColor(0.618034 * double(i))});
    }
}

LightRig::LightRig(const Bounds& bounds, std::vector<PointLight> explicitLights)
    : axis_(bounds.center().x, 0.0f, bounds.center().z), start_(std::move(explicitLights)) {}

std::vector<PointLight> LightRig::lightsAt(double seconds, std::size_t count) const {
    std::vector<PointLight> lights;
    lightsAt(seconds, count, lights);
    return lights;
}

void LightRig::lightsAt(double seconds, std::size_t count, std::vector<PointLight>& lights) const {
    count = std::min(count, start_.size());
    // The angle is reduced modulo a full turn in double, so float positions stay exact
    // however long the animation runs.
    const double angle = std::fmod(kAngularSpeed * seconds, 2.0 * std::numbers::pi);
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    lights.assign(start_.begin(), start_.begin() + std::ptrdiff_t(count));
    for (PointLight& light : lights) {
        const double x = double(light.position.x) - axis_.x;
        const double z = double(light.position.z) - axis_.z;
        // Counter-clockwise seen from above (+Y looking down): x -> -z.
        light.position.x = float(axis_.x + c * x + s * z);
        light.position.z = float(axis_.z - s * x + c * z);
    }
}

}  // namespace shadelab
