#include "scene/gltf/gltf_loader.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <set>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "io/image_decode.hpp"
#include "scene/gltf/gltf_accessors.hpp"
#include "scene/gltf/gltf_materials.hpp"
#include "scene/model_paths.hpp"
#include "scene/tangents.hpp"
#include "scene/text_input.hpp"
#include "util/errors.hpp"
#include "util/hash.hpp"

namespace shadelab {

namespace {

// The extensions whose meaning shadelab implements; a file that requires any other is refused.
// KHR_mesh_quantization only widens the accessor types, all of which AccessorReader reads.
const std::set<std::string> kSupportedExtensions = {
    "KHR_texture_transform", "KHR_materials_emissive_strength", "KHR_mesh_quantization"};

// What the file callbacks share: where the model is, and what they read or refused.
struct FileContext {
    std::filesystem::path folder;  // absolute, lexically normal
    std::string label;
    std::vector<SourceFile> files;  // every external file read, for the mesh cache
    std::string problem;            // the first refusal, for the error message
};

bool fileExists(const std::string& path, void* user) {
    (void)user;
    std::error_code error;
    return std::filesystem::exists(path, error);
}

std::string expandFilePath(const std::string& path, void*) {
    return path;
}

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                   void* user) {
    auto& context = *static_cast<FileContext*>(user);
    const std::filesystem::path resolved = std::filesystem::absolute(path).lexically_normal();
    const std::string name = relativeName(resolved, context.folder);
    std::string problem;
    if (!isInsideFolder(resolved, context.folder)) {
        problem = "is outside the model's folder and is not read";
    } else {
        std::vector<std::uint8_t> bytes;
        std::error_code error;
        const std::uint64_t size = std::filesystem::is_regular_file(resolved, error)
                                       ? std::filesystem::file_size(resolved, error)
                                       : 0;
        if (size > GltfLimits::kMaxBufferBytes) {
            problem = "is larger than the limit of " +
                      std::to_string(GltfLimits::kMaxBufferBytes >> 20) + " MiB";
        } else if (size > 0 && readFileRange(resolved, 0, 0, bytes, problem)) {
            context.files.push_back({resolved.string(), true, hash64(bytes.data(), bytes.size())});
            out->assign(bytes.begin(), bytes.end());
            return true;
        } else if (problem.empty()) {
            readFileRange(resolved, 0, 0, bytes, problem);
            if (problem.empty()) {
                problem = "is empty";
            }
        }
        context.files.push_back({resolved.string(), false, 0});
    }
    if (context.problem.empty()) {
        context.problem = "'" + name + "' " + problem;
    }
    if (err != nullptr) {
        *err += problem;
    }
    return false;
}

bool keepImageBytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                    const unsigned char* bytes, int size, void*) {
    // Images in buffer views are located later from the view (and read straight from the
    // file on every load); only data URIs have bytes nowhere else.
    if (image->bufferView < 0 && bytes != nullptr && size > 0) {
        image->image.assign(bytes, bytes + size);
    }
    return true;
}

// The first line of tinygltf's error text, which may hold several.
std::string firstLine(const std::string& text) {
    std::string line = text.substr(0, text.find('\n'));
    while (!line.empty() && (line.back() == ' ' || line.back() == '\r' || line.back() == '.')) {
        line.pop_back();
    }
    // Some name the offending URI, which may be a data URI of megabytes.
    constexpr std::size_t kMaxLength = 200;
    if (line.size() > kMaxLength) {
        line = line.substr(0, kMaxLength) + "...";
    }
    return line.empty() ? "is not a valid glTF file" : line;
}

bool isGlb(std::span<const std::uint8_t> bytes) {
    return bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
}

// Where the BIN chunk's data starts in a .glb file (after the 12-byte header, the JSON chunk
// and the BIN chunk's own 8-byte header).
std::uint64_t glbBinOffset(std::span<const std::uint8_t> bytes) {
    std::uint32_t jsonLength = 0;
    std::memcpy(&jsonLength, bytes.data() + 12, 4);
    return 12 + 8 + std::uint64_t(jsonLength) + 8;
}

