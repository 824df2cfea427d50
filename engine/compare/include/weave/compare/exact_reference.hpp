// The references of `weave compare` that need no sampling of the engine's own (issues 4 and
// 5): moving wheels, whose time integral is exact (scene/wheel.hpp), and volumes, whose ray
// integral the CPU computes in double precision (volume/reference.hpp). Both are cached and
// validated exactly as the random reference (reference.hpp: same file format, key, checks).
//
// Wheel (scene::Scene::wheels, pixel camera, nothing but non-overlapping wheels over the
// background). A point's value over the shutter is exact: background + coverage (colour -
// background), coverage = wheelCoverage over [open, close]. A pixel is the filter-weighted
// integral of that over its support, by the resolve's rules (cpu_resolve.hpp: weights of
// on-screen points only, sum(w v) / S, positive weights only when S < P / 4, clamped >= 0).
// The spatial integral is taken over stratified points: per pixel axis n strata, each point
// jittered in its stratum, the x and y jitters drawn per lattice column and row (a tensor
// lattice, so that any separable filter is two 1D passes). Two independent lattices A and B
// (seeds firstSeed, firstSeed + 1) give the image (A + B) / 2 and its error estimate
// rmse(A, B) / 2, as reference.hpp explains; spp = 2 n^2, passes = 2.
//
// Volume. A volume is sliced at one sample per pixel (xys tables), so the image of a table is
// a point sample of the ray integral at the table's positions, not an area integral. The
// reference of a table is what that table gives with the depth integral done exactly: the
// ray integral at every texel of every grid (the positions the slicing pass casts), resolved
// by the CPU resolve with the same filter and gather table. Its error is then only the
// slicing's (depth aliasing, quantisation), which is what the paper's Figure 5 compares; a
// pixel-centre reference would also charge accum-1x1-1-xys, whose sample sits at (0, 0.5) in
// its pixel, for a half-pixel shift. So volume references are per (filter, table). The ray
// integral is the midpoint rule with steps of the smallest voxel side / stepsPerVoxel; its
// error estimate is Richardson's, (I(s/2) - I(s)) / 3 for a second-order rule, as RMSE.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include <glm/glm.hpp>

#include "weave/compare/reference.hpp"
#include "weave/io/image.hpp"
#include "weave/resolve/filter.hpp"
#include "weave/samplepatterns/table.hpp"
#include "weave/scene/scene.hpp"

namespace weave::compare {

// "" when the scene has an exact wheel reference, else why not (one line).
std::string exactWheelProblem(const scene::Scene& scene);

// The filter-weighted integral over each pixel's support of `radiance` (pixels, x right, y
// down; RGB), by the stratified tensor lattice above with n points per pixel axis and `seed`.
// Alpha is 1. Preconditions: width, height, n >= 1.
io::Image filteredIntegral(const std::function<glm::dvec3(double x, double y)>& radiance, int width,
                           int height, const resolve::Filter& filter, int n, std::uint32_t seed);

// The wheel scene's value at a point, integrated over the shutter (exactWheelProblem == "").
glm::dvec3 wheelSceneRadiance(const scene::Scene& scene, glm::dvec2 point);

// The wheel reference of `scene` (a built-in name or file, loaded at width x height), with
// options.wheelPointsPerAxis, firstSeed and cacheDir. CompareError when exactWheelProblem is
// not "".
Reference makeWheelReference(const std::string& scene, int width, int height,
                             const resolve::Filter& filter, const ReferenceOptions& options,
                             const ReferenceLog& log = {});

// The volume reference of `scene` for the xys table `table` (its name is Reference::pattern),
// with options.volumeStepsPerVoxel and cacheDir; the key hashes the table's name and
// samples.
// CompareError when the scene has no volume.
Reference makeVolumeReference(const std::string& scene, int width, int height,
                              const resolve::Filter& filter, const sp::InterleavedTable& table,
                              const ReferenceOptions& options, const ReferenceLog& log = {});

} // namespace weave::compare
