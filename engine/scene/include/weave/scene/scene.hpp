// The CPU scene: what the backends upload and render (DESIGN.md section 5).
//
// Conventions used throughout weave::scene:
//  - world space is right-handed; positions are double so that a camera 1e6 units from the
//    origin still resolves millimetres (render-ready float geometry is camera-relative, see
//    render_geometry.hpp);
//  - colours are linear RGB (RGBA where alpha matters), not premultiplied, >= 0, may exceed 1;
//  - the `pixel` camera makes world units framebuffer pixels: x right, y down, origin at the
//    framebuffer's upper-left corner, z orders depth with smaller nearer;
//  - indices are uint32 triangle lists, three per triangle, counter-clockwise = front as in
//    glTF; back faces are culled where the material is single-sided (Material::doubleSided).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "weave/scene/animation.hpp"
#include "weave/scene/light.hpp"
#include "weave/scene/texture.hpp"
#include "weave/volume/volume.hpp"

namespace weave::scene {

// Thrown for every bad input (files, fields, sizes) with a one-line message that names the
// file (or built-in scene) and the field, e.g. "scene.json: objects[2].material.color:
// expected 3 numbers". Never used for programming errors.
class SceneError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

enum class CameraType { pixel, perspective };

struct Camera {
    CameraType type = CameraType::pixel;

    // pixel: maps world [0,W] x [0,H] onto the framebuffer exactly; depth is
    // (z - depthNear) / (depthFar - depthNear). When autoDepthRange is true the range is the
    // scene's z extent widened by one unit each side (buildRenderGeometry fills it in).
    bool autoDepthRange = true;
    double depthNear = -1.0;
    double depthFar = 1.0;

    // perspective: a pinhole (or thin lens) at eye looking at target; up need not be
    // orthogonal to the view direction, only not parallel to it.
    glm::dvec3 eye{0.0, 0.0, 5.0};
    glm::dvec3 target{0.0, 0.0, 0.0};
    glm::dvec3 up{0.0, 1.0, 0.0};
    double fovYDegrees = 45.0; // vertical field of view, in (0, 180)
    double nearPlane = 0.1;    // > 0, world units along the view direction
    double farPlane = 1000.0;  // > nearPlane
    // Thin lens: aperture is the lens diameter in world units (0 = pinhole); focusDistance is
    // the distance along the view direction of the plane in perfect focus (> 0).
    double aperture = 0.0;
    double focusDistance = 5.0;
};

enum class MaterialKind {
    flat,        // colour = Material::color (vertex colours ignored)
    vertexColor, // colour = interpolated vertex colour * Material::color
    checker,     // two colours on the uv lattice, see CheckerParams
    zoneplate,   // screen-space zone plate, see ZonePlateParams
    texture,     // glTF base colour: factor * texel * vertex colour, see TextureParams
};
const char* toString(MaterialKind kind);

// Squares of side `scale` in uv units: colour = colors[(floor(u/scale) + floor(v/scale)) mod 2].
// Meshes made by weave (quad, plane, JSON meshes without uvs) take uv = object-space (x, y)
// (plane: (x, z)), so with those the scale is in object units.
struct CheckerParams {
    glm::vec3 colors[2] = {glm::vec3(0.0f), glm::vec3(1.0f)};
    double scale = 1.0;
};

// Evaluated at the sample's framebuffer position p (pixels, origin upper-left, y down), not on
// the surface: I = (1 + cos(pi |p - center|^2 / radius)) / 2, colour = mix(dark, bright, I).
// The local frequency is r / radius cycles per pixel, so Nyquist (0.5) is crossed at
// r = radius / 2. With the pixel camera object space is framebuffer space, so this is also the
// surface's own pattern.
struct ZonePlateParams {
    glm::dvec2 center{0.0, 0.0};
    double radius = 256.0; // "R", pixels, > 0
    glm::vec3 dark{0.0f};
    glm::vec3 bright{1.0f};
};

enum class AlphaMode {
    opaque,
    mask,  // covered where alpha >= alphaCutoff
    blend, // weave has no blending: rendered as mask at alphaCutoff 0.5 (a load warning says so)
};

// colour = baseColorFactor * texel(baseColorTexture, uv) * vertex colour, alpha likewise.
// baseColorTexture -1 means a white texel (factor only). The texture's sRGB flag says whether
// the GPU image is an _SRGB format. The sampler is per material because glTF pairs one image
// with several samplers.
struct TextureParams {
    int baseColorTexture = -1; // index into Scene::textures or -1
    glm::vec4 baseColorFactor{1.0f};
    AlphaMode alphaMode = AlphaMode::opaque;
    float alphaCutoff = 0.5f; // used by mask and blend
    Sampler sampler;
};

struct Material {
    std::string name;
    MaterialKind kind = MaterialKind::flat;
    glm::vec3 color{0.8f}; // flat, vertexColor
    CheckerParams checker;
    ZonePlateParams zoneplate;
    TextureParams texture;
    bool doubleSided = true; // glTF's doubleSided: false culls back faces (shadow maps keep both)
};

// Object-space geometry, one material. Optional attributes are empty or have one entry per
// position.
struct Mesh {
    std::string name;
    std::vector<glm::dvec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec2> uvs;    // glTF TEXCOORD of the base colour texture
    std::vector<glm::vec4> colors; // linear RGBA
    // Skinning (glTF JOINTS_0 / WEIGHTS_0), both empty or one per position: joint indices
    // into the object's Skin::joints and their weights (animation.hpp).
    std::vector<glm::uvec4> joints;
    std::vector<glm::vec4> weights;
    std::vector<std::uint32_t> indices;
    int material = 0; // index into Scene::materials

