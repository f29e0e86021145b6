# Every dependency comes from a Debian 12 package (see third_party.md); nothing is downloaded.
find_package(Vulkan REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(meshoptimizer REQUIRED)
find_package(tinyexr CONFIG REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# The run-time GLSL compiler of --shader-dir: glslang (the front end inside glslc) and the
# SPIRV-Tools optimiser, as static libraries, in link order: glslang's SPIR-V back end and
# default limits, glslang, SPIRV-Tools. (Debian's libshaderc.so cannot be used: it leaves
# glslang's symbols for the program to define, and was built against glslang 11, while
# glslang-dev is 12.)
pkg_check_modules(GLSLANG REQUIRED IMPORTED_TARGET glslang)
pkg_check_modules(SPIRV_TOOLS REQUIRED IMPORTED_TARGET SPIRV-Tools)
find_library(GLSLANG_SPIRV_LIBRARY NAMES libSPIRV.a SPIRV REQUIRED)
find_library(GLSLANG_RESOURCE_LIMITS_LIBRARY NAMES libglslang-default-resource-limits.a
             glslang-default-resource-limits REQUIRED)
add_library(glsl_compiler INTERFACE)
target_link_libraries(glsl_compiler INTERFACE ${GLSLANG_SPIRV_LIBRARY}
    ${GLSLANG_RESOURCE_LIMITS_LIBRARY} PkgConfig::GLSLANG PkgConfig::SPIRV_TOOLS)

find_path(VOLK_INCLUDE_DIR volk.h REQUIRED)
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
# tinygltf (libtinygltf-dev) is compiled from its header (src/scene/gltf/tinygltf_implementation.cpp)
# with nlohmann-json3-dev for its JSON parsing; both are header-only here.
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
find_path(NLOHMANN_JSON_INCLUDE_DIR nlohmann/json.hpp REQUIRED)
find_program(GLSLC glslc REQUIRED)

# volk ships as volk.c + volk.h; it is compiled once into its own static library.
add_library(volk STATIC ${VOLK_INCLUDE_DIR}/volk.c)
target_include_directories(volk SYSTEM PUBLIC ${VOLK_INCLUDE_DIR})
target_compile_definitions(volk PUBLIC VK_NO_PROTOTYPES)
target_link_libraries(volk PUBLIC Vulkan::Headers ${CMAKE_DL_LIBS})
set_target_properties(volk PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Dear ImGui: the core from Debian's libimgui.a; its GLFW and Vulkan backends ship only as
# sources in the same package, compiled here from where Debian installs them (not copied).
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
set(IMGUI_BACKENDS_DIR /usr/share/doc/libimgui-dev/examples/backends)
find_file(IMGUI_VULKAN_BACKEND imgui_impl_vulkan.cpp PATHS ${IMGUI_BACKENDS_DIR} NO_DEFAULT_PATH REQUIRED)
find_file(IMGUI_GLFW_BACKEND imgui_impl_glfw.cpp PATHS ${IMGUI_BACKENDS_DIR} NO_DEFAULT_PATH REQUIRED)
add_library(imgui_backends STATIC ${IMGUI_VULKAN_BACKEND} ${IMGUI_GLFW_BACKEND})
target_include_directories(imgui_backends SYSTEM PUBLIC /usr/include/imgui/backends)
# The Vulkan backend loads its entry points through ImGui_ImplVulkan_LoadFunctions, so it
# works with volk (no prototypes from the loader).
target_compile_definitions(imgui_backends PUBLIC IMGUI_IMPL_VULKAN_NO_PROTOTYPES VK_NO_PROTOTYPES)
target_compile_options(imgui_backends PRIVATE -w)  # third-party code: not ours to warn about
target_link_libraries(imgui_backends PUBLIC PkgConfig::IMGUI glfw Vulkan::Headers)

add_library(cli11 INTERFACE)
target_include_directories(cli11 SYSTEM INTERFACE ${CLI11_INCLUDE_DIR})
