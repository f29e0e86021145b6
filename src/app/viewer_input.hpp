#pragma once

#include <functional>
#include <optional>
#include <span>
#include <string>

#include "app/frame_clock.hpp"
#include "app/session.hpp"
#include "app/ui/control_panel.hpp"
#include "app/window.hpp"

namespace shadelab {

// What a screenshot key asked for.
struct ScreenshotRequest {
    bool linear = false;  // Shift+F12: also the linear PFM
    bool withUi = false;  // Ctrl+F12: the window as shown, panel included
};

// Maps keyboard and mouse input to the session and the panel: camera motion, model, term and
// view switching, lights, split view, screenshots. Every state change is printed as one
// "shadelab: state ..." line on stdout, so scripts driving the window can follow it. While
// the UI uses the keyboard or mouse (a text field, a slider), the bindings keep out of its way.
class ViewerInput {
  public:
    ViewerInput(Window& window, Session& session, PanelState& panel);

    // Window callbacks; `onResize` is called when the framebuffer size changes.
    Window::Callbacks callbacks(std::function<void()> onResize);
    // Predicates that tell whether the UI currently owns the keyboard / the mouse.
    void setUiCapture(std::function<bool()> keyboard, std::function<bool()> mouse);
    // Applies held keys and mouse motion to the camera, and advances the animation, for one
    // frame's step.
    void update(const FrameStep& step);
    // True once after any change the window title shows.
    bool consumeStateChanged();
    std::optional<ScreenshotRequest> consumeScreenshot();
    // A file dropped on the window, once.
    std::optional<std::string> consumeDrop();
    void printState() const;
    // Call after a change made elsewhere (the panel), so the title and log follow.
    void changed();

  private:
    void onKey(int key, int action, int mods);
    void onMouseButton(int button, int action, int mods);
    void onCursor(double x, double y);
    void onScroll(double steps);
    void cycleModel(int step);
    void cycleView(int step);
    void toggleSplit();
    // N, G and B cycle pbr-custom's NDF, masking and diffuse term.
    template <typename Term, typename Row>
    void cycleTerm(Term PbrTerms::*term, std::span<const Row> rows, int step);
    bool nearDivider(double x) const;

    Window& window_;
    Session& session_;
    PanelState& panel_;
    std::function<bool()> uiKeyboard_ = [] { return false; };
    std::function<bool()> uiMouse_ = [] { return false; };
    bool mouseLook_ = false;
    bool draggingDivider_ = false;
    bool orbiting_ = false;  // left-drag
    int panButton_ = -1;     // the button of a pan drag (middle, or Shift+left); -1: none
    bool haveCursor_ = false;
    glm::dvec2 cursor_{0.0};
    glm::vec2 lookDelta_{0.0f};
    bool stateChanged_ = false;
    std::optional<ScreenshotRequest> screenshot_;
    std::optional<std::string> drop_;
};

}  // namespace shadelab
