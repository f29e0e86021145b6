#include "app/session.hpp"

#include <algorithm>

#include "scene/scene_loader.hpp"
#include "shading/registry.hpp"
#include "util/printable.hpp"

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
      activeLights_(0),
      time_(options.animate ? options.time : 0.0),
      explicitLights_(!options.lights.empty()),
      animating_(options.animate),
      lightMarkers_(options.lightMarkers),
      ambient_(options.ambient),
      background_(options.background),
      backfaceCulling_(options.backfaceCulling),
      fusedOutput_(options.fusedOutput),
      deferredShading_(options.deferredShading),
      path_(options.path),
      display_(options.display),
      msaa_(options.msaa) {
    environment_ = options.environment;
    for (const auto& warning : scene_.warnings) {
        std::fprintf(stderr, "shadelab: warning: %s\n", printableLine(warning).c_str());
    }
    keepViewValid();
    camera_.frame(scene_.bounds, glm::radians(options.fovDegrees));
    if (options.cameraPosition || options.cameraTarget) {
        camera_.lookAt(options.cameraPosition.value_or(camera_.position),
                       options.cameraTarget.value_or(scene_.bounds.center()));
    }
    orbit_.reset(camera_, scene_.bounds, options.cameraTarget.value_or(scene_.bounds.center()));
    setActiveLights(
        options.lightCount.value_or(options.lights.empty() ? 1 : options.lights.size()));
}

void Session::setShading(const ShadingConfig& shading) {
    shading_ = shading;
    keepViewValid();
}

void Session::setSplitRight(const std::optional<ShadingConfig>& right) {
    splitRight_ = right;
    keepViewValid();
}

bool Session::viewFits(View view, const ShadingConfig& left,
                       const std::optional<ShadingConfig>& right) {
    return viewOffered(view, left.model) && (!right || viewOffered(view, right->model));
}

std::vector<View> Session::views() const {
    std::vector<View> both = viewsFor(shading_.model);
    std::erase_if(both, [&](View view) { return !viewFits(view, shading_, splitRight_); });
    return both;
}

bool Session::setView(View view) {
    if (!viewFits(view, shading_, splitRight_)) {
        return false;
    }
    shading_.view = view;
    keepViewValid();
    return true;
}

void Session::keepViewValid() {
    if (!viewFits(shading_.view, shading_, splitRight_)) {
        shading_.view = View::Final;  // every model offers it
    }
    if (splitRight_) {
        splitRight_->view = shading_.view;
    }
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
    orbit_.reset(camera_, scene_.bounds, scene_.bounds.center());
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
    input.display = display_;
    input.backfaceCulling = backfaceCulling_;
    input.fusedOutput = fusedOutput_;
    input.deferredShading = deferredShading_;
    input.path = path_;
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
    std::fprintf(out, "display: msaa %ux, tonemap %s, exposure %+.2f EV\n", msaa_,
                 std::string(nameOf(toneMapperNames(), std::uint32_t(display_.toneMapper))).c_str(),
                 double(display_.exposure));
    printLights(out);
}

}  // namespace shadelab
