#include <cctype>
#include <chrono>
#include <cstdio>
#include <memory>

#include "app/commands.hpp"
#include "app/context_options.hpp"
#include "app/session.hpp"
#include "io/image_files.hpp"
#include "render/headless.hpp"
#include "vk/context.hpp"

namespace shadelab {

namespace {

void render(const RenderCommand& command, const std::shared_ptr<vk::ValidationLog>& log) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    const ShaderCode shaders = shaderCodeFor(command.scene.shaderDir);  // errors before the device
    const vk::Context context(contextOptionsFor(command.device, log));

    Session session(command.scene);
    const VkExtent2D extent{command.size.width, command.size.height};
    HeadlessRenderer renderer(context, session.scene(), extent, command.scene.hdrPrecision, shaders,
                              command.scene.msaa);
    renderer.renderer().requirePath(command.scene.path);
    if (session.environment().kind != EnvironmentKind::None) {
        renderer.renderer().setEnvironment(buildEnvironmentMap(session.environment()));
    }
    // Frame i shows animation time T (i + 1) / N; the last frame is exactly T, so the image
    // does not depend on how many frames led up to it.
    const SceneOptions& options = command.scene;
    const float aspect = float(extent.width) / float(extent.height);
    const FrameImages images = renderer.render(
        [&](int frame) {
            if (options.animate) {
                session.setTime(frame + 1 == options.frames
                                    ? options.time
                                    : options.time * double(frame + 1) / double(options.frames));
            }
            return session.frameInput(aspect);
        },
        options.frames);

    if (imageFileKind(command.output) == ImageFileKind::Pfm) {
        writePfm(command.output, images.width, images.height, images.linear);
    } else {
        writePng(command.output, images.width, images.height, images.display);
    }
    if (command.verbose) {
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        std::printf("device: %s (%s)\n", context.info().name.c_str(),
                    context.info().driver.c_str());
        session.printSummary(stdout);
        std::printf("wrote %s (%ux%u) in %.1f ms\n", command.output.string().c_str(), images.width,
                    images.height, ms);
    }
}

}  // namespace

int runRender(const RenderCommand& command) {
    const auto log = std::make_shared<vk::ValidationLog>();
    render(command, log);  // the context is gone when this returns
    return validationExitCode(command.device, *log);
}

}  // namespace shadelab
