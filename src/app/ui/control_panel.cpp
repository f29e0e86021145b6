#include "app/ui/control_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <string>

#include "app/key_bindings.hpp"
#include "app/session.hpp"
#include "shading/registry.hpp"

namespace shadelab {

namespace {

// A combo box over one of the name tables; returns true when the choice changed.
bool nameCombo(const char* label, const std::vector<NamedValue>& table, std::uint32_t& value) {
    bool changed = false;
    if (ImGui::BeginCombo(label, std::string(nameOf(table, value)).c_str())) {
        for (const auto& entry : table) {
            const bool selected = entry.value == value;
            if (ImGui::Selectable(std::string(entry.name).c_str(), selected)) {
                value = entry.value;
                changed = true;
            }
            if (ImGui::IsItemHovered()) {
                ImGui::SetTooltip("%s", entry.help.c_str());
            }
        }
        ImGui::EndCombo();
    }
    return changed;
}

// Edits a copy of one half's configuration; true when it changed (the session then takes it
// and keeps the view valid).
bool shadingControls(const char* id, ShadingConfig& config) {
    ImGui::PushID(id);
    bool changed = false;
    std::uint32_t model = std::uint32_t(config.model);
    if (nameCombo("model", modelChoices(), model)) {
        config.model = ShadingModel(model);
        changed = true;
    }
    ImGui::BeginDisabled(!takesChosenTerms(config.model));
    const PbrTerms terms = effectiveTerms(config.model, config.terms);
    std::uint32_t ndf = std::uint32_t(terms.ndf);
    std::uint32_t masking = std::uint32_t(terms.masking);
    std::uint32_t diffuse = std::uint32_t(terms.diffuse);
    if (nameCombo("NDF (D)", ndfChoices(), ndf)) {
        config.terms.ndf = Ndf(ndf);
        changed = true;
    }
    if (nameCombo("masking (G)", maskingChoices(), masking)) {
        config.terms.masking = Masking(masking);
        changed = true;
    }
    if (nameCombo("diffuse", diffuseChoices(), diffuse)) {
        config.terms.diffuse = DiffuseTerm(diffuse);
        changed = true;
    }
    bool multiscatter = terms.multiscatter;
    if (ImGui::Checkbox("multiple scattering", &multiscatter)) {
        config.terms.multiscatter = multiscatter;
        changed = true;
    }
    ImGui::EndDisabled();
    if (const std::string note = maskingMismatchNote(effectiveTerms(config.model, config.terms));
        !note.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.8f, 0.3f, 1.0f));
        ImGui::TextWrapped("%s", note.c_str());
        ImGui::PopStyleColor();
    }
    ImGui::PopID();
    return changed;
}

// --shader-dir: where the shaders come from, and the errors of the last compile, if any
// (the last good shaders keep rendering meanwhile).
void shaderStatus(const PanelState& state) {
    if (state.shaderDir.empty() ||
        !ImGui::CollapsingHeader("Shaders", ImGuiTreeNodeFlags_DefaultOpen)) {
        return;
    }
    ImGui::TextWrapped("live from %s", state.shaderDir.c_str());
    if (state.shaderErrors.empty()) {
        ImGui::TextDisabled("compiled; saving a file rebuilds its pipelines");
        return;
    }
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.4f, 1.0f));
    for (const std::string& error : state.shaderErrors) {
        ImGui::TextWrapped("%s", error.c_str());
    }
    ImGui::PopStyleColor();
}

void viewControls(Session& session) {
    const View shown = session.shading().view;
    if (ImGui::BeginCombo("view", std::string(rowOf(shown).name).c_str())) {
        for (const View id : session.views()) {  // with a split view: those both halves offer
            const ViewRow& view = rowOf(id);
            if (ImGui::Selectable(std::string(view.name).c_str(), id == shown)) {
                session.setView(id);
            }
            if (ImGui::IsItemHovered()) {
                ImGui::SetTooltip("%s", std::string(view.help).c_str());
            }
        }
        ImGui::EndCombo();
    }
}

