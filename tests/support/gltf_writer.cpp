#include "gltf_writer.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "io/image_files.hpp"

namespace shadelab::testing {

GltfWriter::GltfWriter() {
    json_ = {{"asset", {{"version", "2.0"}}},
             {"scene", 0},
             {"scenes", nlohmann::json::array(
                            {nlohmann::json::object({{"nodes", nlohmann::json::array()}})})},
             {"nodes", nlohmann::json::array()},
             {"meshes", nlohmann::json::array()},
             {"accessors", nlohmann::json::array()},
             {"bufferViews", nlohmann::json::array()}};
}

int GltfWriter::addView(const void* data, std::size_t size, int byteStride) {
    while (buffer_.size() % 4 != 0) {
        buffer_.push_back(0);
    }
    nlohmann::json view = {{"buffer", 0}, {"byteOffset", buffer_.size()}, {"byteLength", size}};
    if (byteStride > 0) {
        view["byteStride"] = byteStride;
    }
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    buffer_.insert(buffer_.end(), bytes, bytes + size);
    json_["bufferViews"].push_back(view);
    return int(json_["bufferViews"].size()) - 1;
}

int GltfWriter::addAccessor(int view, int componentType, std::size_t count, const std::string& type,
                            bool normalized, std::size_t byteOffset) {
    nlohmann::json accessor = {{"componentType", componentType}, {"count", count}, {"type", type}};
    if (view >= 0) {
        accessor["bufferView"] = view;
    }
    if (byteOffset > 0) {
        accessor["byteOffset"] = byteOffset;
    }
    if (normalized) {
        accessor["normalized"] = true;
    }
    json_["accessors"].push_back(accessor);
    return int(json_["accessors"].size()) - 1;
}

int GltfWriter::addFloats(const std::vector<float>& values, int components) {
    static const char* types[] = {"", "SCALAR", "VEC2", "VEC3", "VEC4"};
    const int view = addView(values.data(), values.size() * sizeof(float));
    return addAccessor(view, 5126, values.size() / std::size_t(components), types[components]);
}

int GltfWriter::addIndices(const std::vector<std::uint32_t>& indices) {
    const int view = addView(indices.data(), indices.size() * 4);
    return addAccessor(view, 5125, indices.size(), "SCALAR");
}

int GltfWriter::addIndices16(const std::vector<std::uint16_t>& indices) {
    const int view = addView(indices.data(), indices.size() * 2);
    return addAccessor(view, 5123, indices.size(), "SCALAR");
}

int GltfWriter::addImage(const std::vector<std::uint8_t>& png) {
    const int view = addView(png.data(), png.size());
    json_["images"].push_back({{"bufferView", view}, {"mimeType", "image/png"}});
    return int(json_["images"].size()) - 1;
}

int GltfWriter::addTexture(int image, int magFilter, int minFilter, int wrapS, int wrapT) {
    json_["samplers"].push_back(
        {{"magFilter", magFilter}, {"minFilter", minFilter}, {"wrapS", wrapS}, {"wrapT", wrapT}});
    json_["textures"].push_back(
        {{"source", image}, {"sampler", int(json_["samplers"].size()) - 1}});
    return int(json_["textures"].size()) - 1;
}

int GltfWriter::addMaterial(const nlohmann::json& material) {
    json_["materials"].push_back(material);
    return int(json_["materials"].size()) - 1;
}

int GltfWriter::addMesh(const nlohmann::json& attributes, int indices, int material, int mode) {
    nlohmann::json primitive = {{"attributes", attributes}, {"mode", mode}};
    if (indices >= 0) {
        primitive["indices"] = indices;
    }
    if (material >= 0) {
        primitive["material"] = material;
    }
    json_["meshes"].push_back({{"primitives", nlohmann::json::array({primitive})}});
    return int(json_["meshes"].size()) - 1;
}

int GltfWriter::addNode(const nlohmann::json& node) {
    json_["nodes"].push_back(node);
    return int(json_["nodes"].size()) - 1;
}

void GltfWriter::setRoots(const std::vector<int>& roots) {
    json_["scenes"][0]["nodes"] = roots;
}

nlohmann::json GltfWriter::withBuffer(const std::string& uri) const {
    nlohmann::json out = json_;
    nlohmann::json buffer = {{"byteLength", buffer_.size()}};
    if (!uri.empty()) {
        buffer["uri"] = uri;
    }
    out["buffers"] = nlohmann::json::array({buffer});
    return out;
}

std::string GltfWriter::gltfWithDataUri() const {
    return withBuffer("data:application/octet-stream;base64," + base64(buffer_)).dump();
}

void GltfWriter::writeGltfWithBin(const std::filesystem::path& gltfPath,
                                  const std::string& binName) const {
    writeBytes(gltfPath.parent_path() / binName, buffer_);
    const std::string text = withBuffer(binName).dump();
    writeBytes(gltfPath, std::vector<std::uint8_t>(text.begin(), text.end()));
}

std::vector<std::uint8_t> GltfWriter::glb() const {
    std::string text = withBuffer("").dump();
    while (text.size() % 4 != 0) {
        text.push_back(' ');
    }
    std::vector<std::uint8_t> bin = buffer_;
    while (bin.size() % 4 != 0) {
        bin.push_back(0);
    }
    std::vector<std::uint8_t> out;
    const auto u32 = [&](std::uint32_t value) {
        for (int i = 0; i < 4; ++i) {
            out.push_back(std::uint8_t(value >> (8 * i)));
        }
    };
    const std::uint32_t total =
        std::uint32_t(12 + 8 + text.size() + (bin.empty() ? 0 : 8 + bin.size()));
    out.insert(out.end(), {'g', 'l', 'T', 'F'});
    u32(2);
    u32(total);
    u32(std::uint32_t(text.size()));
    u32(0x4E4F534A);  // JSON
    out.insert(out.end(), text.begin(), text.end());
    if (!bin.empty()) {
        u32(std::uint32_t(bin.size()));
        u32(0x004E4942);  // BIN
        out.insert(out.end(), bin.begin(), bin.end());
    }
    return out;
}

void GltfWriter::writeGlb(const std::filesystem::path& path) const {
    writeBytes(path, glb());
}

std::string base64(const std::vector<std::uint8_t>& bytes) {
    static const char* alphabet =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const std::uint32_t v =
            (std::uint32_t(bytes[i]) << 16) | (std::uint32_t(bytes[i + 1]) << 8) | bytes[i + 2];
        for (int s = 18; s >= 0; s -= 6) {
            out.push_back(alphabet[(v >> s) & 63]);
        }
    }
    if (i + 1 == bytes.size()) {
        const std::uint32_t v = std::uint32_t(bytes[i]) << 16;
        out += {alphabet[(v >> 18) & 63], alphabet[(v >> 12) & 63], '=', '='};
    } else if (i + 2 == bytes.size()) {
        const std::uint32_t v =
            (std::uint32_t(bytes[i]) << 16) | (std::uint32_t(bytes[i + 1]) << 8);
        out += {alphabet[(v >> 18) & 63], alphabet[(v >> 12) & 63], alphabet[(v >> 6) & 63], '='};
    }
    return out;
}

