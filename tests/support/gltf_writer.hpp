#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace shadelab::testing {

// Builds small glTF 2.0 files by hand for loader tests: one binary buffer that accessors and
// images point into, and the JSON, which tests edit directly (json()) to make any case, valid
// or not. Written as .gltf (buffer as a data URI or an external .bin) or .glb.
class GltfWriter {
  public:
    GltfWriter();

    nlohmann::json& json() { return json_; }

    // Appends bytes to the buffer (aligned to 4) as a new buffer view; returns its index.
    int addView(const void* data, std::size_t size, int byteStride = 0);
    // An accessor over view `view`; returns its index.
    int addAccessor(int view, int componentType, std::size_t count, const std::string& type,
                    bool normalized = false, std::size_t byteOffset = 0);
    // Float data of `components` per element (type SCALAR/VEC2/VEC3/VEC4) in its own view.
    int addFloats(const std::vector<float>& values, int components);
    int addIndices(const std::vector<std::uint32_t>& indices);  // UNSIGNED_INT
    int addIndices16(const std::vector<std::uint16_t>& indices);

    // An image from PNG bytes, stored in a buffer view; returns the image index.
    int addImage(const std::vector<std::uint8_t>& png);
    // A texture of `image` with a sampler of the given filters and wraps; returns its index.
    int addTexture(int image, int magFilter, int minFilter, int wrapS = 10497, int wrapT = 10497);
    // A material (JSON as glTF spells it); returns its index.
    int addMaterial(const nlohmann::json& material);
    // A mesh with one triangle primitive; returns the mesh index.
    int addMesh(const nlohmann::json& attributes, int indices = -1, int material = -1,
                int mode = 4);
    // A node; returns its index. Nodes listed in `roots` form scene 0.
    int addNode(const nlohmann::json& node);
    void setRoots(const std::vector<int>& roots);

    const std::vector<std::uint8_t>& buffer() const { return buffer_; }

    // .gltf with the buffer as a base64 data URI.
    std::string gltfWithDataUri() const;
    // .gltf next to `binName` (written too, in the same folder).
    void writeGltfWithBin(const std::filesystem::path& gltfPath, const std::string& binName) const;
    // .glb bytes.
    std::vector<std::uint8_t> glb() const;
    void writeGlb(const std::filesystem::path& path) const;

  private:
    nlohmann::json withBuffer(const std::string& uri) const;
    nlohmann::json json_;
    std::vector<std::uint8_t> buffer_;
};

std::string base64(const std::vector<std::uint8_t>& bytes);

// A PNG of 8-bit pixels (channels 1-4), through stb_image_write.
std::vector<std::uint8_t> pngBytes(std::uint32_t width, std::uint32_t height, int channels,
                                   const std::vector<std::uint8_t>& pixels);

// A 16-bit PNG (channels 1-4, big-endian samples as PNG stores them, given as native values),
// written with uncompressed deflate blocks: stb_image_write has no 16-bit output.
std::vector<std::uint8_t> png16Bytes(std::uint32_t width, std::uint32_t height, int channels,
                                     const std::vector<std::uint16_t>& pixels);

void writeBytes(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes);

}  // namespace shadelab::testing