void lightControls(Session& session) {
    // Every light of the rig (the number keys reach 9); logarithmic, so that the first few
    // lights stay easy to pick out of 1024.
    int count = int(session.lights().size());
    if (ImGui::SliderInt("active lights", &count, 0, int(session.availableLights()), "%d",
                         ImGuiSliderFlags_Logarithmic)) {
        session.setActiveLights(std::size_t(count));
    }
    bool animating = session.animating();
    if (ImGui::Checkbox("animate (Space)", &animating)) {
        session.setAnimating(animating);
    }
    ImGui::SameLine();
    bool markers = session.lightMarkers();
    if (ImGui::Checkbox("markers (L)", &markers)) {
        session.setLightMarkers(markers);
    }
    float speed = float(session.animationSpeed());
    if (ImGui::SliderFloat("speed", &speed, 0.0f, 8.0f, "%.2fx")) {
        session.setAnimationSpeed(speed);
    }
    ImGui::Text("animation time %.2f s", session.time());
    const std::size_t shown = std::min<std::size_t>(session.lights().size(), 16);
    for (std::size_t i = 0; i < shown; ++i) {
        const PointLight& light = session.lights()[i];
        glm::vec3 color = light.color;
        ImGui::PushID(int(i));
        if (ImGui::ColorEdit3("##colour", &color.x,
                              ImGuiColorEditFlags_NoInputs | ImGuiColorEditFlags_Float |
                                  ImGuiColorEditFlags_HDR)) {
            session.setLightColor(i, glm::max(color, glm::vec3(0.0f)));
        }
        ImGui::SameLine();
        ImGui::Text("light %zu  (%.2f, %.2f, %.2f)", i, light.position.x, light.position.y,
                    light.position.z);
        ImGui::PopID();
    }
    if (session.lights().size() > shown) {
        ImGui::Text("... and %zu more", session.lights().size() - shown);
    }
}

// Returns true when the map must be rebuilt (kind, uniform colour or sun changed); rotation,
// intensity and the skybox apply to the next frame as they are.
bool environmentControls(EnvironmentSettings& environment) {
    bool rebuild = false;
    const bool hasFile = !environment.file.empty();
    const char* kinds[] = {"none (constant ambient)", "sky", "uniform", "file"};
    int kind = int(environment.kind);
    if (ImGui::Combo("environment", &kind, kinds, hasFile ? 4 : 3)) {
        environment.kind = EnvironmentKind(kind);
        rebuild = environment.kind != EnvironmentKind::None;
    }
    if (hasFile) {
        ImGui::TextDisabled("file: %s", environment.file.filename().string().c_str());
    }
    if (environment.kind == EnvironmentKind::Uniform) {
        ImGui::ColorEdit3("radiance", &environment.uniformRadiance.x, ImGuiColorEditFlags_Float);
        rebuild = rebuild || ImGui::IsItemDeactivatedAfterEdit();
    }
    if (environment.kind == EnvironmentKind::Sky) {
        glm::vec3 sun = environment.sunDirection;
        if (ImGui::DragFloat3("sun direction", &sun.x, 0.01f, -1.0f, 1.0f) && sun.y > 0.01f) {
            environment.sunDirection = glm::normalize(sun);
        }
        rebuild = rebuild || ImGui::IsItemDeactivatedAfterEdit();
    }
    ImGui::SliderFloat("rotation", &environment.rotationDegrees, -180.0f, 180.0f, "%.0f deg");
    ImGui::SliderFloat("intensity", &environment.intensity, 0.01f, 100.0f, "%.2f",
                       ImGuiSliderFlags_Logarithmic);
    ImGui::Checkbox("skybox", &environment.skybox);
    return rebuild;
}

// MSAA samples (only the counts the device supports), tone mapper and exposure.
void displayControls(Session& session, const PanelState& state) {
    const std::string current = std::to_string(session.msaa()) + "x";
    if (ImGui::BeginCombo("MSAA", current.c_str())) {
        for (const std::uint32_t samples : state.msaaChoices) {
            const std::string label = samples == 1 ? "1x (off)" : std::to_string(samples) + "x";
            if (ImGui::Selectable(label.c_str(), samples == session.msaa())) {
                session.setMsaa(samples);
            }
        }
        ImGui::EndCombo();
    }
    DisplaySettings& display = session.display();
    std::uint32_t toneMapper = std::uint32_t(display.toneMapper);
    if (nameCombo("tone mapper", toneMapperNames(), toneMapper)) {
        display.toneMapper = ToneMapper(toneMapper);
    }
    ImGui::SliderFloat("exposure", &display.exposure, -10.0f, 10.0f, "%+.2f EV");
    ImGui::SameLine();
    if (ImGui::SmallButton("0 EV")) {
        display.exposure = 0.0f;
    }
    ImGui::TextDisabled("PFM screenshots stay linear, before exposure");
}

}  // namespace