std::vector<std::uint8_t> pngBytes(std::uint32_t width, std::uint32_t height, int channels,
                                   const std::vector<std::uint8_t>& pixels) {
    return encodePng(width, height, channels, pixels);
}

namespace {

std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0) {
    crc = ~crc;
    for (std::size_t i = 0; i < size; ++i) {
        crc ^= data[i];
        for (int k = 0; k < 8; ++k) {
            crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
        }
    }
    return ~crc;
}

void bigEndian(std::vector<std::uint8_t>& out, std::uint32_t value) {
    for (int s = 24; s >= 0; s -= 8) {
        out.push_back(std::uint8_t(value >> s));
    }
}

void chunk(std::vector<std::uint8_t>& out, const char* type,
           const std::vector<std::uint8_t>& data) {
    bigEndian(out, std::uint32_t(data.size()));
    std::vector<std::uint8_t> typed(type, type + 4);
    typed.insert(typed.end(), data.begin(), data.end());
    out.insert(out.end(), typed.begin(), typed.end());
    bigEndian(out, crc32(typed.data(), typed.size()));
}

}  // namespace

std::vector<std::uint8_t> png16Bytes(std::uint32_t width, std::uint32_t height, int channels,
                                     const std::vector<std::uint16_t>& pixels) {
    static const std::uint8_t colourTypes[] = {0, 0, 4, 2, 6};
    std::vector<std::uint8_t> raw;
    for (std::uint32_t y = 0; y < height; ++y) {
        raw.push_back(0);  // filter: none
        for (std::uint32_t x = 0; x < width * std::uint32_t(channels); ++x) {
            const std::uint16_t v = pixels[std::size_t(y) * width * std::size_t(channels) + x];
            raw.push_back(std::uint8_t(v >> 8));
            raw.push_back(std::uint8_t(v));
        }
    }
    // zlib stream of stored blocks, with its Adler-32.
    std::vector<std::uint8_t> z = {0x78, 0x01};
    for (std::size_t offset = 0; offset < raw.size() || offset == 0;) {
        const std::size_t size = std::min<std::size_t>(65535, raw.size() - offset);
        const bool last = offset + size == raw.size();
        z.push_back(last ? 1 : 0);
        z.push_back(std::uint8_t(size));
        z.push_back(std::uint8_t(size >> 8));
        z.push_back(std::uint8_t(~size));
        z.push_back(std::uint8_t(~size >> 8));
        z.insert(z.end(), raw.begin() + std::ptrdiff_t(offset),
                 raw.begin() + std::ptrdiff_t(offset + size));
        offset += size;
        if (last) {
            break;
        }
    }
    std::uint32_t a = 1;
    std::uint32_t b = 0;
    for (const std::uint8_t byte : raw) {
        a = (a + byte) % 65521;
        b = (b + a) % 65521;
    }
    bigEndian(z, (b << 16) | a);

    std::vector<std::uint8_t> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    std::vector<std::uint8_t> header;
    bigEndian(header, width);
    bigEndian(header, height);
    header.insert(header.end(), {16, colourTypes[channels], 0, 0, 0});
    chunk(out, "IHDR", header);
    chunk(out, "IDAT", z);
    chunk(out, "IEND", {});
    return out;
}

void writeBytes(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes) {
    if (!path.parent_path().empty()) {
        std::filesystem::create_directories(path.parent_path());
    }
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    if (!out) {
        throw std::runtime_error("cannot write " + path.string());
    }
}

}  // namespace shadelab::testing