glm::dmat4 localTransform(const tinygltf::Node& node) {
    if (node.matrix.size() == 16) {
        glm::dmat4 m;
        for (int c = 0; c < 4; ++c) {
            for (int r = 0; r < 4; ++r) {
                m[c][r] = node.matrix[std::size_t(c * 4 + r)];
            }
        }
        return m;
    }
    glm::dmat4 m(1.0);
    if (node.translation.size() == 3) {
        m = glm::translate(
            m, glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
    }
    if (node.rotation.size() == 4) {
        // glTF stores x, y, z, w; glm's constructor takes w first.
        const glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
        m = m * glm::mat4_cast(glm::normalize(q));
    }
    if (node.scale.size() == 3) {
        m = glm::scale(m, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
    }
    return m;
}

struct Instance {
    int mesh;
    glm::dmat4 world;
};

class GltfSceneBuilder {
  public:
    GltfSceneBuilder(const tinygltf::Model& model, const std::string& label, Scene& scene,
                     GltfMaterialConverter& materials)
        : model_(model),
          label_(label),
          scene_(scene),
          materials_(materials),
          accessors_(model, label) {}

    void build(int sceneIndex);

  private:
    std::vector<Instance> flattenNodes(const tinygltf::Scene& root) const;
    void addPrimitive(const tinygltf::Primitive& primitive, const glm::dmat4& world, int meshIndex,
                      std::size_t primitiveIndex);
    std::uint32_t materialSlot(int gltfMaterial);
    [[noreturn]] void fail(const std::string& what) const { throw UserError(label_ + ": " + what); }

    const tinygltf::Model& model_;
    const std::string& label_;
    Scene& scene_;
    GltfMaterialConverter& materials_;
    AccessorReader accessors_;
    std::vector<std::int64_t> materialIndex_;            // glTF material + 1 -> scene material
    std::vector<std::vector<std::uint32_t>> triangles_;  // per scene material
    std::size_t skippedPrimitives_ = 0;
};

std::vector<Instance> GltfSceneBuilder::flattenNodes(const tinygltf::Scene& root) const {
    // Depth-first with an explicit stack: deep hierarchies cannot overflow the call stack.
    // 0: not seen, 1: on the current path, 2: done. A child on the current path is a cycle;
    // a child already done has two parents, which glTF forbids too.
    std::vector<std::uint8_t> state(model_.nodes.size(), 0);
    std::vector<Instance> instances;
    struct Frame {
        int node;
        glm::dmat4 world;
        std::size_t nextChild;
    };
    std::vector<Frame> stack;
    const auto enter = [&](int node, const glm::dmat4& parent) {
        if (node < 0 || std::size_t(node) >= model_.nodes.size()) {
            fail("node " + std::to_string(node) + " does not exist (" +
                 std::to_string(model_.nodes.size()) + " nodes)");
        }
        if (state[std::size_t(node)] == 1) {
            fail("the node graph has a cycle through node " + std::to_string(node));
        }
        if (state[std::size_t(node)] == 2) {
            fail("node " + std::to_string(node) + " has more than one parent");
        }
        state[std::size_t(node)] = 1;
        const tinygltf::Node& n = model_.nodes[std::size_t(node)];
        const glm::dmat4 world = parent * localTransform(n);
        if (n.mesh >= 0) {
            if (std::size_t(n.mesh) >= model_.meshes.size()) {
                fail("node " + std::to_string(node) + " names mesh " + std::to_string(n.mesh) +
                     ", which does not exist");
            }
            instances.push_back({n.mesh, world});
        }
        stack.push_back({node, world, 0});
    };
    for (const int node : root.nodes) {
        enter(node, glm::dmat4(1.0));
        while (!stack.empty()) {
            Frame& top = stack.back();
            const tinygltf::Node& n = model_.nodes[std::size_t(top.node)];
            if (top.nextChild < n.children.size()) {
                const int child = n.children[top.nextChild++];
                const glm::dmat4 world = top.world;
                enter(child, world);
            } else {
                state[std::size_t(top.node)] = 2;
                stack.pop_back();
            }
        }
    }
    return instances;
}

std::uint32_t GltfSceneBuilder::materialSlot(int gltfMaterial) {
    if (gltfMaterial < -1 || gltfMaterial >= int(model_.materials.size())) {
        fail("material " + std::to_string(gltfMaterial) + " does not exist");
    }
    const std::size_t key = std::size_t(gltfMaterial + 1);
    if (materialIndex_.size() <= key) {
        materialIndex_.resize(model_.materials.size() + 1, -1);
    }
    if (materialIndex_[key] < 0) {
        materialIndex_[key] = std::int64_t(scene_.materials.size());
        scene_.materials.push_back(materials_.convert(gltfMaterial));
        triangles_.emplace_back();
    }
    return std::uint32_t(materialIndex_[key]);
}

void GltfSceneBuilder::addPrimitive(const tinygltf::Primitive& primitive, const glm::dmat4& world,
                                    int meshIndex, std::size_t primitiveIndex) {
    const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        ++skippedPrimitives_;
        return;
    }
    const std::string where =
        "mesh " + std::to_string(meshIndex) + " primitive " + std::to_string(primitiveIndex);
    const auto attribute = [&](const char* name) {
        const auto found = primitive.attributes.find(name);
        return found == primitive.attributes.end() ? -1 : found->second;
    };
    const int positionAccessor = attribute("POSITION");
    if (positionAccessor < 0) {
        fail(where + " has no POSITION attribute");
    }
    const std::vector<glm::vec4> positions =
        accessors_.readFloats(positionAccessor, 3, 3, "POSITION");
    const std::uint64_t vertexCount = positions.size();
    for (const glm::vec4& p : positions) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
            fail(where + ": POSITION has a non-finite value");
        }
    }
    const auto optional = [&](const char* name, int minComponents, int maxComponents) {
        std::vector<glm::vec4> values;
        if (const int index = attribute(name); index >= 0) {
            values = accessors_.readFloats(index, minComponents, maxComponents, name);
            if (values.size() != vertexCount) {
                fail(where + ": " + name + " has " + std::to_string(values.size()) +
                     " elements, POSITION " + std::to_string(vertexCount));
            }
        }
        return values;
    };
    const std::vector<glm::vec4> normals = optional("NORMAL", 3, 3);
    const std::vector<glm::vec4> uvs = optional("TEXCOORD_0", 2, 2);
    const std::vector<glm::vec4> tangents = optional("TANGENT", 4, 4);
    const std::vector<glm::vec4> colours = optional("COLOR_0", 3, 4);
    const bool rgbColour =
        !colours.empty() &&
        model_.accessors[std::size_t(attribute("COLOR_0"))].type == TINYGLTF_TYPE_VEC3;

    // The corners of each triangle, as vertex numbers of this primitive.
    std::vector<std::uint32_t> corners;
    if (primitive.indices >= 0) {
        corners = accessors_.readIndices(primitive.indices);
        for (const std::uint32_t index : corners) {
            if (index >= vertexCount) {
                fail(where + ": index " + std::to_string(index) + " is out of range (" +
                     std::to_string(vertexCount) + " vertices)");
            }
        }
    } else {
        corners.resize(vertexCount);
        for (std::uint64_t i = 0; i < vertexCount; ++i) {
            corners[i] = std::uint32_t(i);
        }
    }
    std::vector<std::uint32_t> triangles;
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        triangles.assign(corners.begin(), corners.begin() + std::ptrdiff_t(corners.size() / 3 * 3));
    } else if (corners.size() >= 3) {
        triangles.reserve((corners.size() - 2) * 3);
        for (std::size_t i = 0; i + 2 < corners.size(); ++i) {
            if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
                // glTF: triangle i is (i, i + 1 + i % 2, i + 2 - i % 2), keeping the winding.
                triangles.insert(triangles.end(),
                                 {corners[i], corners[i + 1 + i % 2], corners[i + 2 - i % 2]});
            } else {
                triangles.insert(triangles.end(), {corners[i + 1], corners[i + 2], corners[0]});
            }
        }
    }

    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            if (!std::isfinite(world[c][r])) {
                fail(where + " is placed by a non-finite node transform");
            }
        }
    }
    const glm::mat4 toWorld(world);
    const glm::mat3 linear(world);
    const glm::mat3 normalMatrix = glm::inverseTranspose(glm::dmat3(world));
    const bool mirrored = glm::determinant(glm::dmat3(world)) < 0.0;

    const std::uint64_t base = scene_.vertices.size();
    const bool flat = normals.empty();  // glTF: no normals means flat shading
    const std::uint64_t added = flat ? triangles.size() : vertexCount;
    if (base + added > GltfLimits::kMaxVertices ||
        scene_.indices.size() + triangles.size() > GltfLimits::kMaxIndices) {
        fail("the flattened scene has more than " + std::to_string(GltfLimits::kMaxVertices) +
             " vertices or " + std::to_string(GltfLimits::kMaxIndices) + " indices");
    }
    const auto makeVertex = [&](std::uint32_t i) {
        Vertex v;
        v.position = glm::vec3(toWorld * glm::vec4(glm::vec3(positions[i]), 1.0f));
        v.normal = normals.empty() ? glm::vec3(0.0f) : glm::vec3(normals[i]);
        // Non-finite attributes other than positions fall back to their defaults.
        const auto finite = [](const glm::vec4& value) {
            return std::isfinite(value.x) && std::isfinite(value.y) && std::isfinite(value.z) &&
                   std::isfinite(value.w);
        };
        if (!normals.empty() && !finite(normals[i])) {
            v.normal = glm::vec3(0.0f);
        }
        v.uv = uvs.empty() || !finite(uvs[i]) ? glm::vec2(0.0f) : glm::vec2(uvs[i]);
        if (!tangents.empty() && finite(tangents[i])) {
            const glm::vec3 t = linear * glm::vec3(tangents[i]);
            const float length = glm::length(t);
            // Mirroring flips cross(normal, tangent); w flips with it so the bitangent
            // keeps following the transformed surface.
            const float w = (tangents[i].w < 0.0f ? -1.0f : 1.0f) * (mirrored ? -1.0f : 1.0f);
            v.tangent =
                length > 0.0f && std::isfinite(length) ? glm::vec4(t / length, w) : glm::vec4(0.0f);
        }
        if (!colours.empty() && finite(colours[i])) {
            v.color = rgbColour ? glm::vec4(glm::vec3(colours[i]), 1.0f) : colours[i];
        }
        return v;
    };
    const std::uint32_t material = materialSlot(primitive.material);
    std::vector<std::uint32_t>& out = triangles_[material];
    const std::size_t firstOut = out.size();
    if (flat) {
        for (std::size_t t = 0; t < triangles.size(); ++t) {
            scene_.vertices.push_back(makeVertex(triangles[t]));
            out.push_back(std::uint32_t(base + t));
        }
    } else {
        for (std::uint64_t i = 0; i < vertexCount; ++i) {
            scene_.vertices.push_back(makeVertex(std::uint32_t(i)));
        }
        for (const std::uint32_t corner : triangles) {
            out.push_back(std::uint32_t(base + corner));
        }
    }
    // Winding: a mirroring transform turns counter-clockwise triangles clockwise.
    if (mirrored) {
        for (std::size_t t = firstOut; t + 2 < out.size(); t += 3) {
            std::swap(out[t + 1], out[t + 2]);
        }
    }
    std::span<Vertex> addedVertices(scene_.vertices.data() + base, scene_.vertices.size() - base);
    for (std::size_t t = firstOut; t + 2 < out.size(); t += 3) {
        Vertex& a = scene_.vertices[out[t]];
        Vertex& b = scene_.vertices[out[t + 1]];
        Vertex& c = scene_.vertices[out[t + 2]];
        if (flat) {
            glm::vec3 n = glm::cross(b.position - a.position, c.position - a.position);
            const float length = glm::length(n);
            n = length > 0.0f && std::isfinite(length) ? n / length : glm::vec3(0, 0, 1);
            a.normal = b.normal = c.normal = n;
        }
    }
    if (!flat) {
        for (Vertex& v : addedVertices) {
            glm::vec3 n = normalMatrix * v.normal;
            const float length = glm::length(n);
            v.normal = length > 0.0f && std::isfinite(length) ? n / length : glm::vec3(0, 0, 1);
        }
    }
    if (tangents.empty() && scene_.materials[material].normalMap.present()) {
        // Indices relative to this primitive's vertices.
        std::vector<std::uint32_t> local(out.begin() + std::ptrdiff_t(firstOut), out.end());
        for (std::uint32_t& index : local) {
            index -= std::uint32_t(base);
        }
        generateTangents(addedVertices, local);
    }
}

