#include "app/viewer_input.hpp"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "shading/registry.hpp"

namespace shadelab {

ViewerInput::ViewerInput(Window& window, Session& session, PanelState& panel)
    : window_(window), session_(session), panel_(panel) {}

void ViewerInput::setUiCapture(std::function<bool()> keyboard, std::function<bool()> mouse) {
    uiKeyboard_ = std::move(keyboard);
    uiMouse_ = std::move(mouse);
}

std::optional<ScreenshotRequest> ViewerInput::consumeScreenshot() {
    return std::exchange(screenshot_, std::nullopt);
}

std::optional<std::string> ViewerInput::consumeDrop() {
    return std::exchange(drop_, std::nullopt);
}

bool ViewerInput::nearDivider(double x) const {
    if (!session_.splitRight()) {
        return false;
    }
    const double column = session_.splitPosition() * double(window_.framebufferSize().width);
    return std::abs(x - column) <= 6.0;
}

void ViewerInput::onMouseButton(int button, int action) {
    if (button == GLFW_MOUSE_BUTTON_LEFT) {
        if (action == GLFW_PRESS && !uiMouse_() && haveCursor_ && nearDivider(cursor_.x)) {
            draggingDivider_ = true;
        } else if (action == GLFW_RELEASE) {
            draggingDivider_ = false;
        }
    }
    if (button == GLFW_MOUSE_BUTTON_RIGHT && action == GLFW_PRESS && !uiMouse_()) {
        mouseLook_ = !mouseLook_;
        haveCursor_ = false;
        window_.setCursorCaptured(mouseLook_);
    }
}

void ViewerInput::onCursor(double x, double y) {
    const glm::dvec2 position(x, y);
    if (mouseLook_ && haveCursor_) {
        lookDelta_ += glm::vec2(position - cursor_);
    }
    if (draggingDivider_) {
        const double width = double(std::max(window_.framebufferSize().width, 1u));
        session_.setSplitPosition(float(x / width));
    }
    cursor_ = position;
    haveCursor_ = true;
}

void ViewerInput::toggleSplit() {
    if (session_.splitRight()) {
        session_.splitRight().reset();
    } else {
        // The right half starts as the next model, so the split shows a difference at once.
        ShadingConfig right = session_.shading();
        right.model = cycled(models(), right.model, 1);
        if (!viewOffered(right.view, right.model)) {
            session_.shading().view = right.view = viewsFor(right.model).front();
        }
        session_.splitRight() = right;
    }
    changed();
}

Window::Callbacks ViewerInput::callbacks(std::function<void()> onResize) {
    Window::Callbacks callbacks;
    callbacks.key = [this](int key, int action, int mods) { onKey(key, action, mods); };
    callbacks.mouseButton = [this](int button, int action, int) { onMouseButton(button, action); };
    callbacks.cursor = [this](double x, double y) { onCursor(x, y); };
    callbacks.drop = [this](const std::vector<std::string>& paths) {
        if (!paths.empty()) {
            drop_ = paths.front();  // loaded by the viewer loop, outside the callback
        }
    };
    callbacks.framebufferResized = [onResize](int, int) { onResize(); };
    return callbacks;
}

void ViewerInput::update(const FrameStep& step) {
    CameraControls controls;
    if (uiKeyboard_()) {
        // Typing into a text field must not fly the camera.
        controls.look = std::exchange(lookDelta_, glm::vec2(0.0f));
        session_.camera().update(controls, step.cameraSeconds);
        session_.advance(step.animationSeconds);
        return;
    }
    controls.forward = float(window_.keyDown(GLFW_KEY_W)) - float(window_.keyDown(GLFW_KEY_S));
    controls.right = float(window_.keyDown(GLFW_KEY_D)) - float(window_.keyDown(GLFW_KEY_A));
    controls.up = float(window_.keyDown(GLFW_KEY_E)) - float(window_.keyDown(GLFW_KEY_Q));
    controls.fast = window_.keyDown(GLFW_KEY_LEFT_SHIFT) || window_.keyDown(GLFW_KEY_RIGHT_SHIFT);
    controls.slow =
        window_.keyDown(GLFW_KEY_LEFT_CONTROL) || window_.keyDown(GLFW_KEY_RIGHT_CONTROL);
    controls.look = lookDelta_;
    lookDelta_ = glm::vec2(0.0f);
    session_.camera().update(controls, step.cameraSeconds);
    session_.advance(step.animationSeconds);
}

bool ViewerInput::consumeStateChanged() {
    return std::exchange(stateChanged_, false);
}

void ViewerInput::changed() {
    stateChanged_ = true;
    printState();
}

void ViewerInput::printState() const {
    const ShadingConfig& shading = session_.shading();
    const std::string split = session_.splitRight() ? describeModel(session_.splitRight()->model,
                                                                    session_.splitRight()->terms)
                                                    : "off";
    std::printf(
        "shadelab: state shading=%s view=%s lights=%zu animation=%s markers=%s "
        "panel=%s split=%s\n",
        describeModel(shading.model, shading.terms).c_str(),
        std::string(rowOf(shading.view).name).c_str(), session_.lights().size(),
        session_.animating() ? "on" : "off", session_.lightMarkers() ? "on" : "off",
        panel_.visible ? "on" : "off", split.c_str());
    std::fflush(stdout);
}

void ViewerInput::onKey(int key, int action, int mods) {
    if (action != GLFW_PRESS || uiKeyboard_()) {
        return;
    }
    const int step = (mods & GLFW_MOD_SHIFT) ? -1 : 1;
    switch (key) {
        case GLFW_KEY_ESCAPE:
            window_.requestClose();
            break;
        case GLFW_KEY_M:
            cycleModel(step);
            break;
        case GLFW_KEY_V:
            cycleView(step);
            break;
        case GLFW_KEY_N:
            cycleTerm(session_.shading().terms.ndf, ndfs(), step);
            break;
        case GLFW_KEY_G:
            cycleTerm(session_.shading().terms.masking, maskings(), step);
            break;
        case GLFW_KEY_B:
            cycleTerm(session_.shading().terms.diffuse, diffuses(), step);
            break;
        case GLFW_KEY_SPACE:
            session_.setAnimating(!session_.animating());
            changed();
            break;
        case GLFW_KEY_L:
            session_.setLightMarkers(!session_.lightMarkers());
            changed();
            break;
        case GLFW_KEY_1:
        case GLFW_KEY_2:
        case GLFW_KEY_3:
        case GLFW_KEY_4:
        case GLFW_KEY_5:
        case GLFW_KEY_6:
        case GLFW_KEY_7:
        case GLFW_KEY_8:
        case GLFW_KEY_9:
            session_.setActiveLights(std::size_t(key - GLFW_KEY_0));
            changed();
            session_.printLights(stdout);
            std::fflush(stdout);
            break;
        case GLFW_KEY_X:
            toggleSplit();
            break;
        case GLFW_KEY_F1:
            panel_.visible = !panel_.visible;
            changed();
            break;
        case GLFW_KEY_H:
            panel_.help = !panel_.help;
            break;
        case GLFW_KEY_F12:
            screenshot_ =
                ScreenshotRequest{(mods & GLFW_MOD_SHIFT) != 0, (mods & GLFW_MOD_CONTROL) != 0};
            break;
        case GLFW_KEY_C: {
            const FlyCamera& camera = session_.camera();
            const glm::vec3 target = camera.position + camera.forward();
            std::printf(
                "shadelab: camera --camera-pos %.4f,%.4f,%.4f --camera-target %.4f,%.4f,%.4f\n",
                camera.position.x, camera.position.y, camera.position.z, target.x, target.y,
                target.z);
            std::fflush(stdout);
            break;
        }
        default:
            break;
    }
}

void ViewerInput::cycleModel(int step) {
    ShadingConfig& shading = session_.shading();
    shading.model = cycled(models(), shading.model, step);
    if (!viewOffered(shading.view, shading.model) ||
        (session_.splitRight() && !viewOffered(shading.view, session_.splitRight()->model))) {
        shading.view = viewsFor(shading.model).front();  // "final"
    }
    if (session_.splitRight()) {
        session_.splitRight()->view = shading.view;
    }
    changed();
}

template <typename Term, typename Row>
void ViewerInput::cycleTerm(Term& term, std::span<const Row> rows, int step) {
    ShadingConfig& shading = session_.shading();
    if (!takesChosenTerms(shading.model)) {
        // Terms are pbr-custom's: switch to it first, keeping the current choice.
        shading.model = ShadingModel::PbrCustom;
    } else {
        term = cycled(rows, term, step);
    }
    changed();
}

void ViewerInput::cycleView(int step) {
    ShadingConfig& shading = session_.shading();
    std::vector<View> views = viewsFor(shading.model);
    if (session_.splitRight()) {  // only views both halves have
        const ShadingModel right = session_.splitRight()->model;
        std::erase_if(views, [&](View id) { return !viewOffered(id, right); });
    }
    const auto found = std::find(views.begin(), views.end(), shading.view);
    const int count = int(views.size());
    const int current = found == views.end() ? 0 : int(found - views.begin());
    shading.view = views[std::size_t((current + step + count) % count)];
    if (session_.splitRight()) {
        session_.splitRight()->view = shading.view;
    }
    changed();
}

}  // namespace shadelab
