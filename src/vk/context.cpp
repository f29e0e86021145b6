#include "vk/context.hpp"

#include <cstdio>
#include <cstring>

#include "util/errors.hpp"
#include "vk/check.hpp"
#include "vk/device_select.hpp"
#include "vk/fault_injection.hpp"

namespace shadelab::vk {

namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

VKAPI_ATTR VkBool32 VKAPI_CALL onDebugMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                              VkDebugUtilsMessageTypeFlagsEXT /*types*/,
                                              const VkDebugUtilsMessengerCallbackDataEXT* data,
                                              void* user) {
    static_cast<ValidationLog*>(user)->record(severity, data->pMessage ? data->pMessage : "");
    return VK_FALSE;  // never abort the call: we count and report instead
}

VkDebugUtilsMessengerCreateInfoEXT messengerInfo(ValidationLog* log) {
    VkDebugUtilsMessengerCreateInfoEXT info{
        VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                           VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    info.pfnUserCallback = onDebugMessage;
    info.pUserData = log;
    return info;
}

bool hasLayer(const char* name) {
    std::uint32_t count = 0;
    VK_CHECK(vkEnumerateInstanceLayerProperties(&count, nullptr));
    std::vector<VkLayerProperties> layers(count);
    VK_CHECK(vkEnumerateInstanceLayerProperties(&count, layers.data()));
    for (const auto& layer : layers) {
        if (std::strcmp(layer.layerName, name) == 0) {
            return true;
        }
    }
    return false;
}

std::vector<std::string> instanceExtensionNames() {
    std::uint32_t count = 0;
    VK_CHECK(vkEnumerateInstanceExtensionProperties(nullptr, &count, nullptr));
    std::vector<VkExtensionProperties> extensions(count);
    VK_CHECK(vkEnumerateInstanceExtensionProperties(nullptr, &count, extensions.data()));
    std::vector<std::string> names;
    for (const auto& extension : extensions) {
        names.emplace_back(extension.extensionName);
    }
    return names;
}

bool contains(const std::vector<std::string>& names, const char* name) {
    for (const auto& candidate : names) {
        if (candidate == name) {
            return true;
        }
    }
    return false;
}

std::string versionString(std::uint32_t version) {
    return std::to_string(VK_API_VERSION_MAJOR(version)) + "." +
           std::to_string(VK_API_VERSION_MINOR(version)) + "." +
           std::to_string(VK_API_VERSION_PATCH(version));
}

bool hasDeviceExtension(VkPhysicalDevice device, const char* name) {
    std::uint32_t count = 0;
    VK_CHECK(vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr));
    std::vector<VkExtensionProperties> extensions(count);
    VK_CHECK(vkEnumerateDeviceExtensionProperties(device, nullptr, &count, extensions.data()));
    for (const auto& extension : extensions) {
        if (std::strcmp(extension.extensionName, name) == 0) {
            return true;
        }
    }
    return false;
}

// The queue family we would use on `device`: graphics (and presentation to `surface`
// when there is one). Returns UINT32_MAX if there is none.
std::uint32_t findQueueFamily(VkPhysicalDevice device, VkSurfaceKHR surface) {
    std::uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
    for (std::uint32_t i = 0; i < count; ++i) {
        if (!(families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT)) {
            continue;
        }
        if (surface != VK_NULL_HANDLE) {
            VkBool32 present = VK_FALSE;
            VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(device, i, surface, &present));
            if (!present) {
                continue;
            }
        }
        return i;
    }
    return UINT32_MAX;
}

bool formatSupports(VkPhysicalDevice device, VkFormat format, VkFormatFeatureFlags needed) {
    VkFormatProperties properties{};
    vkGetPhysicalDeviceFormatProperties(device, format, &properties);
    return (properties.optimalTilingFeatures & needed) == needed;
}