void GltfSceneBuilder::build(int sceneIndex) {
    const std::vector<Instance> instances = flattenNodes(model_.scenes[std::size_t(sceneIndex)]);
    for (const Instance& instance : instances) {
        const tinygltf::Mesh& mesh = model_.meshes[std::size_t(instance.mesh)];
        for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
            addPrimitive(mesh.primitives[p], instance.world, instance.mesh, p);
        }
    }
    if (skippedPrimitives_ > 0) {
        scene_.warnings.push_back(label_ + ": " + std::to_string(skippedPrimitives_) +
                                  " primitive" + (skippedPrimitives_ == 1 ? "" : "s") +
                                  " of points or lines skipped (shadelab draws triangles)");
    }
    // One draw per material, in order of first use; materials that got no triangles (all
    // their primitives empty) are dropped, so draw i uses material i.
    std::vector<Material> used;
    for (std::size_t m = 0; m < triangles_.size(); ++m) {
        if (triangles_[m].empty()) {
            continue;
        }
        DrawRange draw;
        draw.firstIndex = std::uint32_t(scene_.indices.size());
        draw.indexCount = std::uint32_t(triangles_[m].size());
        draw.materialIndex = std::uint32_t(used.size());
        used.push_back(std::move(scene_.materials[m]));
        scene_.indices.insert(scene_.indices.end(), triangles_[m].begin(), triangles_[m].end());
        scene_.draws.push_back(draw);
    }
    scene_.materials = std::move(used);
    if (scene_.indices.empty()) {
        fail("has no triangles to render");
    }
}

