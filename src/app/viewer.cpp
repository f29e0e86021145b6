#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/commands.hpp"
#include "app/context_options.hpp"
#include "app/frame_clock.hpp"
#include "app/scene_switch.hpp"
#include "app/screenshot.hpp"
#include "app/session.hpp"
#include "app/shader_reloader.hpp"
#include "app/ui/control_panel.hpp"
#include "app/ui/ui_layer.hpp"
#include "app/viewer_commands.hpp"
#include "app/viewer_input.hpp"
#include "app/window.hpp"
#include "render/frame_loop.hpp"
#include "render/msaa.hpp"
#include "render/renderer.hpp"
#include "render/swapchain.hpp"
#include "shading/registry.hpp"
#include "util/errors.hpp"
#include "util/printable.hpp"
#include "vk/context.hpp"
#include "vk/handles.hpp"

namespace shadelab {

namespace {

// The viewer anti-aliases by default: 4 samples are what every desktop GPU supports (and
// lavapipe), and cost far less than 8.
constexpr std::uint32_t kViewerMsaa = 4;

// " - MSAA 4x - aces, +1.00 EV": the anti-aliasing and output settings of the title, with
// " - deferred" before them where the last frame took the deferred path (" - deferred, fused
// output" where its compute pass also wrote the display image).
std::string displayTitle(const Session& session, const Renderer& renderer) {
    std::string path;
    if (renderer.lastPath() == RenderPath::Deferred) {
        path = renderer.lastOutputFused() ? " - deferred, fused output" : " - deferred";
    }
    return path + " - MSAA " + std::to_string(session.msaa()) + "x - " +
           describeDisplay(session.display());
}

std::string titleFor(const Session& session, const Renderer& renderer, double fps) {
    const std::size_t lights = session.lights().size();
    std::string model = describeModel(session.shading().model, session.shading().terms);
    if (session.splitRight()) {
        model += " | " + describeModel(session.splitRight()->model, session.splitRight()->terms);
    }
    char buffer[384];
    std::snprintf(
        buffer, sizeof(buffer), "shadelab - %s - %s - view %s - %zu light%s%s%s - %.0f fps",
        session.scene().name.c_str(), model.c_str(),
        std::string(rowOf(session.shading().view).name).c_str(), lights, lights == 1 ? "" : "s",
        session.animating() ? "" : " (paused)", displayTitle(session, renderer).c_str(), fps);
    return buffer;
}

// Applies a sample count the panel chose. An unsupported one cannot be chosen there, but if
// the device refuses anyway, the session goes back to what the renderer has.
void applyMsaa(Session& session, Renderer& renderer) {
    if (session.msaa() == renderer.sampleCount()) {
        return;
    }
    try {
        renderer.setSampleCount(session.msaa());
    } catch (const UserError& error) {
        std::fprintf(stderr, "shadelab: %s\n", error.what());
        session.setMsaa(renderer.sampleCount());
    }
}

// Smoothed frame timings for the panel and the title.
class FrameStats {
  public:
    void addFrame(double milliseconds) {
        stats_.frameMs =
            stats_.frameMs == 0.0 ? milliseconds : 0.9 * stats_.frameMs + 0.1 * milliseconds;
        std::rotate(stats_.frameHistory.begin(), stats_.frameHistory.begin() + 1,
                    stats_.frameHistory.end());
        stats_.frameHistory.back() = float(milliseconds);
    }
    void addGpu(const GpuFrameTimes& times) { stats_.gpu = times; }
    const ViewerStats& stats() const { return stats_; }

