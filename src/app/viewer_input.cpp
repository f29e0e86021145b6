#include "app/viewer_input.hpp"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "app/key_bindings.hpp"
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

void ViewerInput::onMouseButton(int button, int action, int mods) {
    if (action == GLFW_RELEASE) {
        if (button == GLFW_MOUSE_BUTTON_LEFT) {
            draggingDivider_ = false;
            orbiting_ = false;
        }
        if (button == panButton_) {
            panButton_ = -1;
        }
        return;
    }
    if (action != GLFW_PRESS || uiMouse_()) {
        return;
    }
    if (button == GLFW_MOUSE_BUTTON_LEFT) {
        // A press on the split-view divider drags it; anywhere else the left button orbits
        // (with Shift: pans).
        if (haveCursor_ && nearDivider(cursor_.x)) {
            draggingDivider_ = true;
        } else if (mods & GLFW_MOD_SHIFT) {
            panButton_ = button;
        } else {
            orbiting_ = true;
        }
    }
    if (button == GLFW_MOUSE_BUTTON_MIDDLE) {
        panButton_ = button;
    }
    if (button == GLFW_MOUSE_BUTTON_RIGHT) {
        mouseLook_ = !mouseLook_;
        haveCursor_ = false;
        window_.setCursorCaptured(mouseLook_);
    }
}

void ViewerInput::onCursor(double x, double y) {
    const glm::dvec2 position(x, y);
    const glm::vec2 delta = haveCursor_ ? glm::vec2(position - cursor_) : glm::vec2(0.0f);
    if (mouseLook_ && haveCursor_) {
        lookDelta_ += delta;
    }
    if (draggingDivider_) {
        const double width = double(std::max(window_.framebufferSize().width, 1u));
        session_.setSplitPosition(float(x / width));
    } else if (!mouseLook_ && orbiting_) {
        session_.orbit().orbit(session_.camera(), delta);
    } else if (!mouseLook_ && panButton_ >= 0) {
        session_.orbit().pan(session_.camera(), delta, float(window_.framebufferSize().height));
    }
    cursor_ = position;
    haveCursor_ = true;
}

void ViewerInput::onScroll(double steps) {
    if (!uiMouse_()) {
        session_.orbit().zoom(session_.camera(), float(steps));
    }
}

void ViewerInput::toggleSplit() {
    if (session_.splitRight()) {
        session_.setSplitRight(std::nullopt);
    } else {
        // The right half starts as the next model, so the split shows a difference at once.
        ShadingConfig right = session_.shading();
        right.model = cycled(models(), right.model, 1);
        session_.setSplitRight(right);
    }
    changed();
}

Window::Callbacks ViewerInput::callbacks(std::function<void()> onResize) {
    Window::Callbacks callbacks;
    callbacks.key = [this](int key, int action, int mods) { onKey(key, action, mods); };
    callbacks.mouseButton = [this](int button, int action, int mods) {
        onMouseButton(button, action, mods);
    };
    callbacks.cursor = [this](double x, double y) { onCursor(x, y); };
    callbacks.scroll = [this](double, double dy) { onScroll(dy); };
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
    if (controls.forward != 0.0f || controls.right != 0.0f || controls.up != 0.0f ||
        controls.look != glm::vec2(0.0f)) {
        session_.orbit().follow(session_.camera());  // the target moves with the fly camera
    }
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
        "panel=%s split=%s msaa=%u tonemap=%s exposure=%+.2f\n",
        describeModel(shading.model, shading.terms).c_str(),
        std::string(rowOf(shading.view).name).c_str(), session_.lights().size(),
        session_.animating() ? "on" : "off", session_.lightMarkers() ? "on" : "off",
        panel_.visible ? "on" : "off", split.c_str(), session_.msaa(),
        std::string(nameOf(toneMapperNames(), std::uint32_t(session_.display().toneMapper)))
            .c_str(),
        double(session_.display().exposure));
    std::fflush(stdout);
}

