#include "cli/cli.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/session.hpp"
#include "cli/value_parsers.hpp"
#include "io/image_files.hpp"
#include "render/msaa.hpp"
#include "shading/registry.hpp"
#include "shading/tone_mapping.hpp"
#include "util/errors.hpp"

namespace shadelab {

namespace {

#ifdef SHADELAB_DEFAULT_VALIDATION
constexpr bool kValidationByDefault = true;
#else
constexpr bool kValidationByDefault = false;
#endif

// Option values as typed; turned into typed options once parsing succeeded.
struct DeviceTexts {
    bool validation = kValidationByDefault;
    bool noValidation = false;
    std::string device;
};

// The PBR term choices of pbr-custom; empty means the default (ggx, cook-torrance, lambert).
struct TermTexts {
    std::string ndf;
    std::string masking;
    std::string diffuse;
    std::string multiscatter;
};

struct SceneTexts {
    std::string scene;
    std::string cameraPosition;
    std::string cameraTarget;
    std::string fov = "50";
    std::string shading = "pbr";
    std::string view = "final";
    std::string ambient = "0.02,0.02,0.02";
    std::vector<std::string> lights;
    std::string lightCount;
    std::string time = "0";
    std::string frames = "1";
    bool noAnimate = false;
    bool noCache = false;
    bool lightMarkers = false;
    bool noLightMarkers = false;
    std::string background = "0.015,0.015,0.02";
    std::string split;
    std::string splitAt = "0.5";
    std::string hdrFormat = "rgba32f";
    std::string backfaceCulling = "auto";
    std::string fusedOutput = "auto";
    std::string deferredShading = "auto";
    std::string path = "auto";
    std::string shaderDir;
    std::string msaa;  // empty: the command's default
    std::string exposure = "0";
    std::string tonemap = "clamp";
    TermTexts terms;
    std::string environment = "none";
    std::string sunDirection = "0.35,0.6,-0.72";
    std::string environmentRotation = "0";
    std::string environmentIntensity = "1";
    bool skybox = false;
    bool noSkybox = false;
};

std::string viewHelp() {
    std::string help = "what to show: ";
    for (const ViewRow& view : views()) {
        help += std::string(view.name) +
                (view.scope == ViewScope::MicrofacetModels ? " (PBR only)" : "") + ", ";
    }
    help.resize(help.size() - 2);
    return help;
}

// The choices, and for each masking term derived for one NDF, the NDFs it does not match.
std::string maskingHelp() {
    std::string help = "pbr-custom's masking term: " + joinNames(maskingChoices()) + " (default " +
                       std::string(rowOf(PbrTerms{}.masking).name) + ")";
    for (const MaskingRow& masking : maskings()) {
        std::string foreign;
        for (const NdfRow& ndf : ndfs()) {
            if (!maskingMatches(masking.id, ndf.id)) {
                foreign += (foreign.empty() ? "" : ", ") + std::string(ndf.name);
            }
        }
        if (!foreign.empty()) {
            help += "; " + std::string(masking.name) +
                    " is not the matching masking function for " + foreign;
        }
    }
    return help;
}

void addDeviceOptions(CLI::App* command, DeviceTexts& texts) {
    command->add_flag("--validation", texts.validation,
                      "turn on the Khronos validation layer with synchronization validation; "
                      "any message makes the exit code non-zero (default: off, on in debug "
                      "builds)");
    command->add_flag("--no-validation", texts.noValidation,
                      "turn validation off (for debug builds, where it is on by default)");
    command->add_option("--device", texts.device,
                        "Vulkan device: index or part of its name (default: the best "
                        "fitting; discrete > integrated > virtual > CPU)");
}

void addTermOptions(CLI::App* command, TermTexts& texts) {
    command->add_option("--ndf", texts.ndf,
                        "pbr-custom's normal distribution: " + joinNames(ndfChoices()) +
                            " (default " + std::string(rowOf(PbrTerms{}.ndf).name) + ")");
    command->add_option("--masking", texts.masking, maskingHelp());
    command->add_option("--diffuse", texts.diffuse,
                        "pbr-custom's diffuse term: " + joinNames(diffuseChoices()) + " (default " +
                            std::string(rowOf(PbrTerms{}.diffuse).name) + ")");
    command->add_option("--multiscatter", texts.multiscatter,
                        "pbr-custom's multiple-scattering energy compensation (Kulla-Conty): "
                        "off|on (default off)");
}

std::uint32_t parseName(const char* option, const std::string& text,
                        const std::vector<NamedValue>& table) {
    const auto value = valueOf(table, text);
    if (!value) {
        throw UsageError(std::string(option) + " " + text + ": expected one of " +
                         joinNames(table, ", "));
    }
    return *value;
}

PbrTerms toTerms(const TermTexts& texts, ShadingModel model) {
    PbrTerms terms;
    const bool chosen = !texts.ndf.empty() || !texts.masking.empty() || !texts.diffuse.empty() ||
                        !texts.multiscatter.empty();
    if (chosen && !takesChosenTerms(model)) {
        throw UsageError(
            "--ndf, --masking, --diffuse and --multiscatter choose pbr-custom's terms; add "
            "--shading pbr-custom");
    }
    if (!texts.ndf.empty()) {
        terms.ndf = Ndf(parseName("--ndf", texts.ndf, ndfChoices()));
    }
    if (!texts.masking.empty()) {
        terms.masking = Masking(parseName("--masking", texts.masking, maskingChoices()));
    }
    if (!texts.diffuse.empty()) {
        terms.diffuse = DiffuseTerm(parseName("--diffuse", texts.diffuse, diffuseChoices()));
    }
    if (!texts.multiscatter.empty()) {
        if (texts.multiscatter != "on" && texts.multiscatter != "off") {
            throw UsageError("--multiscatter " + texts.multiscatter + ": expected off or on");
        }
        terms.multiscatter = texts.multiscatter == "on";
    }
    return terms;
}

ShadingModel toModel(const std::string& text) {
    return ShadingModel(parseName("--shading", text, modelChoices()));
}

// Anti-aliasing and the output pass's exposure and tone mapping.
void addDisplayOptions(CLI::App* command, SceneTexts& texts) {
    command->add_option("--msaa", texts.msaa,
                        "MSAA samples per pixel: 1, 2, 4 or 8, as the device supports "
                        "(default: 4 in the viewer, 1 headless, where the tests need exact "
                        "per-pixel shading); PFM pixels are the average of their samples");
    command->add_option("--exposure", texts.exposure,
                        "exposure in EV, -20 to 20: the image is scaled by 2^EV before tone "
                        "mapping (PNG and window; the PFM stays the unscaled radiance)");
    command->add_option("--tonemap", texts.tonemap,
                        "tone mapper of the displayed image: " + joinNames(toneMapperNames()));
}

std::uint32_t parseMsaa(const std::string& text, std::uint32_t byDefault) {
    if (text.empty()) {
        return byDefault;
    }
    const auto samples = std::uint32_t(parseInteger("--msaa", text, 1, 8));
    for (const std::uint32_t choice : kMsaaChoices) {
        if (choice == samples) {
            return samples;
        }
    }
    throw UsageError("--msaa " + text + ": expected 1, 2, 4 or 8");
}

void addSceneOptions(CLI::App* command, SceneTexts& texts) {
    command->add_option("scene", texts.scene,
                        "OBJ file to load (default: the built-in material-test scene)");
    command->add_option("--camera-pos", texts.cameraPosition,
                        "camera position X,Y,Z (default: framing the scene's bounds)");
    command->add_option("--camera-target", texts.cameraTarget,
                        "point the camera looks at X,Y,Z (default: the scene's centre)");
    command->add_option("--fov", texts.fov, "vertical field of view in degrees");
    command->add_option("--shading", texts.shading, "shading model: " + joinNames(modelChoices()));
    command->add_option("--view", texts.view, viewHelp());
    command->add_option("--ambient", texts.ambient, "scene ambient light c_ambient R,G,B");
    command->add_option("--light", texts.lights,
                        "a point light X,Y,Z:R,G,B; repeat for more; replaces the generated "
                        "lights (light 0 at 0,9.3,-3 with colour 1,1,0.8, then a coloured ring)");
    command->add_option("--lights", texts.lightCount,
                        "number of active lights, 0 to " + std::to_string(kMaxLights) +
                            " (default 1, or all --light lights)");
    command->add_option("--time", texts.time, "animation time in seconds (0: start positions)");
    command->add_flag("--no-cache", texts.noCache,
                      "parse the OBJ even if the mesh cache ($XDG_CACHE_HOME/shadelab) has it");
    command->add_flag("--no-animate", texts.noAnimate, "keep the lights at their start positions");
    command->add_flag("--light-markers", texts.lightMarkers,
                      "draw a dot in each light's colour at its position (default: on in the "
                      "viewer, off in headless renders)");
    command->add_flag("--no-light-markers", texts.noLightMarkers, "do not draw light markers");
    command->add_option("--background", texts.background,
                        "linear background colour R,G,B where no geometry is drawn");
    addTermOptions(command, texts.terms);
    command->add_option("--environment", texts.environment,
                        "light from an environment instead of the constant ambient: none, sky "
                        "(procedural, Preetham 1999), uniform:R,G,B, or an equirectangular "
                        "FILE.hdr / FILE.exr");
    command->add_option("--sun-dir", texts.sunDirection,
                        "direction towards the sun of the sky X,Y,Z (Y > 0: above the horizon)");
    command->add_option("--environment-rotation", texts.environmentRotation,
                        "turn the environment about the vertical axis, in degrees");
    command->add_option("--environment-intensity", texts.environmentIntensity,
                        "scale the environment's radiance");
    command->add_flag("--skybox", texts.skybox,
                      "draw the environment behind the scene (the default with an environment)");
    command->add_flag("--no-skybox", texts.noSkybox,
                      "show --background behind the scene even with an environment");
    command->add_option(
        "--split", texts.split,
        "A/B split view A,B: the left part shaded with A, the right with B; "
        "each MODEL[:NDF[:MASKING[:DIFFUSE[:MULTISCATTER]]]], terms for pbr-custom, e.g. "
        "pbr,pbr-custom:beckmann:smith-ggx");
    command->add_option("--split-at", texts.splitAt,
                        "where the split view divides, as a fraction of the width");
    command->add_option("--hdr-format", texts.hdrFormat,
                        "the scene pass's target: rgba32f (exact), or rgba16f (half the bytes "
                        "per pixel; PFM values rounded to half precision)");
    command->add_option("--backface-culling", texts.backfaceCulling,
                        "auto (default): also cull the back faces of closed meshes seen from "
                        "outside, which cannot change the image; off: cull only those of "
                        "single-sided glTF materials, for comparisons");
    command->add_option("--fused-output", texts.fusedOutput,
                        "auto (default): deferred frames with nothing drawn forward over them "
                        "write the display image in their compute pass; off: always run the "
                        "output pass, for comparisons");
    command->add_option("--deferred-shading", texts.deferredShading,
                        "auto (default), compute or fragment: how deferred frames shade: a "
                        "compute pass over a visibility buffer of triangle IDs, or a fullscreen "
                        "draw over a G-buffer of the interpolated inputs, which shades only the "
                        "pixels with geometry (untextured scenes at 1x; other frames use "
                        "compute). auto: fragment on CPU devices, compute on GPUs");
    command->add_option("--path", texts.path,
                        "auto (default), forward or deferred: how the scene is shaded "
                        "(README, \"Render paths\"); deferred shades the visible triangles once "
                        "per pixel in a compute pass; auto is forward for now");
    command->add_option("--shader-dir", texts.shaderDir,
                        "compile the GLSL shaders of this folder at start (the viewer: again "
                        "whenever one is saved) instead of using the built-in SPIR-V");
    addDisplayOptions(command, texts);
}

EnvironmentSettings toEnvironmentSettings(const SceneTexts& texts) {
    EnvironmentSettings settings;
    const std::string& text = texts.environment;
    if (text == "none") {
        settings.kind = EnvironmentKind::None;
    } else if (text == "sky") {
        settings.kind = EnvironmentKind::Sky;
    } else if (text.rfind("uniform:", 0) == 0) {
        settings.kind = EnvironmentKind::Uniform;
        settings.uniformRadiance = parseColor("--environment uniform", text.substr(8));
    } else if (text.empty()) {
        throw UsageError("--environment: expected none, sky, uniform:R,G,B or a .hdr/.exr file");
    } else {
        settings.kind = EnvironmentKind::File;
        settings.file = text;
    }
    const glm::vec3 sun = parseVec3("--sun-dir", texts.sunDirection);
    if (!(sun.y > 0.0f) || !(glm::length(sun) > 0.0f)) {
        throw UsageError("--sun-dir " + texts.sunDirection +
                         ": the sun must be above the horizon (Y > 0)");
    }
    settings.sunDirection = glm::normalize(sun);
    settings.rotationDegrees = float(
        parseNumber("--environment-rotation", texts.environmentRotation, -360000.0, 360000.0));
    settings.intensity =
        float(parseNumber("--environment-intensity", texts.environmentIntensity, 0.0, 1e6));
    if (texts.skybox && texts.noSkybox) {
        throw UsageError("--skybox and --no-skybox contradict each other");
    }
    settings.skybox = !texts.noSkybox;
    return settings;
}

// "MODEL[:NDF[:MASKING[:DIFFUSE[:MULTISCATTER]]]]" of --split.
ShadingConfig parseSplitPart(const std::string& whole, const std::string& part, View view) {
    std::vector<std::string> fields;
    std::size_t start = 0;
    while (true) {
        const std::size_t colon = part.find(':', start);
        fields.push_back(part.substr(start, colon == std::string::npos ? colon : colon - start));
        if (colon == std::string::npos) {
            break;
        }
        start = colon + 1;
    }
    if (fields.size() > 5) {
        throw UsageError("--split " + whole +
                         ": expected MODEL[:NDF[:MASKING[:DIFFUSE[:MULTISCATTER]]]]");
    }
    ShadingConfig config;
    config.model = toModel(fields[0]);
    TermTexts terms;
    terms.ndf = fields.size() > 1 ? fields[1] : "";
    terms.masking = fields.size() > 2 ? fields[2] : "";
    terms.diffuse = fields.size() > 3 ? fields[3] : "";
    terms.multiscatter = fields.size() > 4 ? fields[4] : "";
    config.terms = toTerms(terms, config.model);
    if (!Session::viewFits(view, config, std::nullopt)) {
        throw UsageError("--split " + whole + ": the view needs a PBR model on both sides");
    }
    config.view = view;
    return config;
}

DeviceOptions toDeviceOptions(const DeviceTexts& texts) {
    DeviceOptions options;
    options.validation = texts.validation && !texts.noValidation;
    options.device = texts.device;
    return options;
}

// The viewer draws light markers unless told not to, and anti-aliases by default; headless
// renders do either only when asked.
SceneOptions toSceneOptions(const SceneTexts& texts, bool markersByDefault,
                            std::uint32_t msaaByDefault) {
    SceneOptions options;
    options.scene = texts.scene;
    if (!texts.cameraPosition.empty()) {
        options.cameraPosition = parseVec3("--camera-pos", texts.cameraPosition);
    }
    if (!texts.cameraTarget.empty()) {
        options.cameraTarget = parseVec3("--camera-target", texts.cameraTarget);
    }
    if (options.cameraPosition && options.cameraTarget &&
        *options.cameraPosition == *options.cameraTarget) {
        throw UsageError("--camera-target must differ from --camera-pos");
    }
    options.fovDegrees = float(parseNumber("--fov", texts.fov, 1.0, 170.0));
    options.shading.model = toModel(texts.shading);
    options.shading.terms = toTerms(texts.terms, options.shading.model);
    const View view = View(parseName("--view", texts.view, viewChoices()));
    if (!Session::viewFits(view, options.shading, std::nullopt)) {
        throw UsageError("--view " + texts.view +
                         " needs a PBR model (--shading pbr or pbr-custom)");
    }
    options.shading.view = view;
    options.ambient = parseColor("--ambient", texts.ambient);
    for (const auto& light : texts.lights) {
        options.lights.push_back(parseLight("--light", light));
    }
    if (!texts.lightCount.empty()) {
        const long long available = options.lights.empty() ? kMaxLights : options.lights.size();
        options.lightCount = std::size_t(parseInteger("--lights", texts.lightCount, 0, available));
    }
    options.time = parseNumber("--time", texts.time, 0.0, 1e9);
    options.frames = int(parseInteger("--frames", texts.frames, 1, 100000));
    options.animate = !texts.noAnimate;
    options.useCache = !texts.noCache;
    options.lightMarkers = markersByDefault ? !texts.noLightMarkers : texts.lightMarkers;
    options.background = parseColor("--background", texts.background);
    if (!texts.split.empty()) {
        const std::size_t comma = texts.split.find(',');
        if (comma == std::string::npos || texts.split.find(',', comma + 1) != std::string::npos) {
            throw UsageError("--split " + texts.split + ": expected two configurations A,B");
        }
        options.shading =
            parseSplitPart(texts.split, texts.split.substr(0, comma), options.shading.view);
        options.splitRight =
            parseSplitPart(texts.split, texts.split.substr(comma + 1), options.shading.view);
    }
    options.splitPosition = float(parseNumber("--split-at", texts.splitAt, 0.0, 1.0));
    options.environment = toEnvironmentSettings(texts);
    options.shaderDir = texts.shaderDir;
    if (texts.hdrFormat == "rgba16f") {
        options.hdrPrecision = HdrPrecision::Float16;
    } else if (texts.hdrFormat != "rgba32f") {
        throw UsageError("--hdr-format " + texts.hdrFormat + ": expected rgba32f or rgba16f");
    }
    if (texts.backfaceCulling == "off") {
        options.backfaceCulling = BackfaceCulling::Off;
    } else if (texts.backfaceCulling != "auto") {
        throw UsageError("--backface-culling " + texts.backfaceCulling + ": expected auto or off");
    }
    if (texts.fusedOutput == "off") {
        options.fusedOutput = FusedOutput::Off;
    } else if (texts.fusedOutput != "auto") {
        throw UsageError("--fused-output " + texts.fusedOutput + ": expected auto or off");
    }
    if (texts.deferredShading == "compute") {
        options.deferredShading = DeferredShading::Compute;
    } else if (texts.deferredShading == "fragment") {
        options.deferredShading = DeferredShading::Fragment;
    } else if (texts.deferredShading != "auto") {
        throw UsageError("--deferred-shading " + texts.deferredShading +
                         ": expected auto, compute or fragment");
    }
    if (texts.path == "forward") {
        options.path = RenderPath::Forward;
    } else if (texts.path == "deferred") {
        options.path = RenderPath::Deferred;
    } else if (texts.path != "auto") {
        throw UsageError("--path " + texts.path + ": expected auto, forward or deferred");
    }
    options.msaa = parseMsaa(texts.msaa, msaaByDefault);
    options.display.exposure = float(parseNumber("--exposure", texts.exposure, -20.0, 20.0));
    options.display.toneMapper =
        ToneMapper(parseName("--tonemap", texts.tonemap, toneMapperNames()));
    return options;
}

bool isSubcommandName(const std::string& argument) {
    return argument == "view" || argument == "render" || argument == "bench" ||
           argument == "generate-materialtest" || argument == "generate-texturetest" ||
           argument == "generate-city" || argument == "generate-spheres" || argument == "albedo";
}

}  // namespace

int runCli(int argc, char** argv) {
    CLI::App app{"shadelab: a Vulkan lab for real-time shading models", "shadelab"};
    app.set_version_flag("--version", "shadelab 0.1.0");
    app.require_subcommand(0, 1);
    app.option_defaults()->always_capture_default();
    app.footer(
        "Without a command, shadelab runs `view` with the arguments given (`shadelab "
        "model.obj --validation`). Each command's options and their defaults: shadelab "
        "COMMAND --help.");

    DeviceTexts viewDevice;
    SceneTexts viewScene;
    std::string viewSize = "1280x720";
    bool noVsync = false;
    CLI::App* view =
        app.add_subcommand("view", "open the interactive viewer (the default command)");
    view->option_defaults()->always_capture_default();
    addSceneOptions(view, viewScene);
    view->add_option("--size", viewSize, "initial window size WIDTHxHEIGHT");
    view->add_flag("--no-vsync", noVsync, "present without waiting for vertical sync");
    bool stdinCommands = false;
    view->add_flag("--stdin-commands", stdinCommands,
                   "read commands from standard input between frames, one a line: "
                   "'load PATH' loads a scene, 'stats' prints frames and live Vulkan objects");
    addDeviceOptions(view, viewDevice);

    DeviceTexts renderDevice;
    SceneTexts renderScene;
    std::string renderSize = "1280x720";
    std::string output;
    std::string supersample = "1";
    bool verbose = false;
    CLI::App* render = app.add_subcommand("render", "render one image headless");
    render->option_defaults()->always_capture_default();
    addSceneOptions(render, renderScene);
    render
        ->add_option("--output,-o", output,
                     "image to write: .png (sRGB, as displayed) or .pfm (linear float RGB)")
        ->required();
    render->add_option("--size", renderSize, "image size WIDTHxHEIGHT");
    render->add_option("--supersample", supersample,
                       "supersampling N, 1 to " + std::to_string(kMaxSupersample) +
                           ": render at N times the width and height and average each N x N "
                           "block in linear radiance (the PFM), then tone map and encode the "
                           "average (the PNG); combines with --msaa");
    render->add_flag("--verbose,-v", verbose, "print device, scene, camera, lights and timing");
    render->add_option("--frames", renderScene.frames,
                       "frames to render, stepping the animation clock by TIME/FRAMES each; "
                       "the image is the same for any count");
    addDeviceOptions(render, renderDevice);

    std::string directory = ".";
    CLI::App* generate = app.add_subcommand(
        "generate-materialtest", "write the built-in material-test scene as materialtest.obj/.mtl");
    generate->add_option("directory", directory, "folder to write into");

    std::string textureDirectory = ".";
    CLI::App* textureTest = app.add_subcommand(
        "generate-texturetest",
        "write the textured material-test scene (texturetest.obj/.mtl and PNG textures)");
    textureTest->add_option("directory", textureDirectory, "folder to write into");

    DeviceTexts benchDevice;
    SceneTexts benchScene;
    std::string benchSize = "1920x1080";
    std::string benchFrames = "300";
    std::string benchWarmup = "30";
    std::string benchJson;
    CLI::App* benchApp = app.add_subcommand(
        "bench", "render headless and report GPU pass times, CPU times and load times");
    benchApp->option_defaults()->always_capture_default();
    addSceneOptions(benchApp, benchScene);
    benchApp->add_option("--size", benchSize, "image size WIDTHxHEIGHT");
    benchApp->add_option("--frames", benchFrames, "measured frames");
    benchApp->add_option("--warmup", benchWarmup, "frames rendered before measuring");
    benchApp->add_option("--json", benchJson, "also write the results as JSON to this file");
    addDeviceOptions(benchApp, benchDevice);

    std::string cityDirectory = ".";
    std::string cityTriangles = "1000000";
    std::string cityMaterials = "128";
    CLI::App* city = app.add_subcommand(
        "generate-city", "write a large benchmark scene (city.obj/.mtl) of boxes and domes");
    city->option_defaults()->always_capture_default();
    city->add_option("directory", cityDirectory, "folder to write into");
    city->add_option("--triangles", cityTriangles, "at least this many triangles");
    city->add_option("--materials", cityMaterials, "number of materials");

    std::string spheresDirectory = ".";
    CLI::App* spheres = app.add_subcommand(
        "generate-spheres",
        "write the sphere grid of Sascha Willems' pbrbasic (spheres.obj/.mtl): 7x7 spheres of "
        "4512 triangles, metalness by row, roughness by column; spheres.obj's first lines give "
        "the --light and --camera options that light and frame it as pbrbasic does");
    spheres->add_option("directory", spheresDirectory, "folder to write into");

    std::string albedoShading = "pbr";
    TermTexts albedoTerms;
    std::string albedoColor = "1,1,1";
    std::string albedoSpecular = "1,1,1";
    std::string albedoMetalness = "0";
    std::string albedoShininess = "1,8,32,256,1000";
    std::string albedoNDotV = "0.05,0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.8,0.9,1";
    bool albedoCsv = false;
    CLI::App* albedo = app.add_subcommand(
        "albedo", "tabulate a model's directional albedo (reflected fraction of incident light)");
    albedo->option_defaults()->always_capture_default();
    albedo->add_option("--shading", albedoShading, "shading model: " + joinNames(modelChoices()));
    addTermOptions(albedo, albedoTerms);
    albedo->add_option("--color", albedoColor, "c_diff / c_mat R,G,B");
    albedo->add_option("--specular", albedoSpecular, "Blinn-Phong c_spec R,G,B");
    albedo->add_option("--metalness", albedoMetalness, "PBR metalness M");
    albedo->add_option("--shininess", albedoShininess, "shininess values (rows)");
    albedo->add_option("--n-dot-v", albedoNDotV, "view cosines (columns)");
    albedo->add_flag("--csv", albedoCsv, "print CSV with per-channel diffuse and specular parts");

    // `shadelab [SCENE] [options]` means `shadelab view [SCENE] [options]`.
    std::vector<std::string> arguments(argv + 1, argv + argc);
    const bool wantsTopLevel =
        !arguments.empty() &&
        (arguments[0] == "-h" || arguments[0] == "--help" || arguments[0] == "--version");
    if (!wantsTopLevel && (arguments.empty() || !isSubcommandName(arguments[0]))) {
        arguments.insert(arguments.begin(), "view");
    }
    std::reverse(arguments.begin(), arguments.end());  // CLI11 takes them last-first
    try {
        app.parse(arguments);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        throw UsageError(std::string(e.what()) + " (see shadelab --help)");
    }

    if (*generate) {
        return runGenerateMaterialTest(directory);
    }
    if (*textureTest) {
        return runGenerateTextureTest(textureDirectory);
    }
    if (*benchApp) {
        BenchCommand command;
        command.device = toDeviceOptions(benchDevice);
        command.scene = toSceneOptions(benchScene, false, 1);
        command.size = parseSize("--size", benchSize);
        command.frames = int(parseInteger("--frames", benchFrames, 1, 1000000));
        command.warmup = int(parseInteger("--warmup", benchWarmup, 0, 1000000));
        command.json = benchJson;
        return runBench(command);
    }
    if (*city) {
        GenerateCityCommand command;
        command.directory = cityDirectory;
        command.triangles = std::size_t(parseInteger("--triangles", cityTriangles, 1, 100000000));
        command.materials = std::size_t(parseInteger("--materials", cityMaterials, 1, 100000));
        return runGenerateCity(command);
    }
    if (*spheres) {
        return runGenerateSpheres(spheresDirectory);
    }
    if (*albedo) {
        AlbedoCommand command;
        command.model = toModel(albedoShading);
        command.terms = toTerms(albedoTerms, command.model);
        command.material.diffuse = parseColor("--color", albedoColor);
        command.material.specular = parseColor("--specular", albedoSpecular);
        command.material.metalness = float(parseNumber("--metalness", albedoMetalness, 0, 1));
        command.shininess = parseNumberList("--shininess", albedoShininess, 0, 1e6);
        command.nDotV = parseNumberList("--n-dot-v", albedoNDotV, 0, 1);
        command.csv = albedoCsv;
        return runAlbedo(command);
    }
    if (*render) {
        RenderCommand command;
        command.device = toDeviceOptions(renderDevice);
        command.scene = toSceneOptions(renderScene, false, 1);
        command.size = parseSize("--size", renderSize);
        command.supersample =
            std::uint32_t(parseInteger("--supersample", supersample, 1, kMaxSupersample));
        if (std::max(command.size.width, command.size.height) * command.supersample >
            kMaxImageDimension) {
            throw UsageError("--supersample " + supersample + ": " + renderSize + " times " +
                             supersample + " exceeds " + std::to_string(kMaxImageDimension) +
                             " pixels in width or height");
        }
        command.output = output;
        if (!imageFileKind(command.output)) {
            throw UsageError("--output " + output + ": the file name must end in .png or .pfm");
        }
        command.verbose = verbose;
        return runRender(command);
    }
    ViewCommand command;
    command.device = toDeviceOptions(viewDevice);
    command.scene = toSceneOptions(viewScene, true, 0);
    command.size = parseSize("--size", viewSize);
    command.vsync = !noVsync;
    command.stdinCommands = stdinCommands;
    return runViewer(command);
}

}  // namespace shadelab
