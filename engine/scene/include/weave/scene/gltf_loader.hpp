// glTF 2.0 (.gltf with external or embedded buffers, .glb) through Debian's tinygltf, whose
// image decoding is stb_image (PNG, JPEG, BMP, GIF...; 16-bit PNGs are reduced to 8 bits here).
// Only images used as a base colour texture are decoded (and must then decode).
//
// What is read: the default scene (else scene 0, else every root node) with node hierarchies
// (matrix or TRS); every primitive of mode TRIANGLES, TRIANGLE_STRIP or TRIANGLE_FAN, indexed or
// not (strips and fans become lists); POSITION, NORMAL, the base colour's TEXCOORD_n and
// COLOR_0 in any component type the spec (or KHR_mesh_quantization) allows, normalised
// integers included, any byte stride, sparse accessors; baseColorFactor, baseColorTexture with
// its sampler, alphaMode and alphaCutoff, doubleSided. Each primitive becomes one Mesh (shared by
// every node that instances it), each (node, primitive) one Object. The node hierarchy, skins
// (JOINTS_0/WEIGHTS_0, any number of skins) and animations (TRS channels; LINEAR, STEP,
// CUBICSPLINE) become one Scene::rigs entry (animation.hpp) that the file's objects refer to;
// skinned objects are always posed by their skin (the rest pose when nothing plays).
//
// What is not, each named once in Scene::warnings: points and lines, morph targets (and their
// weight channels), joint influences past the first four (JOINTS_1...), cameras, lights, the
// other texture slots (normal, occlusion, emissive, metallic-roughness), extensions, blend
// (rendered as mask at 0.5).
//
// Malformed or inconsistent files (bad JSON, missing buffers or base colour images, accessors
// out of their buffers, indices out of range, node cycles, no triangles at all, a required
// Draco/meshopt compression, bad skins or animation samplers: see gltf_animation.hpp) throw
// SceneError naming the file.
#pragma once

#include <filesystem>
#include <string>

#include <glm/glm.hpp>

#include "weave/scene/scene.hpp"

namespace weave::scene {

// Appends the file's meshes, materials, textures and objects to `scene` (indices offset) with
// `transform` applied on top of the node hierarchy. Warnings are appended as "<file>: ...".
// Returns the number of objects added.
std::size_t appendGltf(Scene& scene, const std::filesystem::path& file,
                       const glm::dmat4& transform = glm::dmat4(1.0));

// A scene of one glTF file, with a perspective camera fitted to its bounds for the aspect ratio
// width/height (fitCamera) and a mid-grey background. A file with animations plays animation 0
// over the shutter [0, kGltfDefaultShutter) seconds.
inline constexpr double kGltfDefaultShutter = 1.0 / 24.0; // a 360-degree shutter at 24 fps
Scene loadGltfScene(const std::filesystem::path& file, int width, int height);

} // namespace weave::scene
