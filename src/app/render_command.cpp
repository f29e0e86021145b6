#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "app/commands.hpp"
#include "app/context_options.hpp"
#include "app/session.hpp"
#include "app/supersample.hpp"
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

    const VkExtent2D extent = supersampledExtent(command.size, command.supersample,
                                                 context.info().limits.maxImageDimension2D);
    Session session(command.scene);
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

    const bool pfm = imageFileKind(command.output) == ImageFileKind::Pfm;
    if (command.supersample == 1) {
        if (pfm) {
            writePfm(command.output, images.width, images.height, images.linear);
        } else {
            writePng(command.output, images.width, images.height, images.display);
        }
    } else {
        // Supersampling averages radiance: the linear HDR image is box-filtered, and the PNG is
        // that average tone mapped and encoded on the CPU as the output pass would (the GPU's
        // display image holds each sample already tone mapped, whose mean is not the mean
        // radiance's). The split view's divider is drawn at its place in the final image.
        const std::uint32_t width = command.size.width;
        const std::uint32_t height = command.size.height;
        const std::vector<float> linear =
            boxFilter(images.linear, width, height, command.supersample);
        if (pfm) {
            writePfm(command.output, width, height, linear);
        } else {
            const int divider =
                session.splitRight()
                    ? int(std::lround(std::clamp(session.splitPosition(), 0.0f, 1.0f) *
                                      float(width)))
                    : -1;
            writePng(command.output, width, height,
                     encodeDisplay(linear, width, height, session.display(), divider));
        }
    }
    if (command.verbose) {
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        std::printf("device: %s (%s)\n", context.info().name.c_str(),
                    context.info().driver.c_str());
        session.printSummary(stdout);
        if (command.supersample > 1) {
            std::printf("supersample: %ux, rendered %ux%u, box-filtered in linear radiance\n",
                        command.supersample, images.width, images.height);
        }
        std::printf("wrote %s (%ux%u) in %.1f ms\n", command.output.string().c_str(),
                    command.size.width, command.size.height, ms);
    }
}

}  // namespace

int runRender(const RenderCommand& command) {
    const auto log = std::make_shared<vk::ValidationLog>();
    render(command, log);  // the context is gone when this returns
    return validationExitCode(command.device, *log);
}

}  // namespace shadelab
