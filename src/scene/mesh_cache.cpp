#include "scene/mesh_cache.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "io/file_descriptor.hpp"
#include "io/input_file.hpp"
#include "io/replacing_file.hpp"
#include "scene/scene_textures.hpp"
#include "scene/text_input.hpp"
#include "util/errors.hpp"
#include "util/hash.hpp"

namespace shadelab {

namespace {

constexpr char kMagic[8] = {'S', 'H', 'L', 'B', 'M', 'E', 'S', 'H'};
// 2: vertices carry uv, tangent and colour. 3: materials carry texture slots and alpha, and
// the entry lists textures and where their images are (decoded again on every load). 4: each
// draw says whether it is closed (DrawRange::closed), its fields written one by one.
constexpr std::uint32_t kFormatVersion = 4;
// A draw's bytes in an entry: first index, index count, material, closed.
constexpr std::size_t kDrawBytes = 3 * sizeof(std::uint32_t) + 1;

struct Header {
    char magic[8];
    std::uint32_t formatVersion;
    std::uint32_t loaderVersion;
    std::uint64_t objHash;
    std::uint64_t objSize;
    std::uint64_t metadataBytes;
    std::uint64_t metadataHash;
    std::uint64_t vertexCount;
    std::uint64_t vertexHash;
    std::uint64_t indexCount;
    std::uint64_t indexHash;
};
static_assert(std::is_trivially_copyable_v<Header> && sizeof(Header) == 80);
static_assert(sizeof(Vertex) == 64, "the cache stores vertices as 16 floats");
// Texture slots and textures are stored as their bytes; these sizes are part of the format.
static_assert(std::is_trivially_copyable_v<TextureSlot> && sizeof(TextureSlot) == 28);

// The metadata section, written and read field by field.
class Writer {
  public:
    template <typename T>
    void put(const T& value) {
        static_assert(std::is_trivially_copyable_v<T>);
        const auto* p = reinterpret_cast<const char*>(&value);
        bytes_.insert(bytes_.end(), p, p + sizeof(T));
    }
    void putString(const std::string& text) {
        put<std::uint64_t>(text.size());
        bytes_.insert(bytes_.end(), text.begin(), text.end());
    }
    const std::vector<char>& bytes() const { return bytes_; }

  private:
    std::vector<char> bytes_;
};

struct Truncated : std::runtime_error {
    Truncated() : std::runtime_error("truncated") {}
};

class Reader {
  public:
    explicit Reader(const std::vector<char>& bytes) : bytes_(bytes) {}
    template <typename T>
    T get() {
        static_assert(std::is_trivially_copyable_v<T>);
        need(sizeof(T));
        T value;
        std::memcpy(&value, bytes_.data() + offset_, sizeof(T));
        offset_ += sizeof(T);
        return value;
    }
    std::string getString() {
        const auto size = get<std::uint64_t>();
        need(size);
        std::string text(bytes_.data() + offset_, size);
        offset_ += size;
        return text;
    }
    // A count of elements of `elementBytes` each that must fit in what is left.
    std::uint64_t getCount(std::size_t elementBytes) {
        const auto count = get<std::uint64_t>();
        if (count > (bytes_.size() - offset_) / elementBytes) {
            throw Truncated();
        }
        return count;
    }
    bool atEnd() const { return offset_ == bytes_.size(); }

