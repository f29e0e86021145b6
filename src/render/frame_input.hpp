#pragma once

#include <cstddef>
#include <optional>
#include <span>

#include <glm/glm.hpp>

#include "shading/registry.hpp"
#include "shading/tone_mapping.hpp"
#include "shared/gpu_types.h"

namespace shadelab {

// Precision of the scene pass's HDR target. 32-bit floats are exact enough for the tests'
// per-pixel comparisons and PFM output; 16-bit halves the bytes every pixel writes and reads,
// which is what bounds simple scenes on fill-rate-limited GPUs.
enum class HdrPrecision { Float32, Float16 };

// The most lights a frame can have: the light buffer's size. The light rig never has more.
inline constexpr std::size_t kMaxLights = SL_MAX_LIGHTS;

// Which back faces the scene pass culls. Single-sided materials' always; Auto adds those of
// closed meshes (DrawRange::closed) with opaque materials while the viewer is outside them,
// which cannot change the image; Off draws those, for comparisons.
enum class BackfaceCulling { Auto, Off };

// How the scene pass shades (README, "Render paths"). Forward: every draw's fragments run the
// model's fragment shader. Deferred: a visibility pass stores the triangle of each pixel (each
// sample, with MSAA), and a compute pass shades each pixel once per triangle there,
// interpolating that triangle (blended materials are drawn forward over it, and in scenes that
// have them the light markers after them; with MSAA, such scenes render forward). Auto is for
// the renderer to pick per device and frame (Renderer::resolvePath).
enum class RenderPath { Auto, Forward, Deferred };

// Where the deferred path shades its pixels (README, "Render paths"). Compute: the visibility
// pass stores each pixel's triangle, and a compute pass over the whole image interpolates and
// shades it. Fragment (untextured scenes at 1x, views other than uv and the tangent frame's):
// a G-buffer pass stores the rasteriser's interpolated inputs instead, and a fullscreen draw
// shades the pixels whose depth shows geometry, with the forward path's fragment code. CPU
// devices run a shader for groups of pixels, both sides of each branch, and skip only groups
// that the depth test rejects; they load storage buffers lane by lane and pay for the primitive
// ID: there Fragment is the one that pays only for covered pixels. Auto: Fragment on CPU
// devices where the frame allows it, Compute elsewhere.
enum class DeferredShading { Auto, Compute, Fragment };

// Whether a deferred frame may write its display image in the compute pass (Auto, where the
// frame and target allow it; README, "Render paths") or always runs the output pass (Off, for
// comparisons).
enum class FusedOutput { Auto, Off };

struct PointLight {
    glm::vec3 position{0.0f};
    glm::vec3 color{1.0f};
};

// What the app layer hands the renderer each frame.
struct FrameInput {
    glm::mat4 viewProjection{1.0f};
    glm::vec3 cameraPosition{0.0f};
    glm::vec3 ambient{0.0f};
    std::span<const PointLight> lights;  // the active lights, light 0 first
    ShadingConfig shading;
    // A/B split view: the right part of the image uses this configuration instead; the left
    // part, up to splitPosition (a fraction of the width), uses `shading`.
    std::optional<ShadingConfig> splitRight;
    float splitPosition = 0.5f;
    glm::vec3 background{0.0f};  // linear colour where no geometry is drawn
    bool lightMarkers = false;   // draw a dot in each active light's colour at its position
    DisplaySettings display;     // the output pass's exposure and tone mapper
    // Image-based lighting (Renderer::setEnvironment gives the map): replaces the ambient.
    bool environmentLit = false;
    float environmentIntensity = 1.0f;
    float environmentRotationDegrees = 0.0f;  // about +Y
    bool skybox = false;  // draw the environment where no geometry is (final view only)
    BackfaceCulling backfaceCulling = BackfaceCulling::Auto;
    RenderPath path = RenderPath::Forward;
    FusedOutput fusedOutput = FusedOutput::Auto;
    DeferredShading deferredShading = DeferredShading::Auto;
};

}  // namespace shadelab
