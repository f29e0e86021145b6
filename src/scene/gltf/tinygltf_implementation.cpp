// tinygltf's code, compiled once. Debian ships it as a header (and a shared library built with
// its own image loader); compiling it here lets shadelab leave out tinygltf's image decoding and
// file access: images are decoded by src/io/image_decode.cpp, files read through the loader's
// callbacks, which keep them inside the model's folder.
#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#define TINYGLTF_NO_INCLUDE_STB_IMAGE
#define TINYGLTF_NO_INCLUDE_STB_IMAGE_WRITE
#if defined(__GNUC__)
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#endif
#include "scene/gltf/tinygltf_config.hpp"
