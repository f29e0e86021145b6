#include "app/session.hpp"

#include <algorithm>

#include "scene/scene_loader.hpp"
#include "shading/registry.hpp"
#include "util/printable.hpp"
#include "vk/context.hpp"

namespace shadelab {

namespace {

LightRig makeRig(const Scene& scene, const SceneOptions& options) {
    if (options.lights.empty()) {
        return LightRig(scene.bounds);
    }
    return LightRig(scene.bounds, options.lights);
}

}  // namespace

Session::Session(const SceneOptions& options)
    : scene_(loadScene(options.scene, {options.useCache, std::nullopt})),
      shading_(options.shading),
      splitRight_(options.splitRight),
      splitPosition_(std::clamp(options.splitPosition, 0.0f, 1.0f)),
      rig_(makeRig(scene_, options)),
      activeLights_(
          options.lightCount.value_or(options.lights.empty() ? 1 : options.lights.size())),
      time_(options.animate ? options.time : 0.0),
      explicitLights_(!options.lights.empty()),
      animating_(options.animate),
      lightMarkers_(options.lightMarkers),
      ambient_(options.ambient),
      background_(options.background) {
    environment_ = options.environment;
    for (const auto& warning : scene_.warnings) {
        std::fprintf(stderr, "shadelab: warning: %s\n", printableLine(warning).c_str());
    }
    activeLights_ = std::min(activeLights_, rig_.size());
    camera_.frame(scene_.bounds, glm::radians(options.fovDegrees));
    if (options.cameraPosition || options.cameraTarget) {
        camera_.lookAt(options.cameraPosition.value_or(camera_.position),
                       options.cameraTarget.value_or(scene_.bounds.center()));
    }
    updateLights();
}

void Session::setSplitPosition(float position) {
    splitPosition_ = std::clamp(position, 0.0f, 1.0f);
}

void Session::setActiveLights(std::size_t count) {
    activeLights_ = std::min(count, rig_.size());
    updateLights();
}

void Session::advance(double seconds) {
    if (animating_) {
        time_ += seconds * animationSpeed_;
        updateLights();
    }
}

void Session::setLightColor(std::size_t index, const glm::vec3& color) {
    rig_.setColor(index, color);
    updateLights();
}

void Session::replaceScene(Scene scene) {
    scene_ = std::move(scene);
    if (!explicitLights_) {
        rig_ = LightRig(scene_.bounds);
    }
    const float fov = camera_.fovY;
    camera_ = FlyCamera();
    camera_.frame(scene_.bounds, fov);
    updateLights();
}

void Session::setTime(double seconds) {
    time_ = seconds;
    updateLights();
}

void Session::updateLights() {
    // A stopped animation keeps the lights where they are, not where they started.
    rig_.lightsAt(time_, activeLights_, lights_);
}

FrameInput Session::frameInput(float aspect) const {
    FrameInput input;
    input.viewProjection = camera_.projection(aspect) * camera_.view();
    input.cameraPosition = camera_.position;
    input.ambient = ambient_;
    input.lights = lights_;
    input.shading = shading_;
    input.splitRight = splitRight_;
    input.splitPosition = splitPosition_;
    input.background = background_;
    input.lightMarkers = lightMarkers_;
    input.environmentLit = environment_.kind != EnvironmentKind::None;
    input.environmentIntensity = environment_.intensity;
    input.environmentRotationDegrees = environment_.rotationDegrees;
    input.skybox = environment_.skybox;
    return input;
}

void Session::printLights(std::FILE* out) const {
    std::fprintf(out, "lights: %zu active%s, animation time %.3f s\n", lights_.size(),
                 animating_ ? "" : " (animation stopped)", time_);
    for (std::size_t i = 0; i < lights_.size(); ++i) {
        std::fprintf(out, "  light %zu: position %.3f,%.3f,%.3f colour %.3f,%.3f,%.3f\n", i,
                     lights_[i].position.x, lights_[i].position.y, lights_[i].position.z,
                     lights_[i].color.r, lights_[i].color.g, lights_[i].color.b);
    }
}

void Session::printSummary(std::FILE* out) const {
    std::fprintf(out, "scene: %s, %zu vertices, %zu triangles, %zu materials, %zu draws\n",
                 scene_.name.c_str(), scene_.vertices.size(), scene_.triangleCount(),
                 scene_.materials.size(), scene_.draws.size());
    std::fprintf(out, "camera: position %.3f,%.3f,%.3f forward %.3f,%.3f,%.3f fov %.1f\n",
                 camera_.position.x, camera_.position.y, camera_.position.z, camera_.forward().x,
                 camera_.forward().y, camera_.forward().z, glm::degrees(camera_.fovY));
    const PbrTerms terms = effectiveTerms(shading_.model, shading_.terms);
    std::fprintf(out, "shading: %s (ndf %s, masking %s, diffuse %s), view %s\n",
                 std::string(rowOf(shading_.model).name).c_str(),
                 std::string(rowOf(terms.ndf).name).c_str(),
                 std::string(rowOf(terms.masking).name).c_str(),
                 std::string(rowOf(terms.diffuse).name).c_str(),
                 std::string(rowOf(shading_.view).name).c_str());
    std::fprintf(out, "ambient: %.3f,%.3f,%.3f\n", ambient_.r, ambient_.g, ambient_.b);
    printLights(out);
}

int reportValidation(bool validation, const vk::ValidationLog& log) {
    if (!validation) {
        return 0;
    }
    const std::uint32_t count = log.count();
    if (count == 0) {
        return 0;
    }
    std::fprintf(stderr, "shadelab: %u validation message%s\n", count, count == 1 ? "" : "s");
    return 1;
}

}  // namespace shadelab
