#include "gpu_fixture.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

#include "render/headless.hpp"
#include "render/renderer.hpp"

namespace shadelab::testing {

namespace {

// One bare instance alive for the whole test program. The Vulkan loader unloads a driver when
// its last instance goes; NVIDIA's driver library uses initial-exec TLS, and glibc does not
// give that back on unload, so after some thirty instance lifetimes in one process
// vkCreateInstance finds no driver. Keeping one instance alive keeps the driver loaded.
class DriverKeepAlive {
  public:
    DriverKeepAlive() {
        if (volkInitialize() != VK_SUCCESS) {
            return;
        }
        VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
        app.apiVersion = VK_API_VERSION_1_3;
        VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
        info.pApplicationInfo = &app;
        if (vkCreateInstance(&info, nullptr, &instance_) != VK_SUCCESS) {
            instance_ = VK_NULL_HANDLE;
        }
    }
    ~DriverKeepAlive() {
        if (instance_ != VK_NULL_HANDLE) {
            // vkCreateInstance is a global entry point, but vkDestroyInstance is not.
            const auto destroy = reinterpret_cast<PFN_vkDestroyInstance>(
                vkGetInstanceProcAddr(instance_, "vkDestroyInstance"));
            destroy(instance_, nullptr);
        }
    }

  private:
    VkInstance instance_ = VK_NULL_HANDLE;
};

}  // namespace

void keepDriverLoaded() {
    static DriverKeepAlive keepAlive;
}

void GpuTest::SetUp() {
    keepDriverLoaded();
    log_ = std::make_shared<vk::ValidationLog>();
    vk::ContextOptions options;
    options.validation = true;
    options.log = log_;
    if (const char* device = std::getenv("SHADELAB_TEST_DEVICE")) {
        options.deviceSelector = device;
    }
    context_ = std::make_unique<vk::Context>(options);
    fallbacksAtStart_ = Renderer::deferredFallbacks();
}

RenderPath testRenderPath() {
    const char* path = std::getenv("SHADELAB_TEST_PATH");
    if (path == nullptr || std::string_view(path) == "forward") {
        return RenderPath::Forward;
    }
    if (std::string_view(path) == "deferred" || std::string_view(path) == "deferred-fragment") {
        return RenderPath::Deferred;
    }
    throw std::invalid_argument(std::string("SHADELAB_TEST_PATH=") + path +
                                ": expected forward, deferred or deferred-fragment");
}

DeferredShading testDeferredShading() {
    const char* path = std::getenv("SHADELAB_TEST_PATH");
    return path != nullptr && std::string_view(path) == "deferred-fragment"
               ? DeferredShading::Fragment
               : DeferredShading::Compute;
}

void GpuTest::destroyContext() {
    context_.reset();
    EXPECT_EQ(log_->count(), 0u) << "last validation message: " << log_->lastMessage();
}

void GpuTest::TearDown() {
    if (context_) {
        destroyContext();
    }
    if (testRenderPath() == RenderPath::Deferred) {
        EXPECT_EQ(Renderer::deferredFallbacks(), fallbacksAtStart_)
            << "frames asked for the deferred path and rendered forward";
    }
}

FlyCamera makeCamera(const glm::vec3& eye, const glm::vec3& target, float fovDegrees) {
    FlyCamera camera;
    camera.fovY = glm::radians(fovDegrees);
    camera.nearPlane = 0.1f;
    camera.farPlane = 100.0f;
    camera.lookAt(eye, target);
    return camera;
}

FrameInput makeInput(const FlyCamera& camera, float aspect, const std::vector<PointLight>& lights,
                     ShadingConfig shading, glm::vec3 ambient) {
    FrameInput input;
    input.viewProjection = camera.projection(aspect) * camera.view();
    input.cameraPosition = camera.position;
    input.ambient = ambient;
    input.lights = lights;
    input.shading = shading;
    input.background = glm::vec3(0.0f);
    input.path = testRenderPath();
    input.deferredShading = testDeferredShading();
    return input;
}

std::vector<ShadedPixel> shadedPixels(HeadlessRenderer& renderer, FrameInput input) {
    input.shading.view = View::Position;
    const FrameImages positions = renderer.render(input);
    input.shading.view = View::Normal;
    const FrameImages normals = renderer.render(input);
    input.shading.view = View::Final;
    const FrameImages shaded = renderer.render(input);
    std::vector<ShadedPixel> pixels;
    for (std::uint32_t y = 0; y < positions.height; ++y) {
        for (std::uint32_t x = 0; x < positions.width; ++x) {
            if (!covered(positions, x, y)) {
                continue;
            }
            ShadedPixel p{x, y};
            p.position = glm::dvec3(glm::vec3(linearAt(positions, x, y)));
            p.normal = glm::normalize(glm::dvec3(glm::vec3(linearAt(normals, x, y))));
            p.radiance = glm::dvec3(glm::vec3(linearAt(shaded, x, y)));
            pixels.push_back(p);
        }
    }
    return pixels;
}

glm::vec4 linearAt(const FrameImages& images, std::uint32_t x, std::uint32_t y) {
    const float* p = &images.linear[(std::size_t(y) * images.width + x) * 4];
    return {p[0], p[1], p[2], p[3]};
}

bool covered(const FrameImages& images, std::uint32_t x, std::uint32_t y) {
    return linearAt(images, x, y).a > 0.5f;
}

}  // namespace shadelab::testing
