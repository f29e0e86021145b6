#pragma once

#include <functional>

#include "app/session.hpp"
#include "app/window.hpp"

namespace shadelab {

// Maps keyboard and mouse input to the session: camera motion, shading model and view
// switching. Every state change is printed as one "shadelab: state ..." line on stdout, so
// scripts driving the window can follow it.
class ViewerInput {
  public:
    ViewerInput(Window& window, Session& session);

    // Window callbacks; `onResize` is called when the framebuffer size changes.
    Window::Callbacks callbacks(std::function<void()> onResize);
    // Applies held keys and mouse motion for a frame lasting `seconds`.
    void update(float seconds);
    // True once after any change the window title shows.
    bool consumeStateChanged();
    void printState() const;

  private:
    void onKey(int key, int action, int mods);
    void cycleModel(int step);
    void cycleView(int step);
    // N, G and B cycle pbr-custom's NDF, masking and diffuse term.
    template <typename Term>
    void cycleTerm(Term& term, std::size_t count, int step);
    void changed();

    Window& window_;
    Session& session_;
    bool mouseLook_ = false;
    bool haveCursor_ = false;
    glm::dvec2 cursor_{0.0};
    glm::vec2 lookDelta_{0.0f};
    bool stateChanged_ = false;
};

}  // namespace shadelab
