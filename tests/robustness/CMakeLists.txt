# Robustness regression tests: every fuzz seed and every input the fuzzers once broke the loader
# with, replayed through the loader's contract, plus tests of the fixes those findings led to.
# They build in every preset (the asan one included), with the compiler of the build.
file(GLOB robustness_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(shadelab_robustness_tests ${robustness_sources}
               ${PROJECT_SOURCE_DIR}/tests/fuzz/obj_fuzz_case.cpp
               ${PROJECT_SOURCE_DIR}/tests/fuzz/mesh_cache_fuzz_case.cpp
               ${PROJECT_SOURCE_DIR}/tests/fuzz/gltf_fuzz_case.cpp
               ${PROJECT_SOURCE_DIR}/tests/fuzz/environment_fuzz_case.cpp)
target_include_directories(shadelab_robustness_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/fuzz)
target_compile_definitions(shadelab_robustness_tests PRIVATE
    SHADELAB_FUZZ_CORPUS_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz/corpus")
target_link_libraries(shadelab_robustness_tests PRIVATE shadelab_test_support GTest::gtest_main)
gtest_discover_tests(shadelab_robustness_tests PROPERTIES LABELS robustness DISCOVERY_TIMEOUT 60)

# The fuzzers themselves: only with SHADELAB_BUILD_FUZZERS=ON (clang), see tests/fuzz.
add_subdirectory(${PROJECT_SOURCE_DIR}/tests/fuzz ${CMAKE_CURRENT_BINARY_DIR}/../fuzz)
