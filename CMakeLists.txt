cmake_minimum_required(VERSION 3.25)
project(shadelab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SHADELAB_BUILD_TESTS "Build the test suite" ON)
option(SHADELAB_DEFAULT_VALIDATION "Turn on Vulkan validation unless --no-validation is given" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(Dependencies)
include(Shaders)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wno-missing-field-initializers)

add_subdirectory(shaders)
add_subdirectory(src)
add_subdirectory(tools)

if(SHADELAB_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