  private:
    void need(std::uint64_t size) const {
        if (size > bytes_.size() - offset_) {
            throw Truncated();
        }
    }
    const std::vector<char>& bytes_;
    std::size_t offset_ = 0;
};

std::vector<char> metadataOf(const Scene& scene) {
    Writer out;
    out.putString(scene.name);
    out.put<std::uint64_t>(scene.warnings.size());
    for (const auto& warning : scene.warnings) {
        out.putString(warning);
    }
    out.put<std::uint64_t>(scene.materialFiles.size());
    for (const auto& file : scene.materialFiles) {
        out.putString(file.path);
        out.put<std::uint8_t>(file.present ? 1 : 0);
        out.put<std::uint64_t>(file.hash);
    }
    out.put<std::uint64_t>(scene.materials.size());
    for (const auto& m : scene.materials) {
        out.putString(m.name);
        out.put(m.diffuse);
        out.put(m.specular);
        out.put(m.emissive);
        out.put(m.shininess);
        out.put(m.metalness);
        for (const TextureSlot* slot : textureSlots(m)) {
            out.put(*slot);
        }
        out.put(m.roughnessFactor);
        out.put(m.normalScale);
        out.put(m.occlusionStrength);
        out.put(m.opacity);
        out.put(std::uint8_t(m.alphaMode));
        out.put(m.alphaCutoff);
        out.put<std::uint8_t>(m.doubleSided ? 1 : 0);
    }
    out.put<std::uint64_t>(scene.textures.size());
    for (const Texture& texture : scene.textures) {
        // Field by field: the struct has padding, whose bytes would make entries differ.
        out.put(texture.image);
        out.put<std::uint8_t>(texture.srgb ? 1 : 0);
        const SamplerSettings& sampler = texture.sampler;
        for (const auto value : {std::uint8_t(sampler.wrapU), std::uint8_t(sampler.wrapV),
                                 std::uint8_t(sampler.magFilter), std::uint8_t(sampler.minFilter),
                                 std::uint8_t(sampler.mipFilter), std::uint8_t(sampler.mipmaps)}) {
            out.put(value);
        }
    }
    out.put<std::uint64_t>(scene.images.size());
    for (std::size_t i = 0; i < scene.images.size(); ++i) {
        out.putString(scene.images[i].source);
        const ImageSource empty;
        const ImageSource& source = i < scene.imageSources.size() ? scene.imageSources[i] : empty;
        out.putString(source.file);
        out.put(source.offset);
        out.put(source.length);
        out.putString(std::string(source.bytes.begin(), source.bytes.end()));
        out.put<std::uint8_t>(source.bumpMap ? 1 : 0);
        out.put(source.bumpScale);
    }
    out.put<std::uint64_t>(scene.draws.size());
    for (const auto& draw : scene.draws) {
        out.put(draw.firstIndex);
        out.put(draw.indexCount);
        out.put(draw.materialIndex);
        out.put<std::uint8_t>(draw.closed ? 1 : 0);
    }
    out.put(scene.bounds);
    return out.bytes();
}

void readMetadata(const std::vector<char>& bytes, Scene& scene) {
    Reader in(bytes);
    scene.name = in.getString();
    scene.warnings.resize(in.getCount(8));
    for (auto& warning : scene.warnings) {
        warning = in.getString();
    }
    scene.materialFiles.resize(in.getCount(17));
    for (auto& file : scene.materialFiles) {
        file.path = in.getString();
        file.present = in.get<std::uint8_t>() != 0;
        file.hash = in.get<std::uint64_t>();
    }
    constexpr std::size_t kMaterialBytes = 8 + 44 + 8 * sizeof(TextureSlot) + 16 + 1 + 4 + 1;
    scene.materials.resize(in.getCount(kMaterialBytes));
    for (auto& m : scene.materials) {
        m.name = in.getString();
        m.diffuse = in.get<glm::vec3>();
        m.specular = in.get<glm::vec3>();
        m.emissive = in.get<glm::vec3>();
        m.shininess = in.get<float>();
        m.metalness = in.get<float>();
        for (TextureSlot* slot : textureSlots(m)) {
            *slot = in.get<TextureSlot>();
        }
        m.roughnessFactor = in.get<float>();
        m.normalScale = in.get<float>();
        m.occlusionStrength = in.get<float>();
        m.opacity = in.get<float>();
        m.alphaMode = AlphaMode(in.get<std::uint8_t>());
        m.alphaCutoff = in.get<float>();
        m.doubleSided = in.get<std::uint8_t>() != 0;
    }
    scene.textures.resize(in.getCount(4 + 1 + 6));
    for (auto& texture : scene.textures) {
        texture.image = in.get<std::uint32_t>();
        texture.srgb = in.get<std::uint8_t>() != 0;
        const auto wrap = [&] {
            const auto value = in.get<std::uint8_t>();
            if (value > std::uint8_t(TextureWrap::ClampToEdge)) {
                throw Truncated();
            }
            return TextureWrap(value);
        };
        const auto filter = [&] {
            const auto value = in.get<std::uint8_t>();
            if (value > std::uint8_t(TextureFilter::Linear)) {
                throw Truncated();
            }
            return TextureFilter(value);
        };
        texture.sampler.wrapU = wrap();
        texture.sampler.wrapV = wrap();
        texture.sampler.magFilter = filter();
        texture.sampler.minFilter = filter();
        texture.sampler.mipFilter = filter();
        texture.sampler.mipmaps = in.get<std::uint8_t>() != 0;
    }
    scene.images.resize(in.getCount(8 + 8 + 16 + 8 + 1 + 4));
    scene.imageSources.resize(scene.images.size());
    for (std::size_t i = 0; i < scene.images.size(); ++i) {
        scene.images[i].source = in.getString();
        ImageSource& source = scene.imageSources[i];
        source.file = in.getString();
        source.offset = in.get<std::uint64_t>();
        source.length = in.get<std::uint64_t>();
        const std::string encoded = in.getString();
        source.bytes.assign(encoded.begin(), encoded.end());
        source.bumpMap = in.get<std::uint8_t>() != 0;
        source.bumpScale = in.get<float>();
    }
    scene.draws.resize(in.getCount(kDrawBytes));
    for (auto& draw : scene.draws) {
        draw.firstIndex = in.get<std::uint32_t>();
        draw.indexCount = in.get<std::uint32_t>();
        draw.materialIndex = in.get<std::uint32_t>();
        draw.closed = in.get<std::uint8_t>() != 0;
    }
    scene.bounds = in.get<Bounds>();
    if (!in.atEnd()) {
        throw Truncated();  // trailing bytes: not what this version writes
    }
}

// True if every MTL file still has the content (or absence) the entry was built from. A file
// that cannot be read now (gone, a directory, a device, no permission) counts as absent, as the
// loader would have seen it.
bool materialFilesUnchanged(const Scene& scene) {
    for (const auto& file : scene.materialFiles) {
        std::optional<FileDigest> digest;
        try {
            digest = hashFile(file.path, file.path);
        } catch (const UserError&) {
        }
        if (digest.has_value() != file.present) {
            return false;
        }
        if (digest && digest->hash != file.hash) {
            return false;
        }
    }
    return true;
}

// Reads exactly `size` bytes; false at a short read or an error.
bool readExact(const FileDescriptor& in, void* data, std::uint64_t size) {
    auto* bytes = static_cast<char*>(data);
    while (size > 0) {
        const long long got = in.read(bytes, static_cast<std::size_t>(size));
        if (got <= 0) {
            return false;
        }
        bytes += got;
        size -= static_cast<std::uint64_t>(got);
    }
    return true;
}

template <typename T>
bool readArray(const FileDescriptor& in, std::vector<T>& out, std::uint64_t count) {
    out.resize(count);
    return readExact(in, out.data(), count * sizeof(T));
}

}  // namespace

void MeshCache::sealEntry(std::vector<char>& bytes, std::uint64_t objHash, std::uint64_t objSize) {
    if (bytes.size() < sizeof(Header)) {
        return;
    }
    Header header;
    std::memcpy(&header, bytes.data(), sizeof(header));
    header.objHash = objHash;
    header.objSize = objSize;
    // Checksums of whatever the header's sizes select, as far as the bytes reach.
    const std::uint64_t available = bytes.size() - sizeof(Header);
    const char* body = bytes.data() + sizeof(Header);
    const auto section = [&](std::uint64_t offset, std::uint64_t size) {
        if (offset > available) {
            return hash64("", 0);
        }
        return hash64(body + offset, std::min(size, available - offset));
    };
    const std::uint64_t vertexBytes = header.vertexCount * sizeof(Vertex);
    header.metadataHash = section(0, header.metadataBytes);
    header.vertexHash = section(header.metadataBytes, vertexBytes);
    header.indexHash = section(header.metadataBytes + vertexBytes, header.indexCount * 4);
    std::memcpy(bytes.data(), &header, sizeof(header));
}

std::optional<std::filesystem::path> MeshCache::defaultDirectory() {
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0') {
        return std::filesystem::path(xdg) / "shadelab";
    }
    if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
        return std::filesystem::path(home) / ".cache" / "shadelab";
    }
