#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "render/frame_input.hpp"
#include "scene/environment.hpp"
#include "scene/scene.hpp"
#include "shading/registry.hpp"

namespace shadelab {

// An image or window size in pixels.
struct ImageSize {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
};
inline constexpr std::uint32_t kMaxImageDimension = 16384;
inline constexpr std::uint32_t kMaxSupersample = 4;  // render --supersample 1..4

// Options shared by every command that opens a Vulkan device.
struct DeviceOptions {
    bool validation = false;
    std::string device;  // --device: index or name substring
};

// What both the viewer and a headless render show, before any runtime change.
struct SceneOptions {
    std::string scene;     // empty: the built-in material-test scene
    bool useCache = true;  // --no-cache: always parse the OBJ
    std::optional<glm::vec3> cameraPosition;
    std::optional<glm::vec3> cameraTarget;
    float fovDegrees = 50.0f;
    ShadingConfig shading{ShadingModel::Pbr, View::Final, {}};
    std::optional<ShadingConfig> splitRight;  // --split A,B: B; `shading` is then A
    float splitPosition = 0.5f;
    glm::vec3 ambient{0.02f};               // c_ambient
    std::vector<PointLight> lights;         // explicit --light lights; empty: the light rig
    std::optional<std::size_t> lightCount;  // --lights; default 1 (or all explicit lights)
    double time = 0.0;                      // --time: animation time in seconds
    int frames = 1;                         // --frames: headless frames to reach `time`
    bool animate = true;                    // false: lights stay at their start positions
    bool lightMarkers = false;              // draw a dot at each active light
    HdrPrecision hdrPrecision = HdrPrecision::Float32;        // --hdr-format
    BackfaceCulling backfaceCulling = BackfaceCulling::Auto;  // --backface-culling
    FusedOutput fusedOutput = FusedOutput::Auto;              // --fused-output
    DeferredShading deferredShading = DeferredShading::Auto;  // --deferred-shading
    RenderPath path = RenderPath::Auto;                       // --path
    std::filesystem::path shaderDir;  // --shader-dir: GLSL compiled at run time; empty: built in
    glm::vec3 background{0.015f, 0.015f, 0.02f};
    // --msaa: samples per pixel; 0 (the viewer's default): 4, or the most the device
    // supports below 4.
    std::uint32_t msaa = 1;
    DisplaySettings display;          // --exposure, --tonemap
    EnvironmentSettings environment;  // --environment and its options
};

struct ViewCommand {
    DeviceOptions device;
    SceneOptions scene;
    ImageSize size{1280, 720};
    bool vsync = true;
    bool stdinCommands = false;  // --stdin-commands: read viewer commands (viewer_commands.hpp)
};

struct RenderCommand {
    DeviceOptions device;
    SceneOptions scene;
    std::filesystem::path output;
    ImageSize size{1280, 720};
    // --supersample: rendered at this many times the width and height, each block of
    // supersample x supersample pixels averaged in linear radiance (1 to kMaxSupersample).
    std::uint32_t supersample = 1;
    bool verbose = false;
};

struct BenchCommand {
    DeviceOptions device;
    SceneOptions scene;
    ImageSize size{1920, 1080};
    int frames = 300;
    int warmup = 30;
    std::filesystem::path json;  // empty: no JSON report
};

struct GenerateCityCommand {
    std::filesystem::path directory;
    std::size_t triangles = 1000000;
    std::size_t materials = 128;
};

struct AlbedoCommand {
    ShadingModel model = ShadingModel::Pbr;
    PbrTerms terms;
    Material material;
    std::vector<double> shininess;
    std::vector<double> nDotV;
    bool csv = false;
};

// Each returns the process exit code.
int runViewer(const ViewCommand& command);
int runRender(const RenderCommand& command);
int runGenerateMaterialTest(const std::filesystem::path& directory);

// Writes texturetest.obj, texturetest.mtl and its PNG textures into `directory`.
int runGenerateTextureTest(const std::filesystem::path& directory);
int runAlbedo(const AlbedoCommand& command);
int runBench(const BenchCommand& command);
int runGenerateCity(const GenerateCityCommand& command);
// Writes spheres.obj and spheres.mtl, the sphere grid of pbrbasic (scene/sphere_grid.hpp).
int runGenerateSpheres(const std::filesystem::path& directory);

}  // namespace shadelab
