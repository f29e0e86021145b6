#include "scene/gltf/gltf_accessors.hpp"

#include <algorithm>
#include <cstring>

#include "util/errors.hpp"

namespace shadelab {

namespace {

int componentBytes(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return 2;
        case TINYGLTF_COMPONENT_TYPE_INT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return 4;
        default:
            return 0;
    }
}

int typeComponents(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR:
            return 1;
        case TINYGLTF_TYPE_VEC2:
            return 2;
        case TINYGLTF_TYPE_VEC3:
            return 3;
        case TINYGLTF_TYPE_VEC4:
            return 4;
        default:
            return 0;  // matrices are not vertex attributes shadelab reads
    }
}

template <typename T>
T load(const std::uint8_t* p) {
    T value;
    std::memcpy(&value, p, sizeof(T));
    return value;
}

// One component as float; normalized integers as glTF's "Animations" and "Meshes" sections
// define them (signed: max(c / (2^(n-1) - 1), -1)).
float component(const std::uint8_t* p, int componentType, bool normalized) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const float c = float(load<std::int8_t>(p));
            return normalized ? std::max(c / 127.0f, -1.0f) : c;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
            const float c = float(load<std::uint8_t>(p));
            return normalized ? c / 255.0f : c;
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            const float c = float(load<std::int16_t>(p));
            return normalized ? std::max(c / 32767.0f, -1.0f) : c;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            const float c = float(load<std::uint16_t>(p));
            return normalized ? c / 65535.0f : c;
        }
        case TINYGLTF_COMPONENT_TYPE_INT:
            return float(load<std::int32_t>(p));
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
            return float(load<std::uint32_t>(p));
        default:
            return load<float>(p);
    }
}

std::uint32_t unsignedIndex(const std::uint8_t* p, int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return load<std::uint8_t>(p);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return load<std::uint16_t>(p);
        default:
            return load<std::uint32_t>(p);
    }
}

bool isUnsignedIndexType(int componentType) {
    return componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
           componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
           componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
}

}  // namespace

void AccessorReader::fail(int index, const std::string& what) const {
    throw UserError(label_ + ": accessor " + std::to_string(index) + ": " + what);
}

const tinygltf::Accessor& AccessorReader::accessor(int index) const {
    if (index < 0 || std::size_t(index) >= model_.accessors.size()) {
        throw UserError(label_ + ": accessor " + std::to_string(index) + " does not exist (" +
                        std::to_string(model_.accessors.size()) + " accessors)");
    }
    return model_.accessors[std::size_t(index)];
}

std::uint64_t AccessorReader::count(int index) const {
    return accessor(index).count;
}

const std::uint8_t* AccessorReader::viewBytes(int accessorIndex, int view,
                                              std::uint64_t& size) const {
    if (view < 0 || std::size_t(view) >= model_.bufferViews.size()) {
        fail(accessorIndex, "buffer view " + std::to_string(view) + " does not exist");
    }
    const tinygltf::BufferView& bufferView = model_.bufferViews[std::size_t(view)];
    if (bufferView.buffer < 0 || std::size_t(bufferView.buffer) >= model_.buffers.size()) {
        fail(accessorIndex, "buffer view " + std::to_string(view) + " names buffer " +
                                std::to_string(bufferView.buffer) + ", which does not exist");
    }
    const std::vector<unsigned char>& data = model_.buffers[std::size_t(bufferView.buffer)].data;
    if (bufferView.byteOffset > data.size() ||
        bufferView.byteLength > data.size() - bufferView.byteOffset) {
        fail(accessorIndex, "buffer view " + std::to_string(view) + " (bytes " +
                                std::to_string(bufferView.byteOffset) + " + " +
                                std::to_string(bufferView.byteLength) + ") reaches past its " +
                                std::to_string(data.size()) + "-byte buffer");
    }
    size = bufferView.byteLength;
    return data.data() + bufferView.byteOffset;
}

void AccessorReader::checkRange(int index, std::uint64_t offset, std::uint64_t count,
                                std::uint64_t stride, std::uint64_t elementBytes,
                                std::uint64_t size, const char* what) const {
    if (count == 0) {
        return;
    }
    // offset + stride (count - 1) + elementBytes <= size, without overflow.
    if (offset > size || elementBytes > size - offset ||
        (count - 1) > (size - offset - elementBytes) / stride) {
        fail(index, std::string(what) + " of " + std::to_string(count) + " elements of " +
                        std::to_string(elementBytes) + " bytes at offset " +
                        std::to_string(offset) + " (stride " + std::to_string(stride) +
                        ") reach past the " + std::to_string(size) + "-byte buffer view");
    }
}

void AccessorReader::decode(const std::uint8_t* data, std::uint64_t count, std::uint64_t stride,
                            int componentType, int components, bool normalized,
                            glm::vec4* out) const {
    const int bytes = componentBytes(componentType);
    for (std::uint64_t i = 0; i < count; ++i) {
        const std::uint8_t* element = data + i * stride;
        glm::vec4 value(0.0f);
        for (int c = 0; c < components; ++c) {
            value[c] = component(element + c * bytes, componentType, normalized);
        }
        out[i] = value;
    }
}