// Locates every image: a file inside the model's folder, a range of a buffer, or data-URI bytes.
std::vector<bool> locateImages(const tinygltf::Model& model, const std::filesystem::path& path,
                               const std::filesystem::path& folder, const std::string& label,
                               std::span<const std::uint8_t> bytes,
                               const std::vector<std::string>& bufferFiles, Scene& scene) {
    std::vector<bool> usable(model.images.size(), false);
    scene.images.resize(model.images.size());
    scene.imageSources.resize(model.images.size());
    const bool binary = isGlb(bytes);
    for (std::size_t i = 0; i < model.images.size(); ++i) {
        const tinygltf::Image& image = model.images[i];
        TextureImage& target = scene.images[i];
        ImageSource& source = scene.imageSources[i];
        const std::string name = label + ": image " + std::to_string(i);
        if (image.bufferView >= 0) {
            target.source = name;
            if (std::size_t(image.bufferView) >= model.bufferViews.size()) {
                scene.warnings.push_back(name + " names a buffer view that does not exist");
                continue;
            }
            const tinygltf::BufferView& view = model.bufferViews[std::size_t(image.bufferView)];
            if (view.buffer < 0 || std::size_t(view.buffer) >= model.buffers.size()) {
                scene.warnings.push_back(name + " names a buffer that does not exist");
                continue;
            }
            const tinygltf::Buffer& buffer = model.buffers[std::size_t(view.buffer)];
            if (view.byteOffset > buffer.data.size() ||
                view.byteLength > buffer.data.size() - view.byteOffset || view.byteLength == 0) {
                scene.warnings.push_back(name + ": buffer view " +
                                         std::to_string(image.bufferView) +
                                         " is empty or reaches past its buffer");
                continue;
            }
            const std::string& file = bufferFiles[std::size_t(view.buffer)];
            if (!file.empty()) {
                source.file = file;
                source.offset = view.byteOffset;
                source.length = view.byteLength;
                if (binary && file == path.string()) {
                    source.offset += glbBinOffset(bytes);
                }
            } else {
                source.bytes.assign(
                    buffer.data.begin() + std::ptrdiff_t(view.byteOffset),
                    buffer.data.begin() + std::ptrdiff_t(view.byteOffset + view.byteLength));
            }
            usable[i] = true;
        } else if (!image.uri.empty() && image.uri.rfind("data:", 0) != 0) {
            const std::string uri = percentDecoded(image.uri);
            const std::filesystem::path resolved = (folder / uri).lexically_normal();
            target.source = (path.parent_path() / uri).lexically_normal().string();
            if (!isInsideFolder(resolved, folder)) {
                scene.warnings.push_back(label + ": image " + std::to_string(i) + " '" + uri +
                                         "' is outside the model's folder and is not read");
                continue;
            }
            source.file = resolved.string();
            usable[i] = true;
        } else {
            target.source = name + " (data URI)";
            source.bytes.assign(image.image.begin(), image.image.end());
            usable[i] = !source.bytes.empty();
            if (!usable[i]) {
                scene.warnings.push_back(name + " has no data");
            }
        }
    }
    return usable;
}

}  // namespace

