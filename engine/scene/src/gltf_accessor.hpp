// Reading glTF accessors into plain arrays, with every offset checked against its buffer
// (private to weave_scene).
#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

namespace weave::scene::detail {

// Accessor `index` as count x components doubles, row by row. Integer components are converted
// as the spec says: normalised ones to [0,1] (unsigned) or [-1,1] (signed), others as is.
// `types` lists the accepted accessor types (TINYGLTF_TYPE_VEC3...). Sparse accessors are
// applied. Throws SceneError "<file>: accessors[i] (<what>): ..." when the accessor is absent,
// of another type, or reaches outside its buffer view or buffer.
struct AccessorData {
    std::size_t count = 0;
    int components = 0;
    std::vector<double> values;

    double at(std::size_t element, int component) const {
        return values[element * std::size_t(components) + std::size_t(component)];
    }
};
AccessorData readAccessor(const tinygltf::Model& model, int index, std::initializer_list<int> types,
                          const std::string& file, const std::string& what);

// An index accessor (SCALAR, unsigned byte/short/int).
std::vector<std::uint32_t> readIndices(const tinygltf::Model& model, int index,
                                       const std::string& file);

} // namespace weave::scene::detail
