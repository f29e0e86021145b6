#pragma once

#include <vulkan/vulkan.h>

#include <glm/glm.hpp>

#include "render/frame_input.hpp"
#include "render/gpu_scene.hpp"

namespace shadelab {

// The box around everything between the eye and the near plane: the eye and the near plane's
// corners (from the inverse view-projection, so any projection works). Where a closed mesh
// reaches into it, the near plane may cut the mesh open and show its inside.
Bounds nearRegionBounds(const glm::mat4& viewProjection, const glm::vec3& eye);

// The cull mode of one draw (counter-clockwise is front). Single-sided materials: back faces
// culled, always. Double-sided ones: culled too under BackfaceCulling::Auto when the draw is
// closed (DrawRange::closed), opaque (MASK and BLEND surfaces are seen through, their back
// faces with them) and its bounds stay clear of `nearRegion`: from outside a closed surface
// every back face lies behind a front face of the same surface, so the image cannot change.
VkCullModeFlags cullModeFor(const DrawRange& draw, const GpuScene::DrawState& material,
                            const Bounds& drawBounds, const Bounds& nearRegion,
                            BackfaceCulling culling);

}  // namespace shadelab