#if defined(_WIN32)
    // Where Windows programs keep caches: %LOCALAPPDATA%/shadelab.
    if (const char* local = std::getenv("LOCALAPPDATA"); local != nullptr && *local != '\0') {
        return std::filesystem::path(local) / "shadelab";
    }
#endif
    return std::nullopt;
}

std::filesystem::path MeshCache::entryPath(const std::filesystem::path& objPath,
                                           std::uint64_t objHash) const {
    // The absolute path is part of the key: the same text in two folders may name different
    // MTL files.
    std::error_code error;
    const std::string absolute =
        std::filesystem::absolute(objPath, error).lexically_normal().string();
    const std::uint64_t key = hash64(absolute, objHash ^ kLoaderVersion);
    char name[32];
    std::snprintf(name, sizeof(name), "%016llx.mesh", static_cast<unsigned long long>(key));
    return directory_ / name;
}

std::optional<Scene> MeshCache::load(const std::filesystem::path& objPath, std::uint64_t objHash,
                                     std::uint64_t objSize, std::string& problem) const {
    const std::filesystem::path path = entryPath(objPath, objHash);
    std::error_code missing;
    if (!std::filesystem::exists(path, missing)) {
        return std::nullopt;  // no entry yet: not a problem
    }
    // The cache folder is the user's too: whatever sits there (a pipe, a folder) is refused
    // without waiting, as any input is.
    InputFile entry;
    try {
        entry = openInputFile(path, "mesh cache " + path.string());
    } catch (const UserError& error) {
        problem = std::string(error.what()) + "; rebuilding it";
        return std::nullopt;
    }
    const FileDescriptor& in = entry.descriptor;
    const auto fail = [&](const char* why) {
        problem = "mesh cache " + path.string() + " is " + why + "; rebuilding it";
        return std::nullopt;
    };
    Header header{};
    if (!readExact(in, &header, sizeof(header))) {
        return fail("truncated");
    }
    if (std::memcmp(header.magic, kMagic, sizeof(kMagic)) != 0) {
        return fail("not a shadelab mesh cache");
    }
    if (header.formatVersion != kFormatVersion || header.loaderVersion != kLoaderVersion) {
        return fail("from another shadelab version");
    }
    if (header.objHash != objHash || header.objSize != objSize) {
        return fail("stale (built from a different OBJ)");
    }
    // Sizes come from the file: refuse counts the file cannot hold before allocating.
    const std::uint64_t fileSize = entry.size;
    if (header.metadataBytes > fileSize || header.vertexCount > fileSize / sizeof(Vertex) ||
        header.indexCount > fileSize / sizeof(std::uint32_t) ||
        sizeof(Header) + header.metadataBytes + header.vertexCount * sizeof(Vertex) +
                header.indexCount * sizeof(std::uint32_t) !=
            fileSize) {
        return fail("truncated");
    }
    std::vector<char> metadata(header.metadataBytes);
    Scene scene;
    if (!readExact(in, metadata.data(), metadata.size()) ||
        !readArray(in, scene.vertices, header.vertexCount) ||
        !readArray(in, scene.indices, header.indexCount)) {
        return fail("truncated");
    }
    if (hash64(metadata.data(), metadata.size()) != header.metadataHash ||
        hash64(scene.vertices.data(), scene.vertices.size() * sizeof(Vertex)) !=
            header.vertexHash ||
        hash64(scene.indices.data(), scene.indices.size() * sizeof(std::uint32_t)) !=
            header.indexHash) {
        return fail("corrupt (checksum mismatch)");
    }
    try {
        readMetadata(metadata, scene);
    } catch (const Truncated&) {
        return fail("corrupt (malformed metadata)");
    }
    // The checksums only prove the file is what was written; the draws must still fit.
    for (const DrawRange& draw : scene.draws) {
        if (draw.firstIndex > scene.indices.size() ||
            draw.indexCount > scene.indices.size() - draw.firstIndex ||
            draw.materialIndex >= scene.materials.size() || draw.firstIndex % 3 != 0 ||
            draw.indexCount % 3 != 0) {
            // Whole triangles: the deferred path numbers them from the index buffer's start.
            return fail("corrupt (draw out of range)");
        }
    }
    // Texture references must fit too; the images themselves are checked when decoded.
    for (const Texture& texture : scene.textures) {
        if (texture.image >= scene.images.size()) {
            return fail("corrupt (texture out of range)");
        }
    }
    for (const Material& material : scene.materials) {
        for (const TextureSlot* slot : textureSlots(material)) {
            if (slot->texture < -1 ||
                (slot->present() && std::size_t(slot->texture) >= scene.textures.size()) ||
                slot->channel > 3) {
                return fail("corrupt (texture slot out of range)");
            }
        }
        if (std::uint8_t(material.alphaMode) > std::uint8_t(AlphaMode::Blend)) {
            return fail("corrupt (alpha mode out of range)");
        }
    }
    for (const std::uint32_t index : scene.indices) {
        if (index >= scene.vertices.size()) {
            return fail("corrupt (index out of range)");
        }
    }
    if (!materialFilesUnchanged(scene)) {
        return fail("stale (its MTL files changed)");
    }
    return scene;
}

