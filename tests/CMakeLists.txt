find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: pure CPU code (scene loading, reference shading models, camera, CLI parsing).
file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(shadelab_unit_tests ${unit_sources})
target_link_libraries(shadelab_unit_tests PRIVATE shadelab_core GTest::gtest GTest::gtest_main)
target_compile_definitions(shadelab_unit_tests PRIVATE
    SHADELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(shadelab_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