// Everything shadelab needs of a device, as the list of what is missing.
std::vector<std::string> missingCapabilities(VkPhysicalDevice device, VkSurfaceKHR surface) {
    std::vector<std::string> missing;
    VkPhysicalDeviceProperties properties{};
    vkGetPhysicalDeviceProperties(device, &properties);
    if (properties.apiVersion < VK_API_VERSION_1_3) {
        missing.push_back("Vulkan 1.3 (has " + versionString(properties.apiVersion) + ")");
        return missing;  // the 1.3 feature query below is not valid then
    }
    VkPhysicalDeviceVulkan13Features features13{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    features.pNext = &features13;
    vkGetPhysicalDeviceFeatures2(device, &features);
    if (!features13.dynamicRendering) {
        missing.push_back("dynamicRendering");
    }
    if (!features13.synchronization2) {
        missing.push_back("synchronization2");
    }
    if (!features13.maintenance4) {
        missing.push_back("maintenance4");
    }
    if (properties.limits.maxUniformBufferRange < kRequiredUniformBufferRange) {
        missing.push_back("uniform buffers of " + std::to_string(kRequiredUniformBufferRange) +
                          " bytes (has " + std::to_string(properties.limits.maxUniformBufferRange) +
                          ")");
    }
    if (findQueueFamily(device, surface) == UINT32_MAX) {
        missing.push_back(surface ? "a graphics queue that can present to the window"
                                  : "a graphics queue");
    }
    if (surface != VK_NULL_HANDLE && !hasDeviceExtension(device, VK_KHR_SWAPCHAIN_EXTENSION_NAME)) {
        missing.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    }
    if (!formatSupports(device, VK_FORMAT_R32G32B32A32_SFLOAT,
                        VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT |
                            VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT |
                            VK_FORMAT_FEATURE_TRANSFER_SRC_BIT)) {
        missing.push_back("R32G32B32A32_SFLOAT render targets");
    }
    if (!formatSupports(device, VK_FORMAT_D32_SFLOAT,
                        VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT)) {
        missing.push_back("D32_SFLOAT depth buffers");
    }
    if (!formatSupports(
            device, VK_FORMAT_R8G8B8A8_SRGB,
            VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT)) {
        missing.push_back("R8G8B8A8_SRGB render targets");
    }
    return missing;
}

}  // namespace