void MeshCache::store(const std::filesystem::path& objPath, std::uint64_t objHash,
                      std::uint64_t objSize, const Scene& scene) const {
    std::error_code error;
    std::filesystem::create_directories(directory_, error);
    if (error) {
        throw UserError("mesh cache folder " + directory_.string() +
                        " cannot be created: " + error.message());
    }
    const std::vector<char> metadata = metadataOf(scene);
    Header header{};
    std::memcpy(header.magic, kMagic, sizeof(kMagic));
    header.formatVersion = kFormatVersion;
    header.loaderVersion = kLoaderVersion;
    header.objHash = objHash;
    header.objSize = objSize;
    header.metadataBytes = metadata.size();
    header.metadataHash = hash64(metadata.data(), metadata.size());
    header.vertexCount = scene.vertices.size();
    header.vertexHash = hash64(scene.vertices.data(), scene.vertices.size() * sizeof(Vertex));
    header.indexCount = scene.indices.size();
    header.indexHash = hash64(scene.indices.data(), scene.indices.size() * sizeof(std::uint32_t));

    const std::filesystem::path path = entryPath(objPath, objHash);
    // Complete or not at all: a reader never sees a half-written entry.
    try {
        ReplacingFile out(path);
        out.write(&header, sizeof(header));
        out.write(metadata.data(), metadata.size());
        out.write(scene.vertices.data(), scene.vertices.size() * sizeof(Vertex));
        out.write(scene.indices.data(), scene.indices.size() * sizeof(std::uint32_t));
        out.commit();
    } catch (const UserError& failure) {
        throw UserError("mesh cache " + std::string(failure.what()));
    }
}

}  // namespace shadelab
