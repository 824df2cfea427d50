// The sweep's vocabulary: schemes and scene kinds, the shipped table of each scheme, the
// defaults of each kind, and the names of the images (sweep.hpp).
#include <algorithm>
#include <cctype>

#include "weave/compare/sweep.hpp"
#include "weave/samplepatterns/table_io.hpp"
#include "weave/scene/builtin_scenes.hpp"
#include "weave/scene/scene_loader.hpp"

namespace weave::compare {

namespace {

using render::BackendKind;

bool isShipped(const std::string& name) {
    const std::vector<std::string> shipped = sp::shippedTableNames();
    return std::find(shipped.begin(), shipped.end(), name) != shipped.end();
}

// Characters outside [A-Za-z0-9._-] become '-', so that any scene file name makes a plain
// file name.
std::string fileSafe(std::string name) {
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-')
            c = '-';
    return name;
}

} // namespace

std::string toString(Scheme scheme) {
    switch (scheme) {
    case Scheme::Accum:
        return "accum";
    case Scheme::Interleaved:
        return "interleaved";
    case Scheme::Random:
        return "random";
    }
    return "?";
}

Scheme parseScheme(const std::string& name) {
    if (name == "accum") return Scheme::Accum;
    if (name == "interleaved") return Scheme::Interleaved;
    if (name == "random") return Scheme::Random;
    throw CompareError("unknown scheme '" + name + "' (expected accum, interleaved, random)");
}

std::string toString(SceneKind kind) {
    switch (kind) {
    case SceneKind::Flat:
        return "flat";
    case SceneKind::Moving:
        return "moving";
    case SceneKind::Volume:
        return "volume";
    case SceneKind::Lens:
        return "lens";
    case SceneKind::Lit:
        return "lit";
    }
    return "?";
}

SceneKind sceneKindOf(const scene::SceneFeatures& features) {
    if (features.hasVolume) return SceneKind::Volume;
    if (features.hasMotion) return SceneKind::Moving;
    if (features.hasAperture) return SceneKind::Lens;
    if (features.hasAreaLight) return SceneKind::Lit;
    return SceneKind::Flat;
}

SceneKind loadSceneKind(const std::string& scene, int width, int height) {
    return sceneKindOf(scene::loadScene(scene, width, height).features());
}

std::string tableForScheme(Scheme scheme, int spp, SceneKind kind) {
    const std::string s = std::to_string(spp);
    const std::string name = toString(scheme);
    if (kind == SceneKind::Volume && spp != 1)
        throw CompareError("--spp: " + s +
                           " for a volume scene; volumes are sliced at 1 sample "
                           "per pixel (xys tables), so --spp must be 1");
    if (scheme == Scheme::Random) return "random";
    if (kind == SceneKind::Volume) {
        return scheme == Scheme::Accum ? "accum-1x1-1-xys" : "il-4x4-1-xys";
    }
    if (kind == SceneKind::Moving || kind == SceneKind::Lens || kind == SceneKind::Lit) {
        const char* dims = kind == SceneKind::Moving ? "xyt"
                           : kind == SceneKind::Lens ? "xy-lens"
                                                     : "xyl";
        const char* what = kind == SceneKind::Moving ? "a time dimension on this moving scene"
                           : kind == SceneKind::Lens
                               ? "a lens dimension on this scene with an aperture"
                               : "a light dimension on this scene with an area light";
        const std::string suffix = s + "-" + dims;
        std::vector<std::string> candidates;
        if (scheme == Scheme::Accum)
            candidates = {"accum-1x1-" + suffix};
        else if (kind == SceneKind::Moving && spp == 16)
            candidates = {"il-2x2-16-xyt"};
        else
            candidates = {"il-4x4-" + suffix, "il-2x2-" + suffix};
        for (const std::string& table : candidates)
            if (isShipped(table)) return table;
        const std::string family = scheme == Scheme::Accum ? "accum-" : "il-";
        std::string shipped;
        for (const std::string& table : sp::shippedTableNames())
            if (table.starts_with(family) && table.ends_with(std::string("-") + dims))
                shipped += (shipped.empty() ? "" : ", ") + table;
        throw CompareError("--spp: scheme " + name + " has no table with " + what + " for " + s +
                           " spp (" + candidates.front() + " is not shipped; " + name + " has " +
                           shipped + ")");
    }
    if (scheme == Scheme::Interleaved) {
        try {
            return render::defaultTableFor(spp);
        } catch (const render::RenderError&) {
            throw CompareError("scheme interleaved has no shipped table for " + s +
                               " spp (il-4x4-" + s + " or il-2x2-" + s + ")");
        }
    }
    const std::string table = "accum-1x1-" + s;
    if (!isShipped(table))
        throw CompareError("scheme accum has no shipped table for " + s + " spp (" + table + ")");
    return table;
}

std::vector<int> defaultSpp(SceneKind kind) {
    switch (kind) {
    case SceneKind::Moving:
        return {16};
    case SceneKind::Volume:
        return {1};
    case SceneKind::Lens:
    case SceneKind::Lit:
        return {4, 16};
    case SceneKind::Flat:
        break;
    }
    return {1, 4, 16};
}

std::vector<render::BackendKind> defaultBackends(SceneKind kind) {
    switch (kind) {
    case SceneKind::Moving:
    case SceneKind::Lens:
    case SceneKind::Lit:
        return {BackendKind::Grids, BackendKind::Multipass};
    case SceneKind::Volume:
        return {BackendKind::Grids};
    case SceneKind::Flat:
        break;
    }
    return {BackendKind::Mask};
}

std::vector<int> defaultPlanes() {
    return {20, 40, 128};
}

std::vector<render::FramebufferFormat> defaultFramebuffers() {
    return {render::FramebufferFormat::Rgba8, render::FramebufferFormat::Rgba16f};
}

std::string sceneLabel(const std::string& scene) {
    if (scene::isBuiltinScene(scene)) return scene;
    return std::filesystem::path(scene).stem().string();
}

std::string imageName(const std::string& scene, const std::string& pattern,
                      const std::string& backend, const std::string& filter, int spp, int planes,
                      const std::string& framebuffer) {
    std::string name = sceneLabel(scene) + "_" + pattern + "_" + backend + "_" + filter + "_" +
                       std::to_string(spp);
    if (planes > 0) name += "_" + std::to_string(planes) + "p_" + framebuffer;
    return fileSafe(name) + ".exr";
}

std::string referenceImageName(const std::string& scene, const std::string& filter,
                               const std::string& pattern) {
    return fileSafe(sceneLabel(scene) + "_reference_" + filter +
                    (pattern.empty() ? "" : "_" + pattern)) +
           ".exr";
}

} // namespace weave::compare