void ValidationLog::record(VkDebugUtilsMessageSeverityFlagBitsEXT severity, const char* message) {
    const char* level =
        (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? "error" : "warning";
    std::lock_guard lock(mutex_);
    ++count_;
    last_ = message;
    std::fprintf(stderr, "shadelab: validation %s: %s\n", level, message);
}

std::string ValidationLog::lastMessage() const {
    std::lock_guard lock(mutex_);
    return last_;
}

Context::Context(const ContextOptions& options)
    : log_(options.log ? options.log : std::make_shared<ValidationLog>()) {
    if (volkInitialize() != VK_SUCCESS) {
        throw UserError(
            "the Vulkan loader (libvulkan.so.1) was not found; on Debian install "
            "libvulkan1 and a driver such as mesa-vulkan-drivers");
    }
    if (volkGetInstanceVersion() < VK_API_VERSION_1_3) {
        throw UserError("the Vulkan loader supports only Vulkan " +
                        versionString(volkGetInstanceVersion()) + "; shadelab needs 1.3");
    }
    // A constructor that throws runs no destructor: without this, a failure after the instance
    // exists (no fitting device, --device naming none) would leak it and the window surface.
    try {
        createInstance(options);
        if (options.createSurface) {
            surface_ = options.createSurface(instance_);
        }
        pickPhysicalDevice(options.deviceSelector);
        createDevice();
    } catch (...) {
        destroy();
        throw;
    }
}

Context::~Context() {
    destroy();
}

void Context::destroy() noexcept {
    if (device_ != VK_NULL_HANDLE) {
        vkDeviceWaitIdle(device_);
        vkDestroyDevice(device_, nullptr);
    }
    if (surface_ != VK_NULL_HANDLE) {
        vkDestroySurfaceKHR(instance_, surface_, nullptr);
    }
    if (messenger_ != VK_NULL_HANDLE) {
        vkDestroyDebugUtilsMessengerEXT(instance_, messenger_, nullptr);
    }
    if (instance_ != VK_NULL_HANDLE) {
        vkDestroyInstance(instance_, nullptr);
    }
}

void Context::createInstance(const ContextOptions& options) {
    validation_ = options.validation;
    if (validation_ && !hasLayer(kValidationLayer)) {
        throw UserError(std::string("validation was asked for but ") + kValidationLayer +
                        " is not installed (Debian package vulkan-validationlayers)");
    }
    const auto available = instanceExtensionNames();
    std::vector<const char*> extensions;
    for (const auto& name : options.instanceExtensions) {
        if (!contains(available, name.c_str())) {
            throw UserError("the Vulkan loader lacks the instance extension " + name);
        }
        extensions.push_back(name.c_str());
    }
    debugUtils_ = contains(available, VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    if (debugUtils_) {
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    } else if (validation_) {
        throw UserError("validation needs VK_EXT_debug_utils, which the loader lacks");
    }

    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "shadelab";
    app.applicationVersion = VK_MAKE_API_VERSION(0, 0, 1, 0);
    app.pEngineName = "shadelab";
    app.apiVersion = VK_API_VERSION_1_3;

    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    info.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();

    // Synchronization validation is off by default in the layer; VkValidationFeaturesEXT is
    // how the Debian 1.3.239 layer turns it on (it predates VK_EXT_layer_settings).
    const VkValidationFeatureEnableEXT enables[] = {
        VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = enables;
    // Chained into instance creation, the messenger also reports vkCreateInstance and
    // vkDestroyInstance themselves.
    VkDebugUtilsMessengerCreateInfoEXT messenger = messengerInfo(log_.get());
    if (validation_) {
        info.enabledLayerCount = 1;
        info.ppEnabledLayerNames = &kValidationLayer;
        features.pNext = &messenger;
        info.pNext = &features;
    }
    const VkResult result = vkCreateInstance(&info, nullptr, &instance_);
    if (result == VK_ERROR_INCOMPATIBLE_DRIVER) {
        throw UserError("no Vulkan 1.3 driver is installed (on Debian: mesa-vulkan-drivers)");
    }
    VK_CHECK(result);
    volkLoadInstanceOnly(instance_);
    if (validation_) {
        VK_CHECK(vkCreateDebugUtilsMessengerEXT(instance_, &messenger, nullptr, &messenger_));
    }
}

void Context::pickPhysicalDevice(const std::string& selector) {
    std::uint32_t count = 0;
    VK_CHECK(vkEnumeratePhysicalDevices(instance_, &count, nullptr));
    std::vector<VkPhysicalDevice> devices(count);
    VK_CHECK(vkEnumeratePhysicalDevices(instance_, &count, devices.data()));

    std::vector<DeviceCandidate> candidates;
    for (std::uint32_t i = 0; i < count; ++i) {
        VkPhysicalDeviceProperties properties{};
        vkGetPhysicalDeviceProperties(devices[i], &properties);
        candidates.push_back({i, properties.deviceName, properties.deviceType,
                              missingCapabilities(devices[i], surface_)});
    }
    physicalDevice_ = devices[candidates[chooseDevice(candidates, selector)].index];

    VkPhysicalDeviceVulkan12Properties properties12{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_PROPERTIES};
    VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    properties.pNext = &properties12;
    vkGetPhysicalDeviceProperties2(physicalDevice_, &properties);
    info_.name = properties.properties.deviceName;
    info_.driver = std::string(properties12.driverName) + " " + properties12.driverInfo;
    info_.type = properties.properties.deviceType;
    info_.apiVersion = properties.properties.apiVersion;
    info_.limits = properties.properties.limits;
    vkGetPhysicalDeviceMemoryProperties(physicalDevice_, &memoryProperties_);
    queueFamily_ = findQueueFamily(physicalDevice_, surface_);

    std::uint32_t familyCount = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physicalDevice_, &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    vkGetPhysicalDeviceQueueFamilyProperties(physicalDevice_, &familyCount, families.data());
    info_.timestampValidBits = families[queueFamily_].timestampValidBits;
}

void Context::createDevice() {
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queueInfo.queueFamilyIndex = queueFamily_;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;

    VkPhysicalDeviceVulkan13Features features13{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    features13.dynamicRendering = VK_TRUE;
    features13.synchronization2 = VK_TRUE;
    // glslc's SPIR-V 1.6 declares compute workgroup sizes with LocalSizeId, which needs
    // maintenance4 (which every Vulkan 1.3 device supports).
    features13.maintenance4 = VK_TRUE;
    VkPhysicalDeviceVulkan12Features available12{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    VkPhysicalDeviceFeatures2 query{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    query.pNext = &available12;
    vkGetPhysicalDeviceFeatures2(physicalDevice_, &query);
    VkPhysicalDeviceVulkan12Features features12{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    features12.shaderSampledImageArrayNonUniformIndexing =
        available12.shaderSampledImageArrayNonUniformIndexing;
    info_.sampledImageArrayNonUniformIndexing =
        available12.shaderSampledImageArrayNonUniformIndexing == VK_TRUE;
    features13.pNext = &features12;
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    features.pNext = &features13;
    const VkPhysicalDeviceFeatures& available = query.features;
    // The deferred path's needs (DeviceInfo); without them only the forward path runs.
    features.features.geometryShader = available.geometryShader;
    info_.geometryShader = available.geometryShader == VK_TRUE;
    features.features.shaderStorageImageWriteWithoutFormat =
        available.shaderStorageImageWriteWithoutFormat;
    info_.storageImageWriteWithoutFormat =
        available.shaderStorageImageWriteWithoutFormat == VK_TRUE;
    // Where the device can index the texture array with the per-draw (dynamically uniform)
    // index, it does; else the shaders' constant-index variant is used (lavapipe of Mesa 22).
    features.features.shaderSampledImageArrayDynamicIndexing =
        available.shaderSampledImageArrayDynamicIndexing;
    info_.sampledImageArrayDynamicIndexing =
        available.shaderSampledImageArrayDynamicIndexing == VK_TRUE;
    // Anisotropic filtering is optional: textures are sampled without it where it is missing.
    features.features.samplerAnisotropy = available.samplerAnisotropy;
    info_.samplerAnisotropy = available.samplerAnisotropy == VK_TRUE;

    std::vector<const char*> extensions;
    if (surface_ != VK_NULL_HANDLE) {
        extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    }

    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    info.pNext = &features;
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queueInfo;
    info.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    VK_CHECK(vkCreateDevice(physicalDevice_, &info, nullptr, &device_));
    // Device-level entry points through volk skip the loader's dispatch trampoline.
    volkLoadDevice(device_);
    // After loading: the faults replace the loaded entry points (testing only; see there).
    installFaultsFromEnvironment();
    vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);
    setObjectName(VK_OBJECT_TYPE_QUEUE, reinterpret_cast<std::uint64_t>(queue_), "main queue");
}

std::uint32_t Context::memoryType(std::uint32_t typeBits, VkMemoryPropertyFlags required) const {
    for (std::uint32_t i = 0; i < memoryProperties_.memoryTypeCount; ++i) {
        if ((typeBits & (1u << i)) &&
            (memoryProperties_.memoryTypes[i].propertyFlags & required) == required) {
            return i;
        }
    }
    throw UserError("the Vulkan device has no memory type with the properties needed");
}

void Context::setObjectName(VkObjectType type, std::uint64_t handle,
                            const std::string& name) const {
    if (!debugUtils_ || handle == 0) {
        return;
    }
    VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
    info.objectType = type;
    info.objectHandle = handle;
    info.pObjectName = name.c_str();
    VK_CHECK(vkSetDebugUtilsObjectNameEXT(device_, &info));
}

void Context::waitIdle() const {
    VK_CHECK(vkDeviceWaitIdle(device_));
}

}  // namespace shadelab::vk
