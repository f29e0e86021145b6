// Linked into every executable of the asan preset (see asan.cmake), never into other builds.
//
// The Vulkan loader unloads drivers and layers when the last instance is destroyed. A leak
// allocated inside an unloaded library shows up as "<unknown module>", which no LeakSanitizer
// suppression can match, so every run would report them. Opening those libraries once more
// with RTLD_NODELETE keeps them mapped until exit: their leaks keep the library's name, and
// lsan.supp can suppress exactly those. Libraries that are not installed are skipped.
#include <dlfcn.h>

#include <initializer_list>

namespace {

[[gnu::constructor]] void keepVulkanLibrariesLoaded() {
    for (const char* name : {"libvulkan_lvp.so", "libVkLayer_khronos_validation.so",
                             "libVkLayer_MESA_device_select.so"}) {
        ::dlopen(name, RTLD_LAZY | RTLD_LOCAL | RTLD_NODELETE);
    }
}

}  // namespace
