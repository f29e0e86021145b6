#pragma once

#include <cstdio>
#include <vector>

#include "app/camera.hpp"
#include "app/commands.hpp"
#include "render/frame_input.hpp"
#include "scene/scene.hpp"

namespace shadelab {

namespace vk {
class ValidationLog;
}

// The state the app layer feeds the renderer: scene, camera, lights and shading choices.
// The viewer changes it from input; a headless render uses it as the options set it up.
class Session {
  public:
    explicit Session(const SceneOptions& options);

    const Scene& scene() const { return scene_; }
    FlyCamera& camera() { return camera_; }
    const FlyCamera& camera() const { return camera_; }
    ShadingConfig& shading() { return shading_; }
    const ShadingConfig& shading() const { return shading_; }
    const std::vector<PointLight>& lights() const { return lights_; }

    // The renderer input for a target of the given aspect ratio (width / height).
    FrameInput frameInput(float aspect) const;

    void printSummary(std::FILE* out) const;

  private:
    Scene scene_;
    FlyCamera camera_;
    ShadingConfig shading_;
    std::vector<PointLight> lights_;
    glm::vec3 ambient_;
    glm::vec3 background_;
};

// With validation on, prints how many validation messages there were and returns the exit
// code: 1 if there were any, else 0. Call it after the context is destroyed, so that
// messages about objects leaked at teardown count too.
int reportValidation(bool validation, const vk::ValidationLog& log);

}  // namespace shadelab