std::vector<glm::vec4> AccessorReader::readFloats(int index, int minComponents, int maxComponents,
                                                  const char* what) const {
    const tinygltf::Accessor& a = accessor(index);
    const int components = typeComponents(a.type);
    const int bytes = componentBytes(a.componentType);
    if (bytes == 0) {
        fail(index, "has unknown component type " + std::to_string(a.componentType));
    }
    if (components < minComponents || components > maxComponents) {
        fail(index, std::string("has the wrong type for ") + what);
    }
    const std::uint64_t elementBytes = std::uint64_t(components) * std::uint64_t(bytes);
    std::vector<glm::vec4> values;
    if (a.bufferView >= 0) {
        std::uint64_t size = 0;
        const std::uint8_t* data = viewBytes(index, a.bufferView, size);
        const int declaredStride = model_.bufferViews[std::size_t(a.bufferView)].byteStride;
        if (declaredStride != 0 && std::uint64_t(declaredStride) < elementBytes) {
            fail(index, "byte stride " + std::to_string(declaredStride) + " is smaller than its " +
                            std::to_string(elementBytes) + "-byte elements");
        }
        const std::uint64_t stride =
            declaredStride != 0 ? std::uint64_t(declaredStride) : elementBytes;
        checkRange(index, a.byteOffset, a.count, stride, elementBytes, size, "its data");
        values.resize(a.count);
        decode(data + a.byteOffset, a.count, stride, a.componentType, components, a.normalized,
               values.data());
    } else {
        if (a.count > kMaxUnbackedElements) {
            fail(index, "has " + std::to_string(a.count) +
                            " elements and no buffer view (at most " +
                            std::to_string(kMaxUnbackedElements) + ")");
        }
        values.assign(a.count, glm::vec4(0.0f));
    }
    if (a.sparse.isSparse) {
        const std::uint64_t sparseCount = a.sparse.count < 0 ? 0 : std::uint64_t(a.sparse.count);
        if (a.sparse.count < 0 || sparseCount > a.count) {
            fail(index, "sparse count " + std::to_string(a.sparse.count) + " exceeds its count " +
                            std::to_string(a.count));
        }
        const int indexType = a.sparse.indices.componentType;
        if (!isUnsignedIndexType(indexType)) {
            fail(index, "sparse indices have component type " + std::to_string(indexType) +
                            ", not an unsigned integer");
        }
        if (a.sparse.indices.byteOffset < 0 || a.sparse.values.byteOffset < 0) {
            fail(index, "sparse byte offset is negative");
        }
        std::uint64_t indexViewSize = 0;
        const std::uint8_t* indexData =
            viewBytes(index, a.sparse.indices.bufferView, indexViewSize);
        const std::uint64_t indexBytes = std::uint64_t(componentBytes(indexType));
        checkRange(index, std::uint64_t(a.sparse.indices.byteOffset), sparseCount, indexBytes,
                   indexBytes, indexViewSize, "sparse indices");
        std::uint64_t valueViewSize = 0;
        const std::uint8_t* valueData = viewBytes(index, a.sparse.values.bufferView, valueViewSize);
        checkRange(index, std::uint64_t(a.sparse.values.byteOffset), sparseCount, elementBytes,
                   elementBytes, valueViewSize, "sparse values");
        indexData += a.sparse.indices.byteOffset;
        valueData += a.sparse.values.byteOffset;
        for (std::uint64_t i = 0; i < sparseCount; ++i) {
            const std::uint32_t target = unsignedIndex(indexData + i * indexBytes, indexType);
            if (target >= a.count) {
                fail(index, "sparse index " + std::to_string(target) + " is out of range (" +
                                std::to_string(a.count) + " elements)");
            }
            decode(valueData + i * elementBytes, 1, elementBytes, a.componentType, components,
                   a.normalized, &values[target]);
        }
    }
    return values;
}

std::vector<std::uint32_t> AccessorReader::readIndices(int index) const {
    const tinygltf::Accessor& a = accessor(index);
    if (a.type != TINYGLTF_TYPE_SCALAR || !isUnsignedIndexType(a.componentType)) {
        fail(index, "indices must be unsigned integer scalars");
    }
    std::vector<std::uint32_t> indices;
    if (a.bufferView >= 0 && !a.sparse.isSparse) {
        // The common case, read directly: no float round trip for 32-bit indices.
        std::uint64_t size = 0;
        const std::uint8_t* data = viewBytes(index, a.bufferView, size);
        const std::uint64_t elementBytes = std::uint64_t(componentBytes(a.componentType));
        const int declaredStride = model_.bufferViews[std::size_t(a.bufferView)].byteStride;
        const std::uint64_t stride =
            declaredStride > 0 ? std::uint64_t(declaredStride) : elementBytes;
        if (stride < elementBytes) {
            fail(index, "byte stride is smaller than its elements");
        }
        checkRange(index, a.byteOffset, a.count, stride, elementBytes, size, "its data");
        indices.resize(a.count);
        for (std::uint64_t i = 0; i < a.count; ++i) {
            indices[i] = unsignedIndex(data + a.byteOffset + i * stride, a.componentType);
        }
        return indices;
    }
    // Sparse or unbacked indices are rare; floats hold every value below 2^24 exactly, and
    // larger ones are refused rather than rounded.
    const std::vector<glm::vec4> values = readFloats(index, 1, 1, "indices");
    indices.resize(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (values[i].x >= 16777216.0f) {
            fail(index, "sparse index value above 2^24 is not supported");
        }
        indices[i] = std::uint32_t(values[i].x);
    }
    return indices;
}

}  // namespace shadelab
