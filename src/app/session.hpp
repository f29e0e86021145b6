#pragma once

#include <cstdio>
#include <vector>

#include "app/camera.hpp"
#include "app/commands.hpp"
#include "app/light_rig.hpp"
#include "render/frame_input.hpp"
#include "scene/scene.hpp"

namespace shadelab {

// The state the app layer feeds the renderer: scene, camera, lights and shading choices.
// The viewer changes it from input; a headless render uses it as the options set it up.
class Session {
  public:
    explicit Session(const SceneOptions& options);

    const Scene& scene() const { return scene_; }
    FlyCamera& camera() { return camera_; }
    const FlyCamera& camera() const { return camera_; }
    // The viewer's orbit controls around the camera's target (reset with each scene).
    OrbitControl& orbit() { return orbit_; }
    // The shading, and the right half of the A/B split view if on (shading() is then the left
    // half). Every change goes through the setters below, which keep one rule: both halves
    // show the same view, and it is a view both halves' models offer (else "final").
    const ShadingConfig& shading() const { return shading_; }
    const std::optional<ShadingConfig>& splitRight() const { return splitRight_; }
    void setShading(const ShadingConfig& shading);
    void setSplitRight(const std::optional<ShadingConfig>& right);
    // The views both halves offer, in cycling order; setView() takes one of them and returns
    // false, changing nothing, for any other.
    std::vector<View> views() const;
    bool setView(View view);
    // The rule itself, for a configuration not yet in a session (the command line's --view).
    static bool viewFits(View view, const ShadingConfig& left,
                         const std::optional<ShadingConfig>& right);
    float splitPosition() const { return splitPosition_; }
    void setSplitPosition(float position);

    // The active lights at the current animation time, light 0 first.
    const std::vector<PointLight>& lights() const { return lights_; }
    std::size_t availableLights() const { return rig_.size(); }
    // Clamped to the lights the rig has (at most kMaxLights).
    void setActiveLights(std::size_t count);
    bool animating() const { return animating_; }
    void setAnimating(bool animating) { animating_ = animating; }
    double time() const { return time_; }
    // Moves the animation clock on by `seconds` of real time if the animation runs.
    void advance(double seconds);
    void setTime(double seconds);

    // Multiplies the real time the animation clock advances by (1: the documented speed).
    double animationSpeed() const { return animationSpeed_; }
    void setAnimationSpeed(double factor) { animationSpeed_ = factor; }
    void setLightColor(std::size_t index, const glm::vec3& color);
    glm::vec3& ambient() { return ambient_; }

    // Replaces the scene (a model loaded at runtime): the light rig is placed anew for its
    // bounds (unless the lights were given explicitly) and the camera frames it.
    void replaceScene(Scene scene);

    // The environment's settings; its map is the renderer's (Renderer::setEnvironment).
    EnvironmentSettings& environment() { return environment_; }
    const EnvironmentSettings& environment() const { return environment_; }

    bool lightMarkers() const { return lightMarkers_; }
    BackfaceCulling backfaceCulling() const { return backfaceCulling_; }
    RenderPath path() const { return path_; }
    void setLightMarkers(bool on) { lightMarkers_ = on; }

    // The output pass's exposure and tone mapper.
    DisplaySettings& display() { return display_; }
    const DisplaySettings& display() const { return display_; }
    // MSAA samples per pixel the scene pass should use; the viewer applies a change to its
    // renderer before the next frame.
    std::uint32_t msaa() const { return msaa_; }
    void setMsaa(std::uint32_t samples) { msaa_ = samples; }

    // The renderer input for a target of the given aspect ratio (width / height).
    FrameInput frameInput(float aspect) const;

    void printSummary(std::FILE* out) const;
    void printLights(std::FILE* out) const;

  private:
    void updateLights();
    void keepViewValid();

    Scene scene_;
    FlyCamera camera_;
    OrbitControl orbit_;
    ShadingConfig shading_;
    std::optional<ShadingConfig> splitRight_;
    float splitPosition_;
    LightRig rig_;
    std::size_t activeLights_;
    double time_ = 0.0;
    double animationSpeed_ = 1.0;
    bool explicitLights_;
    bool animating_;
    bool lightMarkers_;
    std::vector<PointLight> lights_;
    EnvironmentSettings environment_;
    glm::vec3 ambient_;
    glm::vec3 background_;
    BackfaceCulling backfaceCulling_;
    FusedOutput fusedOutput_;
    DeferredShading deferredShading_;
    RenderPath path_;
    DisplaySettings display_;
    std::uint32_t msaa_;
};

}  // namespace shadelab