PanelRequests drawControlPanel(Session& session, const ViewerStats& stats, PanelState& state) {
    PanelRequests requests;
    if (!state.visible) {
        return requests;
    }
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(360, 620), ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("shadelab (F1 hides, H for help)", &state.visible)) {
        ImGui::End();
        return requests;
    }
    shaderStatus(state);  // first: an error being worked on must not hide below the fold
    const Scene& scene = session.scene();
    if (ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::Text("%s", scene.name.c_str());
        ImGui::Text("%zu vertices, %zu triangles", scene.vertices.size(), scene.triangleCount());
        ImGui::Text("%zu materials, %zu draw calls", scene.materials.size(), scene.draws.size());
        ImGui::InputText("##path", state.loadPath, sizeof(state.loadPath));
        ImGui::SameLine();
        if (ImGui::Button("Load OBJ") && state.loadPath[0] != '\0') {
            requests.loadScene = std::string(state.loadPath);
        }
        ImGui::TextDisabled("or drop an .obj file on the window");
        if (!state.loadError.empty()) {
            ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.4f, 1.0f));
            ImGui::TextWrapped("%s", state.loadError.c_str());
            ImGui::PopStyleColor();
        }
    }
    if (ImGui::CollapsingHeader("Shading", ImGuiTreeNodeFlags_DefaultOpen)) {
        ShadingConfig left = session.shading();
        if (shadingControls(session.splitRight() ? "left" : "main", left)) {
            session.setShading(left);
        }
        bool split = session.splitRight().has_value();
        if (ImGui::Checkbox("A/B split view (X)", &split)) {
            session.setSplitRight(split ? std::optional(session.shading()) : std::nullopt);
        }
        if (session.splitRight()) {
            ImGui::TextDisabled("right half:");
            ShadingConfig right = *session.splitRight();
            if (shadingControls("right", right)) {
                session.setSplitRight(right);
            }
            float position = session.splitPosition();
            if (ImGui::SliderFloat("divider", &position, 0.0f, 1.0f)) {
                session.setSplitPosition(position);
            }
        }
        viewControls(session);
    }
    if (ImGui::CollapsingHeader("Lights", ImGuiTreeNodeFlags_DefaultOpen)) {
        lightControls(session);
        ImGui::ColorEdit3("ambient", &session.ambient().x, ImGuiColorEditFlags_Float);
    }
    if (ImGui::CollapsingHeader("Environment")) {
        requests.rebuildEnvironment = environmentControls(session.environment());
        if (!state.environmentError.empty()) {
            ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.4f, 1.0f));
            ImGui::TextWrapped("%s", state.environmentError.c_str());
            ImGui::PopStyleColor();
        }
    }
    if (ImGui::CollapsingHeader("Display", ImGuiTreeNodeFlags_DefaultOpen)) {
        displayControls(session, state);
    }
    if (ImGui::CollapsingHeader("Camera")) {
        FlyCamera& camera = session.camera();
        ImGui::DragFloat3("position", &camera.position.x, 0.05f);
        ImGui::SliderFloat("speed##camera", &camera.speed, 0.01f, 100.0f, "%.2f",
                           ImGuiSliderFlags_Logarithmic);
        float fov = glm::degrees(camera.fovY);
        if (ImGui::SliderFloat("fov", &fov, 10.0f, 120.0f, "%.0f deg")) {
            camera.fovY = glm::radians(fov);
        }
    }
    if (ImGui::CollapsingHeader("Timings", ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::Text("CPU frame %.2f ms (%.0f fps)", stats.frameMs,
                    stats.frameMs > 0 ? 1000.0 / stats.frameMs : 0.0);
        if (stats.gpu) {
            ImGui::Text("GPU %.3f ms: scene %.3f, output %.3f", stats.gpu->total,
                        stats.gpu->scenePass, stats.gpu->outputPass);
        } else {
            ImGui::TextDisabled("GPU times: no timestamp support");
        }
        ImGui::PlotLines("##frames", stats.frameHistory.data(), int(stats.frameHistory.size()), 0,
                         "frame ms", 0.0f, FLT_MAX, ImVec2(0, 50));
    }
    ImGui::End();
    return requests;
}

void drawHelpOverlay(PanelState& state) {
    if (!state.help) {
        return;
    }
    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(viewport->WorkPos.x + viewport->WorkSize.x * 0.5f,
                                   viewport->WorkPos.y + viewport->WorkSize.y * 0.5f),
                            ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(0.9f);
    if (ImGui::Begin("Keys (H closes)", &state.help,
                     ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse)) {
        if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg)) {
            for (const KeyBinding& binding : keyBindings()) {
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(binding.keys.data(),
                                       binding.keys.data() + binding.keys.size());
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(binding.action.data(),
                                       binding.action.data() + binding.action.size());
            }
            ImGui::EndTable();
        }
    }
    ImGui::End();
}

}  // namespace shadelab
