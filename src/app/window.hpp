#pragma once

#include <volk.h>

#include <functional>
#include <string>
#include <vector>

struct GLFWwindow;

namespace shadelab {

// A GLFW window for Vulkan rendering (no client API) and its input events.
class Window {
  public:
    struct Callbacks {
        std::function<void(int key, int action, int mods)> key;
        std::function<void(int button, int action, int mods)> mouseButton;
        std::function<void(double x, double y)> cursor;
        std::function<void(double dx, double dy)> scroll;  // wheel steps
        std::function<void(int width, int height)> framebufferResized;
        std::function<void(const std::vector<std::string>& paths)> drop;
    };

    // Throws UserError when no window can be opened (e.g. no display).
    Window(int width, int height, const std::string& title);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    // Instance extensions GLFW needs for window surfaces.
    static std::vector<std::string> requiredInstanceExtensions();
    VkSurfaceKHR createSurface(VkInstance instance) const;

    void setCallbacks(Callbacks callbacks) { callbacks_ = std::move(callbacks); }
    VkExtent2D framebufferSize() const;
    bool shouldClose() const;
    void requestClose();
    void setTitle(const std::string& title);
    void setCursorCaptured(bool captured);
    bool keyDown(int key) const;
    GLFWwindow* handle() const { return window_; }

    static void pollEvents();
    static void waitEvents(double timeoutSeconds);

  private:
    static Window& from(GLFWwindow* window);

    GLFWwindow* window_ = nullptr;
    Callbacks callbacks_;
};

}  // namespace shadelab
