#include "app/window.hpp"

#include <GLFW/glfw3.h>

#include <string>

#include "util/errors.hpp"
#include "vk/check.hpp"
#include "vk/fault_injection.hpp"

namespace shadelab {

namespace {

std::string& lastGlfwError() {
    static std::string error;
    return error;
}

void onGlfwError(int /*code*/, const char* description) {
    lastGlfwError() = description;
}

}  // namespace

Window::Window(int width, int height, const std::string& title) {
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit()) {
        throw UserError("cannot open a window (" + lastGlfwError() +
                        "); without a display use `shadelab render`");
    }
    if (!glfwVulkanSupported()) {
        glfwTerminate();
        throw UserError("GLFW found no Vulkan loader; install libvulkan1");
    }
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (window_ == nullptr) {
        glfwTerminate();
        throw UserError("cannot create a window: " + lastGlfwError());
    }
    glfwSetWindowUserPointer(window_, this);
    glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int mods) {
        if (auto& callback = from(w).callbacks_.key) {
            callback(key, action, mods);
        }
    });
    glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int mods) {
        if (auto& callback = from(w).callbacks_.mouseButton) {
            callback(button, action, mods);
        }
    });
    glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) {
        if (auto& callback = from(w).callbacks_.cursor) {
            callback(x, y);
        }
    });
    glfwSetScrollCallback(window_, [](GLFWwindow* w, double dx, double dy) {
        if (auto& callback = from(w).callbacks_.scroll) {
            callback(dx, dy);
        }
    });
    glfwSetFramebufferSizeCallback(window_, [](GLFWwindow* w, int fbWidth, int fbHeight) {
        if (auto& callback = from(w).callbacks_.framebufferResized) {
            callback(fbWidth, fbHeight);
        }
    });
    glfwSetDropCallback(window_, [](GLFWwindow* w, int count, const char** paths) {
        if (auto& callback = from(w).callbacks_.drop) {
            callback(std::vector<std::string>(paths, paths + count));
        }
    });
}

Window::~Window() {
    if (window_ != nullptr) {
        glfwDestroyWindow(window_);
    }
    glfwTerminate();
}

Window& Window::from(GLFWwindow* window) {
    return *static_cast<Window*>(glfwGetWindowUserPointer(window));
}

std::vector<std::string> Window::requiredInstanceExtensions() {
    std::uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    if (names == nullptr) {
        throw UserError("GLFW cannot create Vulkan surfaces here: " + lastGlfwError());
    }
    return {names, names + count};
}

VkSurfaceKHR Window::createSurface(VkInstance instance) const {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    VK_CHECK(glfwCreateWindowSurface(instance, window_, nullptr, &surface));
    return surface;
}

VkExtent2D Window::framebufferSize() const {
    int width = 0;
    int height = 0;
    glfwGetFramebufferSize(window_, &width, &height);
    return vk::faultAdjustedFramebuffer({static_cast<std::uint32_t>(width > 0 ? width : 0),
                                         static_cast<std::uint32_t>(height > 0 ? height : 0)});
}

bool Window::shouldClose() const {
    return glfwWindowShouldClose(window_);
}
void Window::requestClose() {
    glfwSetWindowShouldClose(window_, GLFW_TRUE);
}
void Window::setTitle(const std::string& title) {
    glfwSetWindowTitle(window_, title.c_str());
}

void Window::setCursorCaptured(bool captured) {
    glfwSetInputMode(window_, GLFW_CURSOR, captured ? GLFW_CURSOR_DISABLED : GLFW_CURSOR_NORMAL);
}

bool Window::keyDown(int key) const {
    return glfwGetKey(window_, key) == GLFW_PRESS;
}

void Window::pollEvents() {
    glfwPollEvents();
}
void Window::waitEvents(double timeoutSeconds) {
    glfwWaitEventsTimeout(timeoutSeconds);
}

}  // namespace shadelab
