// The demo's camera control for perspective scenes: the scene's own camera turned about its
// target (azimuth about the camera's up, elevation towards it) and moved along the view
// direction (zoom). The animation swings the azimuth back and forth, so that edges sweep
// across the pixel grid at every angle the scene has.
#pragma once

#include "weave/scene/scene.hpp"

namespace weave::demo {

class OrbitCamera {
public:
    explicit OrbitCamera(const scene::Camera& home);

    // Mouse drag in pixels of a window `height` pixels tall: a full height turns 180 degrees.
    void drag(double dx, double dy, double height);
    // Wheel steps: each one moves 10% closer (positive) or farther.
    void zoom(double steps);
    // The animation: advances its clock by dt seconds (azimuth +-20 degrees, 12 s period).
    void advance(double dt);
    void reset();

    scene::Camera camera() const;

private:
    scene::Camera home_;
    double distance_ = 1;  // eye to target, world units
    double azimuth_ = 0;   // radians, about up, relative to home
    double elevation_ = 0; // radians, relative to home, kept within +-80 degrees of level
    double clock_ = 0;     // seconds of animation
    double homeElevation_ = 0;
};

} // namespace weave::demo
