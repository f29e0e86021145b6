#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdio>
#include <memory>

#include "app/commands.hpp"
#include "app/session.hpp"
#include "app/viewer_input.hpp"
#include "app/window.hpp"
#include "render/frame_loop.hpp"
#include "render/renderer.hpp"
#include "render/swapchain.hpp"
#include "render/views.hpp"
#include "vk/context.hpp"

namespace shadelab {

namespace {

std::string titleFor(const Session& session, double fps) {
    const std::size_t lights = session.lights().size();
    char buffer[256];
    std::snprintf(buffer, sizeof(buffer), "shadelab - %s - %s - view %s - %zu light%s%s - %.0f fps",
                  session.scene().name.c_str(),
                  describeModel(session.shading().model, session.shading().terms).c_str(),
                  std::string(viewInfo(session.shading().view).name).c_str(), lights,
                  lights == 1 ? "" : "s", session.animating() ? "" : " (paused)", fps);
    return buffer;
}

void view(const ViewCommand& command, const std::shared_ptr<vk::ValidationLog>& log) {
    Window window(int(command.size.width), int(command.size.height), "shadelab");
    vk::ContextOptions contextOptions;
    contextOptions.validation = command.device.validation;
    contextOptions.deviceSelector = command.device.device;
    contextOptions.instanceExtensions = Window::requiredInstanceExtensions();
    contextOptions.createSurface = [&](VkInstance instance) {
        return window.createSurface(instance);
    };
    contextOptions.log = log;
    const vk::Context context(contextOptions);

    Session session(command.scene);
    Swapchain swapchain(
        context, [&] { return window.framebufferSize(); }, command.vsync);
    Renderer renderer(context, session.scene(), swapchain.format());
    FrameLoop frames(context);
    ViewerInput input(window, session);
    std::printf("shadelab: viewing %s on %s\n", session.scene().name.c_str(),
                context.info().name.c_str());
    input.printState();
    std::fflush(stdout);

    window.setCallbacks(input.callbacks([&] { swapchain.invalidate(); }));

    using Clock = std::chrono::steady_clock;
    auto last = Clock::now();
    auto titleTime = last;
    int framesSinceTitle = 0;
    double fps = 0.0;
    window.setTitle(titleFor(session, fps));
    while (!window.shouldClose()) {
        Window::pollEvents();
        const auto now = Clock::now();
        // Clamp long stalls (window drag, breakpoint) so the camera does not jump.
        const float seconds = std::min(std::chrono::duration<float>(now - last).count(), 0.25f);
        last = now;
        input.update(seconds);

        const VkExtent2D size = window.framebufferSize();
        if (size.width == 0 || size.height == 0) {
            Window::waitEvents(0.1);  // minimized: nothing to draw into
            continue;
        }
        const FrameLoop::Frame frame = frames.begin();
        const auto image = swapchain.acquire(frame.acquired);
        if (!image) {
            frames.cancel(frame);
            continue;
        }
        const VkExtent2D extent = image->target.extent;
        renderer.record(frame.commands, frame.slot,
                        session.frameInput(float(extent.width) / float(extent.height)),
                        image->target);
        swapchain.recordPresentTransition(frame.commands, *image);
        // Colour output waits for the acquired image; the scene pass before it does not.
        frames.submit(frame, {frame.acquired, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT},
                      image->renderFinished);
        swapchain.present(*image);

        ++framesSinceTitle;
        const double sinceTitle = std::chrono::duration<double>(now - titleTime).count();
        if (sinceTitle >= 0.5) {
            fps = framesSinceTitle / sinceTitle;
            titleTime = now;
            framesSinceTitle = 0;
            window.setTitle(titleFor(session, fps));
        } else if (input.consumeStateChanged()) {
            window.setTitle(titleFor(session, fps));
        }
    }
    frames.waitAll();
    std::printf("shadelab: %llu frames, %llu swapchain recreations\n",
                static_cast<unsigned long long>(frames.framesSubmitted()),
                static_cast<unsigned long long>(swapchain.recreations()));
}

}  // namespace

int runViewer(const ViewCommand& command) {
    const auto log = std::make_shared<vk::ValidationLog>();
    view(command, log);
    return reportValidation(command.device.validation, *log);
}

}  // namespace shadelab
