# Every dependency comes from a Debian 12 package (see third_party.md); nothing is downloaded.
find_package(Vulkan REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(meshoptimizer REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

find_path(VOLK_INCLUDE_DIR volk.h REQUIRED)
find_path(CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)
find_program(GLSLC glslc REQUIRED)

# volk ships as volk.c + volk.h; it is compiled once into its own static library.
add_library(volk STATIC ${VOLK_INCLUDE_DIR}/volk.c)
target_include_directories(volk SYSTEM PUBLIC ${VOLK_INCLUDE_DIR})
target_compile_definitions(volk PUBLIC VK_NO_PROTOTYPES)
target_link_libraries(volk PUBLIC Vulkan::Headers ${CMAKE_DL_LIBS})
set_target_properties(volk PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(cli11 INTERFACE)
target_include_directories(cli11 SYSTEM INTERFACE ${CLI11_INCLUDE_DIR})
