#include "weave/scene/volume_scenes.hpp"

#include "weave/volume/marschner_lobb.hpp"
#include "weave/volume/raw_volume.hpp"

namespace weave::scene {

namespace {

constexpr int kMarschnerLobbResolution = 41;

Camera volumeCamera(glm::dvec3 eye) {
    Camera camera;
    camera.type = CameraType::perspective;
    camera.eye = eye;
    camera.target = glm::dvec3(0.0);
    camera.up = glm::dvec3(0.0, 0.0, 1.0);
    camera.fovYDegrees = 40.0;
    camera.nearPlane = 0.5;
    camera.farPlane = 20.0;
    return camera;
}

volume::TransferPoint point(double value, glm::dvec3 color, double opacity) {
    return {value, color, opacity};
}

} // namespace

Scene marschnerLobbScene() {
    Scene scene;
    scene.camera = volumeCamera({1.5, -3.9, 1.5});
    volume::Volume v;
    v.source = "marschner-lobb";
    v.grid = volume::sampleMarschnerLobb(kMarschnerLobbResolution);
    v.transfer.unitLength = 0.1;
    v.transfer.points = {point(0.0, {0.0, 0.0, 0.0}, 0.0), point(0.42, {0.2, 0.3, 0.8}, 0.0),
                         point(0.5, {1.0, 0.6, 0.2}, 0.7), point(0.58, {0.2, 0.3, 0.8}, 0.0),
                         point(1.0, {0.0, 0.0, 0.0}, 0.0)};
    scene.volume = std::move(v);
    return scene;
}

Scene walnutScene() {
    const std::filesystem::path file =
        volume::sharedDataDir() / "volume/walnut/walnut_128x96x114_uint16.raw";
    Scene scene;
    scene.camera = volumeCamera({2.2, -3.3, 1.6});
    volume::Volume v;
    try {
        v.grid = volume::loadRawVolume(file, {128, 96, 114}, volume::VoxelType::Uint16);
    } catch (const volume::VolumeError& e) {
        throw SceneError(std::string("walnut: ") + e.what() +
                         " (the shared data folder; set WEAVE_SHARED_DATA_DIR)");
    }
    v.source = file.string();
    const glm::dvec3 half = glm::dvec3(128, 96, 114) / 64.0 * 0.5;
    v.boxMin = -half;
    v.boxMax = half;
    v.transfer.unitLength = 0.05;
    v.transfer.points = {point(0.0, {0.0, 0.0, 0.0}, 0.0), point(0.3, {0.5, 0.3, 0.15}, 0.0),
                         point(0.45, {0.8, 0.55, 0.3}, 0.35), point(0.7, {1.0, 0.9, 0.75}, 0.9),
                         point(1.0, {1.0, 1.0, 1.0}, 1.0)};
    scene.volume = std::move(v);
    return scene;
}

} // namespace weave::scene
