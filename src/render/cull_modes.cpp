#include "render/cull_modes.hpp"

#include <algorithm>
#include <cmath>

namespace shadelab {

namespace {

bool overlaps(const Bounds& a, const Bounds& b) {
    return glm::all(glm::lessThanEqual(a.min, b.max)) && glm::all(glm::lessThanEqual(b.min, a.max));
}

// The draw's bounds grown by a little more than float rounding, so that an eye lying on (or a
// rounding error away from) a face counts as inside: drawing back faces there costs time only.
Bounds withMargin(const Bounds& bounds) {
    const glm::vec3 reach = glm::max(glm::abs(bounds.min), glm::abs(bounds.max));
    const float margin = 1e-4f * std::max({reach.x, reach.y, reach.z, 1e-3f});
    return {bounds.min - margin, bounds.max + margin};
}

}  // namespace

Bounds nearRegionBounds(const glm::mat4& viewProjection, const glm::vec3& eye) {
    const glm::mat4 inverse = glm::inverse(viewProjection);
    Bounds region{eye, eye};
    for (const float x : {-1.0f, 1.0f}) {
        for (const float y : {-1.0f, 1.0f}) {
            // Depth 0 is the near plane (GLM_FORCE_DEPTH_ZERO_TO_ONE).
            const glm::vec4 corner = inverse * glm::vec4(x, y, 0.0f, 1.0f);
            const glm::vec3 point = glm::vec3(corner) / corner.w;
            region.min = glm::min(region.min, point);
            region.max = glm::max(region.max, point);
        }
    }
    return region;
}

VkCullModeFlags cullModeFor(const DrawRange& draw, const GpuScene::DrawState& material,
                            const Bounds& drawBounds, const Bounds& nearRegion,
                            BackfaceCulling culling) {
    if (!material.doubleSided) {
        return VK_CULL_MODE_BACK_BIT;
    }
    const bool seeThrough = material.alphaMode != AlphaMode::Opaque;
    if (culling == BackfaceCulling::Auto && draw.closed && !seeThrough &&
        !overlaps(withMargin(drawBounds), nearRegion)) {
        return VK_CULL_MODE_BACK_BIT;
    }
    return VK_CULL_MODE_NONE;
}

}  // namespace shadelab