    std::size_t triangleCount() const { return indices.size() / 3; }
};

// Rigid motion of an object over scene time (DESIGN.md section 5), applied in world space
// after Object::transform (which places the object at time 0): at time tau the object is
// rotated by 2 pi turnsPerTime tau radians about `axis` through `center` (right-handed), then
// translated by velocity tau. It is evaluated as a transform at each sample's own time
// (motion.hpp), never by lerping end positions, so ten turns in a shutter blur as ten turns.
struct ObjectMotion {
    glm::dvec3 center{0.0};
    glm::dvec3 axis{0.0, 0.0, 1.0}; // non-zero; normalised where used
    double turnsPerTime = 0.0;      // full turns per unit of scene time
    glm::dvec3 velocity{0.0};       // world units per unit of scene time

    bool moves() const { return turnsPerTime != 0.0 || velocity != glm::dvec3(0.0); }
};

// The interval of scene time a frame integrates over; a sample's table time t in [0, 1) is
// scene time open + t (close - open). close == open: a static image at that moment.
struct Shutter {
    double open = 0.0;
    double close = 1.0; // >= open
};

// The analytic description of a `wheel` object (wheel.hpp), kept so that exact references can
// be computed: n spokes, annular sectors of angular width duty 2 pi / n between radiusIn and
// radiusOut around center (pixel camera, z = 0), spoke j starting at angle 2 pi j / n at time
// 0 (angles measured from +x towards +y, i.e. clockwise on screen), turning turnsPerTime
// full turns per unit of scene time.
struct WheelShape {
    glm::dvec2 center{0.0};
    double radiusIn = 0.0;  // >= 0
    double radiusOut = 1.0; // > radiusIn
    int spokes = 1;         // >= 1
    double duty = 0.5;      // (0, 1]
    double turnsPerTime = 0.0;
    glm::vec3 color{1.0f};
};

struct Object {
    std::string name;
    int mesh = 0;              // index into Scene::meshes
    glm::dmat4 transform{1.0}; // object -> world (at scene time 0 when the object moves)
    ObjectMotion motion;
    // glTF objects: the rig (Scene::rigs) and node they come from, and the skin that poses
    // their vertices (-1: none); animation.hpp evaluates them at any scene time.
    int rig = -1;
    int node = -1;
    int skin = -1;
};

struct Bounds {
    glm::dvec3 min{1e300};
    glm::dvec3 max{-1e300};
    bool empty() const { return min.x > max.x; }
    void add(const glm::dvec3& p);
    glm::dvec3 center() const { return (min + max) * 0.5; }
    glm::dvec3 extent() const { return empty() ? glm::dvec3(0.0) : max - min; }
};

// What the frame plan needs to know about a scene (DESIGN.md section 4). Computed over the
// materials that objects actually use.
struct SceneFeatures {
    // false when drawing in submission order without a depth test gives the same image as a
    // LESS_OR_EQUAL depth test: all geometry in one plane, or (pixel camera) planar objects
    // whose screen rectangles overlap only at equal z.
    bool needsDepth = false;
    bool perspective = false;
    bool hasTextures = false; // a texture material with a base colour image is drawn
    bool usesFlat = false;
    bool usesVertexColor = false;
    bool usesChecker = false;
    bool usesZonePlate = false;
    bool usesTexture = false;   // texture material (glTF), with or without an image
    bool usesAlphaMask = false; // mask or blend (rendered as mask)
    bool hasVertexColours = false;
    bool hasMotion = false;        // an object moves and the shutter is open (close > open)
    std::size_t movingObjects = 0; // objects that move, counted only with hasMotion
    // Of those, the skinned glTF objects whose joints move: posed per vertex (one copy of
    // their vertices per grid), not by a per-layer transform; and their vertex count.
    std::size_t posedObjects = 0;
    std::size_t posedVertices = 0;
    bool hasAperture = false;        // perspective camera with aperture > 0
    bool hasVolume = false;          // Scene::volume is set: the volume pass (and only then)
    glm::ivec3 volumeDims{0};        // its grid, with hasVolume
    bool hasAreaLight = false;       // Scene::areaLight is set: shadow maps (and only then)
    std::uint32_t shadowMapSize = 0; // its shadow map side, with hasAreaLight
    std::size_t objectCount = 0;
    std::size_t triangleCount = 0;
    std::size_t vertexCount = 0; // after pre-transforming, as in RenderGeometry
};

struct Scene {
    std::string name; // built-in name or file path, used in messages
    Camera camera;
    glm::vec3 background{0.0f}; // linear RGB
    std::vector<Material> materials;
    std::vector<Texture> textures;
    std::vector<Mesh> meshes;
    std::vector<Object> objects;
    Shutter shutter;
    std::vector<WheelShape> wheels; // one per wheel object, for exact references
    std::vector<Rig> rigs;          // one per glTF file, its nodes, skins and animations
    // A volume (scene JSON object "volume", built-ins marschner-lobb and walnut), rendered by
    // texture-based slicing over the background; a scene holds at most one, with no meshes.
    std::optional<volume::Volume> volume;
    // An area light (light.hpp; scene JSON object "area_light", built-in soft-shadows): every
    // material is lit by it and shadowed through per-sample shadow maps. At most one.
    std::optional<AreaLight> areaLight;
    std::vector<std::string> warnings; // one line each, things loaded approximately or ignored

    Bounds bounds() const; // world space, over all objects
    // bounds() and the volume's box: what a fitted camera (fitCamera, fitted near and far)
    // must show.
    Bounds framingBounds() const;
    SceneFeatures features() const;
};

// Checks every cross reference, attribute size, index range and number (finite, and world
// coordinates within kMaxCoordinate); throws SceneError prefixed with scene.name.
void validateScene(const Scene& scene);
inline constexpr double kMaxCoordinate = 1e12;

// Appends `mesh` and an object drawing it with `transform`; returns the object index.
int addObject(Scene& scene, Mesh mesh, const glm::dmat4& transform = glm::dmat4(1.0),
              std::string name = {});
// Appends a material and returns its index.
int addMaterial(Scene& scene, Material material);

} // namespace weave::scene
