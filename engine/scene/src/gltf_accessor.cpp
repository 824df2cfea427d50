#include "gltf_accessor.hpp"

#include <algorithm>
#include <cstring>

#include "weave/scene/scene.hpp"

namespace weave::scene::detail {

namespace {

int componentSize(int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return 4;
    default:
        return 0; // INT and DOUBLE are not glTF 2.0 vertex or index types
    }
}

double decode(const unsigned char* p, int componentType, bool normalized) {
    auto load = [p](auto value) {
        std::memcpy(&value, p, sizeof value);
        return value;
    };
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
        const double v = load(std::int8_t{});
        return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
        const double v = load(std::uint8_t{});
        return normalized ? v / 255.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
        const double v = load(std::int16_t{});
        return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        const double v = load(std::uint16_t{});
        return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        const double v = load(std::uint32_t{});
        return normalized ? v / 4294967295.0 : v;
    }
    default:
        return double(load(float{}));
    }
}

struct Reader {
    const tinygltf::Model& model;
    std::string where; // "<file>: accessors[i] (<what>)"

    [[noreturn]] void fail(const std::string& message) const {
        throw SceneError(where + ": " + message);
    }

    // The bytes of `count` elements of `elementSize` bytes at `stride` from bufferView[view].
    const unsigned char* span(int view, std::size_t offset, std::size_t count,
                              std::size_t elementSize, std::size_t stride) const {
        if (view < 0 || std::size_t(view) >= model.bufferViews.size())
            fail("bufferView " + std::to_string(view) + " does not exist");
        const tinygltf::BufferView& bv = model.bufferViews[std::size_t(view)];
        if (bv.buffer < 0 || std::size_t(bv.buffer) >= model.buffers.size())
            fail("bufferViews[" + std::to_string(view) + "] names a missing buffer");
        const tinygltf::Buffer& buffer = model.buffers[std::size_t(bv.buffer)];
        if (bv.byteOffset > buffer.data.size() ||
            bv.byteLength > buffer.data.size() - bv.byteOffset)
            fail("bufferViews[" + std::to_string(view) + "] reaches outside its buffer");
        if (count == 0) return nullptr;
        // offset + (count - 1) * stride + elementSize <= byteLength, without overflow.
        const std::size_t length = bv.byteLength;
        if (offset > length || elementSize > length - offset ||
            (stride > 0 && count - 1 > (length - offset - elementSize) / stride) ||
            (stride == 0 && count > 1))
            fail(std::to_string(count) + " elements reach outside bufferViews[" +
                 std::to_string(view) + "]");
        return buffer.data.data() + bv.byteOffset + offset;
    }
};

} // namespace

AccessorData readAccessor(const tinygltf::Model& model, int index, std::initializer_list<int> types,
                          const std::string& file, const std::string& what) {
    Reader reader{model, file + ": accessors[" + std::to_string(index) + "] (" + what + ")"};
    if (index < 0 || std::size_t(index) >= model.accessors.size()) reader.fail("does not exist");
    const tinygltf::Accessor& acc = model.accessors[std::size_t(index)];
    if (std::find(types.begin(), types.end(), acc.type) == types.end())
        reader.fail("unexpected accessor type " + std::to_string(acc.type));
    const int size = componentSize(acc.componentType);
    if (size == 0) reader.fail("unsupported componentType " + std::to_string(acc.componentType));

    AccessorData data;
    data.count = acc.count;
    data.components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(acc.type));
    const auto components = std::size_t(data.components);
    const std::size_t elementSize = components * std::size_t(size);
    // The elements are checked against the bytes that hold them before anything is allocated
    // (found by fuzz_gltf: a count of 2^31 asked for 48 GB). Without a bufferView the
    // elements are zeros (spec 3.6.2.3), which no bytes bound: at most kMaxZeroElements.
    constexpr std::size_t kMaxZeroElements = std::size_t(1) << 24;
    const unsigned char* base = nullptr;
    std::size_t stride = elementSize;
    if (acc.bufferView >= 0) {
        if (std::size_t(acc.bufferView) >= model.bufferViews.size())
            reader.fail("bufferView " + std::to_string(acc.bufferView) + " does not exist");
        const std::size_t viewStride = model.bufferViews[std::size_t(acc.bufferView)].byteStride;
        stride = viewStride ? viewStride : elementSize;
        if (stride < elementSize)
            reader.fail("byteStride " + std::to_string(stride) + " is below the element size " +
                        std::to_string(elementSize));
        base = reader.span(acc.bufferView, acc.byteOffset, acc.count, elementSize, stride);
    } else if (acc.count > kMaxZeroElements) {
        reader.fail("count " + std::to_string(acc.count) + " without a bufferView is more than " +
                    std::to_string(kMaxZeroElements) + " zero elements");
    }
    data.values.assign(acc.count * components, 0.0);
    if (base) {
        for (std::size_t i = 0; i < acc.count; ++i)
            for (std::size_t c = 0; c < components; ++c)
                data.values[i * components + c] = decode(base + i * stride + c * std::size_t(size),
                                                         acc.componentType, acc.normalized);
    }

    if (acc.sparse.isSparse) {
        const auto count = std::size_t(std::max(acc.sparse.count, 0));
        const int indexType = acc.sparse.indices.componentType;
        const int indexSize = componentSize(indexType);
        if (indexSize == 0 || indexType == TINYGLTF_COMPONENT_TYPE_FLOAT)
            reader.fail("sparse indices of componentType " + std::to_string(indexType));
        const unsigned char* indices =
            reader.span(acc.sparse.indices.bufferView, std::size_t(acc.sparse.indices.byteOffset),
                        count, std::size_t(indexSize), std::size_t(indexSize));
        const unsigned char* values =
            reader.span(acc.sparse.values.bufferView, std::size_t(acc.sparse.values.byteOffset),
                        count, elementSize, elementSize);
        for (std::size_t k = 0; k < count; ++k) {
            const auto target =
                std::size_t(decode(indices + k * std::size_t(indexSize), indexType, false));
            if (target >= acc.count)
                reader.fail("sparse index " + std::to_string(target) + " out of range");
            for (std::size_t c = 0; c < components; ++c)
                data.values[target * components + c] =
                    decode(values + k * elementSize + c * std::size_t(size), acc.componentType,
                           acc.normalized);
        }
    }
    return data;
}

std::vector<std::uint32_t> readIndices(const tinygltf::Model& model, int index,
                                       const std::string& file) {
    const int type = index >= 0 && std::size_t(index) < model.accessors.size()
                         ? model.accessors[std::size_t(index)].componentType
                         : TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        throw SceneError(file + ": accessors[" + std::to_string(index) +
                         "] (indices): componentType " + std::to_string(type) +
                         " is not an unsigned integer");
    const AccessorData data = readAccessor(model, index, {TINYGLTF_TYPE_SCALAR}, file, "indices");
    std::vector<std::uint32_t> indices(data.count);
    for (std::size_t i = 0; i < data.count; ++i) indices[i] = std::uint32_t(data.values[i]);
    return indices;
}

} // namespace weave::scene::detail
