// `shadelab bench`: renders headless for a number of frames and reports GPU pass times from
// timestamp queries, CPU times per frame and the load split, as a table and optionally JSON.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>

#include "app/commands.hpp"
#include "app/context_options.hpp"
#include "app/session.hpp"
#include "io/replacing_file.hpp"
#include "render/headless.hpp"
#include "render/msaa.hpp"
#include "shading/registry.hpp"
#include "util/build_info.hpp"
#include "util/errors.hpp"
#include "util/statistics.hpp"
#include "vk/context.hpp"
#include "vk/device_select.hpp"

namespace shadelab {

namespace {

// The environment's precomputation steps, timed once before the measured frames.
struct EnvironmentTimes {
    double mapMs = 0.0;
    double uploadMs = 0.0;  // upload + irradiance
    double prefilterMs = 0.0;
    double albedoTableMs = 0.0;
};

struct BenchResults {
    std::optional<EnvironmentTimes> environment;  // none without an environment
    Summary gpuScene;
    Summary gpuVisibility;  // the deferred path's visibility pass (part of gpuScene)
    Summary gpuOutput;
    Summary gpuFrame;
    Summary cpuRecord;
    Summary frameInterval;
    double fps = 0.0;
    bool gpuTimes = false;
};

std::string jsonString(const std::string& text) {
    std::string out = "\"";
    for (const char c : text) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (static_cast<unsigned char>(c) < 0x20) {
            char escaped[8];
            std::snprintf(escaped, sizeof(escaped), "\\u%04x", c);
            out += escaped;
        } else {
            out += c;
        }
    }
    return out + "\"";
}

std::string jsonSummary(const Summary& s) {
    char buffer[256];
    std::snprintf(buffer, sizeof(buffer),
                  "{\"median\": %.6f, \"p95\": %.6f, \"mean\": %.6f, \"min\": %.6f, \"max\": %.6f, "
                  "\"samples\": %zu}",
                  s.median, s.p95, s.mean, s.min, s.max, s.count);
    return buffer;
}

// How the last frame's display image was made: by the output pass, or by the deferred
// compute pass itself and copied in ("GPU output pass ms" is then the copy).
const char* outputName(const Renderer& renderer) {
    return renderer.lastOutputFused() ? "fused" : "pass";
}

const char* renderPathName(RenderPath path) {
    return path == RenderPath::Deferred ? "deferred" : "forward";
}

// Where the last frame's deferred shading ran, or "none" for a forward frame.
const char* deferredShadingName(const Renderer& renderer) {
    if (renderer.lastPath() != RenderPath::Deferred) {
        return "none";
    }
    return renderer.lastDeferredShading() == DeferredShading::Fragment ? "fragment" : "compute";
}

const char* backfaceCullingName(BackfaceCulling culling) {
    return culling == BackfaceCulling::Auto ? "auto" : "off";
}

std::size_t closedDrawCount(const Scene& scene) {
    return std::size_t(std::count_if(scene.draws.begin(), scene.draws.end(),
                                     [](const DrawRange& draw) { return draw.closed; }));
}

void writeJson(ReplacingFile& file, const BenchCommand& command, const vk::Context& context,
               const Session& session, const Renderer& renderer, const BenchResults& results) {
    const Scene& scene = session.scene();
    const vk::DeviceInfo& device = context.info();
    std::ostringstream out;
    out << "{\n";
    out << "  \"git_commit\": " << jsonString(gitCommit()) << ",\n";
    out << "  \"device\": {\"name\": " << jsonString(device.name)
        << ", \"driver\": " << jsonString(device.driver)
        << ", \"type\": " << jsonString(vk::deviceTypeName(device.type))
        << ", \"timestamp_period_ns\": " << device.limits.timestampPeriod
        << ", \"timestamp_valid_bits\": " << device.timestampValidBits << "},\n";
    out << "  \"resolution\": {\"width\": " << command.size.width
        << ", \"height\": " << command.size.height << "},\n";
    out << "  \"shading\": "
        << jsonString(describeModel(session.shading().model, session.shading().terms))
        << ",\n  \"view\": " << jsonString(std::string(rowOf(session.shading().view).name))
        << ",\n  \"lights\": " << session.lights().size() << ",\n";
    out << "  \"msaa\": " << renderer.sampleCount()
        << ",\n  \"hdr_format\": " << jsonString(hdrFormatName(renderer.hdrPrecision()))
        << ",\n  \"path\": " << jsonString(renderPathName(renderer.lastPath()))
        << ",\n  \"deferred_shading\": " << jsonString(deferredShadingName(renderer))
        << ",\n  \"output\": " << jsonString(outputName(renderer)) << ",\n  \"backface_culling\": "
        << jsonString(backfaceCullingName(session.backfaceCulling()))
        << ",\n  \"closed_draws\": " << closedDrawCount(scene) << ",\n";
    out << "  \"scene\": {\"name\": " << jsonString(scene.name)
        << ", \"vertices\": " << scene.vertices.size()
        << ", \"triangles\": " << scene.triangleCount()
        << ", \"materials\": " << scene.materials.size()
        << ", \"draw_calls\": " << scene.draws.size() << "},\n";
    out << "  \"frames\": " << command.frames << ",\n  \"warmup\": " << command.warmup << ",\n";
    out << "  \"load\": {\"cache_hit\": " << (scene.load.cacheHit ? "true" : "false")
        << ", \"read_ms\": " << scene.load.readMs << ", \"process_ms\": " << scene.load.processMs
        << ", \"texture_decode_ms\": " << scene.load.textureMs
        << ", \"upload_ms\": " << renderer.uploadMilliseconds()
        << ", \"texture_staging_ms\": " << renderer.gpuScene().textures.timings.stagingMs
        << ", \"texture_copy_ms\": " << renderer.gpuScene().textures.timings.copyMs
        << ", \"texture_mip_ms\": "
        << (renderer.gpuScene().textures.timings.gpuMips
                ? renderer.gpuScene().textures.timings.gpuMipMs
                : renderer.gpuScene().textures.timings.cpuMipMs)
        << "},\n";
    out << "  \"environment_ms\": ";
    if (const std::optional<EnvironmentTimes>& e = results.environment) {
        out << "{\"map\": " << e->mapMs << ", \"upload_irradiance\": " << e->uploadMs
            << ", \"prefilter\": " << e->prefilterMs << ", \"albedo_table\": " << e->albedoTableMs
            << "},\n";
    } else {
        out << "null,\n";
    }
    out << "  \"gpu_ms\": ";
    if (results.gpuTimes) {
        out << "{\"scene_pass\": " << jsonSummary(results.gpuScene)
            << ", \"visibility_pass\": " << jsonSummary(results.gpuVisibility)
            << ", \"output_pass\": " << jsonSummary(results.gpuOutput)
            << ", \"frame\": " << jsonSummary(results.gpuFrame) << "},\n";
    } else {
        out << "null,\n";
    }
    out << "  \"cpu_ms\": {\"record\": " << jsonSummary(results.cpuRecord)
        << ", \"frame_interval\": " << jsonSummary(results.frameInterval) << "},\n";
    out << "  \"fps\": " << results.fps << "\n}\n";
    file.write(out.str());
    file.commit();
}

void printRow(const char* name, const Summary& s) {
    std::printf("  %-20s %10.3f %10.3f\n", name, s.median, s.p95);
}

void bench(const BenchCommand& command, const std::shared_ptr<vk::ValidationLog>& log) {
    // Opened first, so an unwritable path is reported before the run, not after it.
    std::optional<ReplacingFile> jsonFile;
    if (!command.json.empty()) {
        jsonFile.emplace(command.json);
    }
    const ShaderCode shaders = shaderCodeFor(command.scene.shaderDir);  // errors before the device
    const vk::Context context(contextOptionsFor(command.device, log));
    Session session(command.scene);
    const VkExtent2D extent{command.size.width, command.size.height};
    HeadlessRenderer headless(context, session.scene(), extent, command.scene.hdrPrecision, shaders,
                              command.scene.msaa);
    headless.renderer().requirePath(command.scene.path);
    const float aspect = float(extent.width) / float(extent.height);

    using Clock = std::chrono::steady_clock;
    // The environment's precomputation, timed step by step before the measured frames.
    BenchResults results;
    if (session.environment().kind != EnvironmentKind::None) {
        const auto buildStart = Clock::now();
        const EnvironmentMap map = buildEnvironmentMap(session.environment());
        const double buildMs =
            std::chrono::duration<double, std::milli>(Clock::now() - buildStart).count();
        EnvironmentResources& environment = headless.renderer().environment();
        headless.renderer().setEnvironment(map);
        const ShadingConfig& shading = session.shading();
        const Ndf ndf = shading.model == ShadingModel::BlinnPhong
                            ? Ndf::BlinnPhong
                            : effectiveTerms(shading.model, shading.terms).ndf;
        const double prefilterMs = environment.prefilter(ndf);
        const double tableMs = environment.computeAlbedoTable(shading.model, shading.terms);
        results.environment =
            EnvironmentTimes{buildMs, environment.lastUploadMilliseconds(), prefilterMs, tableMs};
    }
    const int total = command.warmup + command.frames;
    std::vector<double> gpuScene, gpuVisibility, gpuOutput, gpuFrame, cpuRecord, intervals;
    std::vector<Clock::time_point> starts;
    starts.reserve(std::size_t(total));
    int lastProgress = -1;
    headless.render(
        [&](int frame) {
            starts.push_back(Clock::now());
            const int percent = 100 * (frame + 1) / total;
            if (percent / 10 != lastProgress / 10) {
                std::fprintf(stderr, "\rshadelab: bench frame %d/%d (%d%%)", frame + 1, total,
                             percent);
                std::fflush(stderr);
                lastProgress = percent;
            }
            return session.frameInput(aspect);
        },
        total,
        [&](const HeadlessRenderer::FrameReport& report) {
            if (report.frame < command.warmup) {
                return;
            }
            cpuRecord.push_back(report.cpuMs);
            if (report.gpu) {
                gpuScene.push_back(report.gpu->scenePass);
                gpuVisibility.push_back(report.gpu->visibilityPass);
                gpuOutput.push_back(report.gpu->outputPass);
                gpuFrame.push_back(report.gpu->total);
            }
        });
    std::fprintf(stderr, "\n");
    for (std::size_t i = std::size_t(command.warmup) + 1; i < starts.size(); ++i) {
        intervals.push_back(
            std::chrono::duration<double, std::milli>(starts[i] - starts[i - 1]).count());
    }

    results.gpuTimes = !gpuFrame.empty();
    results.gpuScene = summarize(gpuScene);
    results.gpuVisibility = summarize(gpuVisibility);
    results.gpuOutput = summarize(gpuOutput);
    results.gpuFrame = summarize(gpuFrame);
    results.cpuRecord = summarize(cpuRecord);
    results.frameInterval = summarize(intervals);
    results.fps = results.frameInterval.median > 0 ? 1000.0 / results.frameInterval.median : 0.0;

    const Scene& scene = session.scene();
    std::printf("shadelab bench: %s, %ux%u, %s, view %s, %zu light%s, %d frames (+%d warm-up)\n",
                scene.name.c_str(), extent.width, extent.height,
                describeModel(session.shading().model, session.shading().terms).c_str(),
                std::string(rowOf(session.shading().view).name).c_str(), session.lights().size(),
                session.lights().size() == 1 ? "" : "s", command.frames, command.warmup);
    std::printf("device: %s (%s), commit %s\n", context.info().name.c_str(),
                context.info().driver.c_str(), gitCommit());
    std::printf("scene: %zu vertices, %zu triangles, %zu materials, %zu draw calls\n",
                scene.vertices.size(), scene.triangleCount(), scene.materials.size(),
                scene.draws.size());
    const Renderer& renderer = headless.renderer();
    const bool deferred = renderer.lastPath() == RenderPath::Deferred;
    std::printf("targets: MSAA %ux, HDR %s, path %s%s%s, output %s\n", renderer.sampleCount(),
                hdrFormatName(renderer.hdrPrecision()), renderPathName(renderer.lastPath()),
                deferred ? " shading in " : "", deferred ? deferredShadingName(renderer) : "",
                outputName(renderer));
    std::printf("back-face culling: %s (%zu of %zu draws closed)\n",
                backfaceCullingName(session.backfaceCulling()), closedDrawCount(scene),
                scene.draws.size());
    std::printf("  %-20s %10s %10s\n", "", "median", "p95");
    if (results.gpuTimes) {
        printRow("GPU scene pass ms", results.gpuScene);
        if (headless.renderer().lastPath() == RenderPath::Deferred) {
            printRow("  visibility pass ms", results.gpuVisibility);
        }
        printRow("GPU output pass ms", results.gpuOutput);
        printRow("GPU frame ms", results.gpuFrame);
    } else {
        std::printf("  GPU times: not available (the queue has no timestamp support)\n");
    }
    if (const std::optional<EnvironmentTimes>& e = results.environment) {
        std::printf(
            "environment: map %.1f ms, upload + irradiance %.1f ms, prefilter %.1f ms, albedo "
            "table %.1f ms\n",
            e->mapMs, e->uploadMs, e->prefilterMs, e->albedoTableMs);
    }
    printRow("CPU record ms", results.cpuRecord);
    printRow("frame interval ms", results.frameInterval);
    std::printf("  %-20s %10.1f\n", "frames per second", results.fps);
    std::printf(
        "load: %s %.1f ms, process %.1f ms (closed-mesh check %.1f ms), texture decode "
        "%.1f ms, upload %.1f ms\n",
        scene.load.cacheHit ? "cache read" : "parse", scene.load.readMs, scene.load.processMs,
        scene.load.closedCheckMs, scene.load.textureMs, headless.renderer().uploadMilliseconds());
    const TextureUploadTimings& textures = headless.renderer().gpuScene().textures.timings;
    std::printf("textures: staging %.1f ms, copies %.1f ms, mip chains %.1f ms (%s)\n",
                textures.stagingMs, textures.copyMs,
                textures.gpuMips ? textures.gpuMipMs : textures.cpuMipMs,
                textures.gpuMips ? "GPU blits" : "CPU box filter");
    if (!command.json.empty()) {
        writeJson(*jsonFile, command, context, session, headless.renderer(), results);
        std::printf("wrote %s\n", command.json.string().c_str());
    }
}

}  // namespace

int runBench(const BenchCommand& command) {
    const auto log = std::make_shared<vk::ValidationLog>();
    bench(command, log);
    return validationExitCode(command.device, *log);
}

}  // namespace shadelab