Scene loadGltfBytes(const std::filesystem::path& path, std::span<const std::uint8_t> bytes) {
    const std::string label = path.string();
    const auto parseStart = std::chrono::steady_clock::now();
    const std::filesystem::path displayFolder = path.parent_path();
    FileContext files;
    files.folder =
        std::filesystem::absolute(displayFolder.empty() ? "." : displayFolder).lexically_normal();
    files.label = label;

    tinygltf::TinyGLTF parser;
    tinygltf::FsCallbacks callbacks{};
    callbacks.FileExists = fileExists;
    callbacks.ExpandFilePath = expandFilePath;
    callbacks.ReadWholeFile = readWholeFile;
    callbacks.WriteWholeFile = nullptr;
    callbacks.user_data = &files;
    parser.SetFsCallbacks(callbacks);
    parser.SetImageLoader(keepImageBytes, nullptr);

    tinygltf::Model model;
    std::string error;
    std::string warning;
    const std::string baseDir = files.folder.string();
    bool parsed = false;
    if (bytes.size() > 0xFFFFFFFFull) {
        throw UserError(label + ": is larger than 4 GiB");
    }
    if (isGlb(bytes)) {
        parsed = parser.LoadBinaryFromMemory(&model, &error, &warning, bytes.data(),
                                             static_cast<unsigned>(bytes.size()), baseDir);
    } else {
        parsed = parser.LoadASCIIFromString(&model, &error, &warning,
                                            reinterpret_cast<const char*>(bytes.data()),
                                            static_cast<unsigned>(bytes.size()), baseDir);
    }
    if (!parsed) {
        throw UserError(label + ": " + (files.problem.empty() ? firstLine(error) : files.problem));
    }

    std::vector<std::string> unsupported;
    for (const std::string& extension : model.extensionsRequired) {
        if (!kSupportedExtensions.count(extension)) {
            unsupported.push_back(extension);
        }
    }
    if (!unsupported.empty()) {
        std::string names;
        for (const std::string& extension : unsupported) {
            names += (names.empty() ? "" : ", ") + extension;
        }
        throw UserError(label + ": requires unsupported glTF extension" +
                        (unsupported.size() == 1 ? " " : "s ") + names);
    }
    if (model.scenes.empty()) {
        throw UserError(label + ": has no scene to render");
    }
    const int sceneIndex =
        model.defaultScene >= 0 && std::size_t(model.defaultScene) < model.scenes.size()
            ? model.defaultScene
            : 0;

    Scene scene;
    scene.name = path.stem().string();
    // Which buffers are files (for images read from them on every load).
    std::vector<std::string> bufferFiles(model.buffers.size());
    for (std::size_t b = 0; b < model.buffers.size(); ++b) {
        const std::string& uri = model.buffers[b].uri;
        if (uri.empty()) {
            // The GLB's BIN chunk: read again from the file when it is one (not a pipe).
            std::error_code statusError;
            if (isGlb(bytes) && std::filesystem::is_regular_file(path, statusError)) {
                bufferFiles[b] = path.string();
            }
        } else if (uri.rfind("data:", 0) != 0) {
            bufferFiles[b] = (files.folder / percentDecoded(uri)).lexically_normal().string();
        }
    }
    const std::vector<bool> usableImages =
        locateImages(model, path, files.folder, label, bytes, bufferFiles, scene);
    GltfMaterialConverter materials(model, label, usableImages, scene);
    GltfSceneBuilder builder(model, label, scene, materials);
    builder.build(sceneIndex);
    scene.materialFiles = std::move(files.files);
    computeBounds(scene);
    scene.load.readMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - parseStart)
            .count();
    return scene;
}

Scene loadGltfFile(const std::filesystem::path& path) {
    const MappedText file(path, path.string());
    const std::string_view text = file.text();
    return loadGltfBytes(
        path, std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

}  // namespace shadelab