void ViewerInput::onKey(int key, int action, int mods) {
    if (action != GLFW_PRESS || uiKeyboard_()) {
        return;
    }
    const int step = (mods & GLFW_MOD_SHIFT) ? -1 : 1;
    switch (commandForKey(key)) {
        case KeyCommand::Quit:
            window_.requestClose();
            break;
        case KeyCommand::FrameModel:
            session_.orbit().frameAll(session_.camera(), session_.scene().bounds);
            break;
        case KeyCommand::CycleModel:
            cycleModel(step);
            break;
        case KeyCommand::CycleView:
            cycleView(step);
            break;
        case KeyCommand::CycleNdf:
            cycleTerm(&PbrTerms::ndf, ndfs(), step);
            break;
        case KeyCommand::CycleMasking:
            cycleTerm(&PbrTerms::masking, maskings(), step);
            break;
        case KeyCommand::CycleDiffuse:
            cycleTerm(&PbrTerms::diffuse, diffuses(), step);
            break;
        case KeyCommand::ToggleMultiscatter: {
            ShadingConfig shading = session_.shading();
            if (!takesChosenTerms(shading.model)) {
                shading.model = ShadingModel::PbrCustom;  // as the term keys do
            } else {
                shading.terms.multiscatter = !shading.terms.multiscatter;
            }
            session_.setShading(shading);
            changed();
            break;
        }
        case KeyCommand::ToggleAnimation:
            session_.setAnimating(!session_.animating());
            changed();
            break;
        case KeyCommand::ToggleMarkers:
            session_.setLightMarkers(!session_.lightMarkers());
            changed();
            break;
        case KeyCommand::SetLightCount:
            session_.setActiveLights(std::size_t(key - GLFW_KEY_0));
            changed();
            session_.printLights(stdout);
            std::fflush(stdout);
            break;
        case KeyCommand::ToggleSplit:
            toggleSplit();
            break;
        case KeyCommand::TogglePanel:
            panel_.visible = !panel_.visible;
            changed();
            break;
        case KeyCommand::ToggleHelp:
            panel_.help = !panel_.help;
            break;
        case KeyCommand::Screenshot:
            screenshot_ =
                ScreenshotRequest{(mods & GLFW_MOD_SHIFT) != 0, (mods & GLFW_MOD_CONTROL) != 0};
            break;
        case KeyCommand::PrintCamera: {
            const FlyCamera& camera = session_.camera();
            const glm::vec3 target = camera.position + camera.forward();
            std::printf(
                "shadelab: camera --camera-pos %.4f,%.4f,%.4f --camera-target %.4f,%.4f,%.4f\n",
                camera.position.x, camera.position.y, camera.position.z, target.x, target.y,
                target.z);
            std::fflush(stdout);
            break;
        }
        case KeyCommand::None:
            break;
    }
}

void ViewerInput::cycleModel(int step) {
    ShadingConfig shading = session_.shading();
    shading.model = cycled(models(), shading.model, step);
    session_.setShading(shading);
    changed();
}

template <typename Term, typename Row>
void ViewerInput::cycleTerm(Term PbrTerms::*term, std::span<const Row> rows, int step) {
    ShadingConfig shading = session_.shading();
    if (!takesChosenTerms(shading.model)) {
        // Terms are pbr-custom's: switch to it first, keeping the current choice.
        shading.model = ShadingModel::PbrCustom;
    } else {
        shading.terms.*term = cycled(rows, shading.terms.*term, step);
    }
    session_.setShading(shading);
    changed();
}

void ViewerInput::cycleView(int step) {
    const std::vector<View> views = session_.views();
    const auto found = std::find(views.begin(), views.end(), session_.shading().view);
    const int count = int(views.size());
    const int current = found == views.end() ? 0 : int(found - views.begin());
    session_.setView(views[std::size_t((current + step + count) % count)]);
    changed();
}

}  // namespace shadelab