  private:
    ViewerStats stats_;
};

// Swaps in the shaders of a live edit, or reports why it failed (the last good ones stay).
void applyShaderUpdate(ShaderReloader::Update& update, Renderer& renderer, PanelState& panel) {
    panel.shaderErrors = update.errors;
    if (!update.errors.empty()) {
        for (const std::string& error : update.errors) {
            std::fprintf(stderr, "shadelab: %s\n", printableLine(error).c_str());
        }
        std::fflush(stderr);
        return;
    }
    renderer.replaceShaders(update.replacements);
    std::string files;
    for (const std::string& file : update.files) {
        files += (files.empty() ? "" : ", ") + file;
    }
    std::printf("shadelab: shaders reloaded: %s\n", printableLine(files).c_str());
    std::fflush(stdout);
}

void view(const ViewCommand& command, const std::shared_ptr<vk::ValidationLog>& log) {
    // Shader errors at start end the program before a window opens, as in a headless render.
    std::optional<ShaderReloader> reloader;
    if (!command.scene.shaderDir.empty()) {
        reloader.emplace(command.scene.shaderDir);
    }
    Window window(int(command.size.width), int(command.size.height), "shadelab");
    vk::ContextOptions contextOptions = contextOptionsFor(command.device, log);
    contextOptions.instanceExtensions = Window::requiredInstanceExtensions();
    contextOptions.createSurface = [&](VkInstance instance) {
        return window.createSurface(instance);
    };
    const vk::Context context(contextOptions);

    Session session(command.scene);
    const std::vector<std::uint32_t> msaaChoices =
        supportedSampleCounts(context, command.scene.hdrPrecision, Renderer::kDepthFormat);
    if (session.msaa() == 0) {
        session.setMsaa(1);
        for (const std::uint32_t samples : msaaChoices) {
            session.setMsaa(samples <= kViewerMsaa ? samples : session.msaa());
        }
    }
    Swapchain swapchain(
        context, [&] { return window.framebufferSize(); }, command.vsync);
    Renderer renderer(context, session.scene(), swapchain.format(), command.scene.hdrPrecision,
                      reloader ? reloader->initialCode() : embeddedShaderCode(), session.msaa());
    renderer.requirePath(command.scene.path);
    if (session.environment().kind != EnvironmentKind::None) {
        renderer.setEnvironment(buildEnvironmentMap(session.environment()));
    }
    FrameLoop frames(context);
    PanelState panel;
    panel.shaderDir = command.scene.shaderDir.string();
    panel.msaaChoices = msaaChoices;
    ViewerInput input(window, session, panel);
    // The window's callbacks first: the UI's GLFW backend chains to them.
    window.setCallbacks(input.callbacks([&] { swapchain.invalidate(); }));
    UiLayer ui(window, context, swapchain);
    input.setUiCapture([&] { return ui.wantsKeyboard(); }, [&] { return ui.wantsMouse(); });
    ScreenshotCapture screenshots(context);
    ViewerCommands commands(command.stdinCommands);
    std::printf("shadelab: viewing %s on %s\n", session.scene().name.c_str(),
                context.info().name.c_str());
    input.printState();

    using Clock = std::chrono::steady_clock;
    auto last = Clock::now();
    auto titleTime = last;
    int framesSinceTitle = 0;
    double fps = 0.0;
    FrameStats stats;
    window.setTitle(titleFor(session, renderer, fps));
    while (!window.shouldClose()) {
        Window::pollEvents();
        const auto now = Clock::now();
        const double frameMs = std::chrono::duration<double, std::milli>(now - last).count();
        last = now;
        stats.addFrame(frameMs);
        // The camera's step is capped after a stall, the animation's is not (frame_clock.hpp).
        input.update(frameStep(frameMs / 1000.0));

        const VkExtent2D size = window.framebufferSize();
        if (size.width == 0 || size.height == 0) {
            Window::waitEvents(0.1);  // minimized: nothing to draw into
            continue;
        }
        // A frame boundary: shaders saved since the last frame are swapped in here.
        if (reloader) {
            if (auto update = reloader->poll(now)) {
                applyShaderUpdate(*update, renderer, panel);
            }
        }
        const FrameLoop::Frame frame = frames.begin();
        if (const auto gpu = renderer.collectGpuTimes(frame.slot)) {
            stats.addGpu(*gpu);
        }
        const auto image = swapchain.acquire(frame.acquired);
        if (!image) {
            frames.cancel(frame);
            continue;
        }

        ui.beginFrame();
        const std::uint32_t msaaBefore = session.msaa();
        const DisplaySettings displayBefore = session.display();
        const PanelRequests requests = drawControlPanel(session, stats.stats(), panel);
        drawHelpOverlay(panel);
        // The frame is already acquired: a new sample count waits for the device inside
        // applyMsaa, which is fine for a rare panel change.
        applyMsaa(session, renderer);
        if (session.msaa() != msaaBefore || !(session.display() == displayBefore)) {
            input.changed();
        }
        const std::optional<ScreenshotRequest> screenshot = input.consumeScreenshot();

        const VkExtent2D extent = image->target.extent;
        renderer.record(frame.commands, frame.slot,
                        session.frameInput(float(extent.width) / float(extent.height)),
                        image->target);
        if (screenshot && !screenshot->withUi) {
            screenshots.record(frame.commands, image->target, swapchain.format(),
                               screenshot->linear ? &renderer : nullptr);
        }
        ui.record(frame.commands, swapchain, *image);
        if (screenshot && screenshot->withUi) {
            screenshots.record(frame.commands, image->target, swapchain.format(),
                               screenshot->linear ? &renderer : nullptr);
        }
        swapchain.recordPresentTransition(frame.commands, *image);
        // Colour output waits for the acquired image; the scene pass before it does not.
        frames.submit(frame, {frame.acquired, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT},
                      image->renderFinished);
        swapchain.present(*image);

        if (screenshot) {
            frames.waitAll();  // rare: a stall is fine
            try {
                for (const auto& path : screenshots.write(std::filesystem::current_path())) {
                    std::printf("shadelab: screenshot %s\n", path.c_str());
                }
            } catch (const std::exception& error) {
                std::fprintf(stderr, "shadelab: screenshot failed: %s\n",
                             printableLine(error.what()).c_str());
            }
            std::fflush(stdout);
        }
        if (requests.rebuildEnvironment) {
            try {
                renderer.setEnvironment(buildEnvironmentMap(session.environment()));
                panel.environmentError.clear();
            } catch (const std::exception& error) {
                session.environment().kind = EnvironmentKind::None;
                panel.environmentError = error.what();
                std::fprintf(stderr, "shadelab: environment not changed: %s\n", error.what());
            }
        }
        std::optional<std::string> toLoad = requests.loadScene;
        if (auto dropped = input.consumeDrop()) {
            std::snprintf(panel.loadPath, sizeof(panel.loadPath), "%s", dropped->c_str());
            toLoad = std::move(dropped);
        }
        for (const std::string& line : commands.poll()) {
            if (line.rfind("load ", 0) == 0) {
                toLoad = line.substr(5);
                std::snprintf(panel.loadPath, sizeof(panel.loadPath), "%s", toLoad->c_str());
            } else if (line == "stats") {
                std::printf("shadelab: stats frames=%llu vulkan-objects=%lld\n",
                            static_cast<unsigned long long>(frames.framesSubmitted()),
                            static_cast<long long>(vk::liveObjectCount().load()));
                std::fflush(stdout);
            } else {
                std::fprintf(stderr, "shadelab: unknown viewer command '%s' (load PATH, stats)\n",
                             printableLine(line).c_str());
            }
        }
        if (toLoad) {
            if (auto error = switchScene(session, renderer, *toLoad, command.scene.useCache)) {
                panel.loadError = *error;
                std::fprintf(stderr, "shadelab: cannot load %s\n", printableLine(*error).c_str());
            } else {
                panel.loadError.clear();
                std::printf("shadelab: loaded %s\n", session.scene().name.c_str());
                input.changed();
            }
        }

        ++framesSinceTitle;
        const double sinceTitle = std::chrono::duration<double>(now - titleTime).count();
        if (sinceTitle >= 0.5) {
            fps = framesSinceTitle / sinceTitle;
            titleTime = now;
            framesSinceTitle = 0;
            window.setTitle(titleFor(session, renderer, fps));
        } else if (input.consumeStateChanged()) {
            window.setTitle(titleFor(session, renderer, fps));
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
    return validationExitCode(command.device, *log);
}

}  // namespace shadelab
