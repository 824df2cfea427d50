// The reference image `weave compare` scores every render against (DESIGN.md section 6):
// the same scene and filter, rendered with uncorrelated stratified samples (the `random`
// scheme through the mask backend) at a high count, as the mean of `passes` independent
// renders of `passSpp` samples per pixel (one render of 256 spp would need a lattice of
// 32 W x 32 H candidates; 64 spp passes need 16 W x 16 H).
//
// Its own error: the passes are split into two halves (even and odd passes), A and B, each
// the mean of passes / 2 independent renders. With independent errors of equal variance,
// E|A - B|^2 = 2 s^2 while the full mean (A + B) / 2 has E|err|^2 = s^2 / 2, so
//     rmseEstimate = rmse(A, B) / 2
// estimates the full reference's RMSE against the converged image (and lowpassRmseEstimate
// the same for the low-pass RMSE). What it cannot see is bias common to every pass: sample
// positions lie on the mask lattice (1/K pixel, K = 16 at 64 spp per pass).
//
// Cache. A reference is stored as one file named after its key, a hash (FNV-1a, 64 bits) of
// every input that changes its pixels: the scene (a built-in name, or the bytes of the scene
// file), width, height, filter, spp, passes, the seeds, the weave version and the embedded
// SPIR-V of every shader. The file holds a text header (format, key, size, filter, spp,
// passes, seeds, method, pattern, the error estimates, an FNV-1a checksum of the pixel bytes) and
// the RGBA32F pixels. It is read only when the header's key, size and checksum all match; otherwise
// the reason is reported and the reference rendered again. It is written to a temporary name and
// renamed, so an interrupted run leaves no half file under the real name.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "weave/io/image.hpp"
#include "weave/resolve/filter.hpp"
#include "weave/vk/context.hpp"

namespace weave::compare {

struct ReferenceOptions {
    int spp = 256;    // total samples per pixel: passes = spp / passSpp, even, >= 2
    int passSpp = 64; // per render
    // Seeds firstSeed, firstSeed + 1, ...: far from the sweep's random seeds 1..N, so that
    // the reference never shares a pattern with an image it judges.
    std::uint32_t firstSeed = 1000001;
    std::filesystem::path cacheDir; // empty: no cache
    // The exact references of exact_reference.hpp: points per pixel axis of each of the two
    // wheel lattices (in [1, 64]), and the ray integral's steps per voxel (in [1, 1024]).
    int wheelPointsPerAxis = 16;
    double volumeStepsPerVoxel = 16;
    // false: a reference without a valid cache file is not rendered but ReferenceNotCached
    // (a job that scores renders against references another job made: sweep_scope.hpp).
    bool renderMissing = true;
};

// A reference asked for with renderMissing false that the cache does not hold: names the
// file and why it was not accepted.
class ReferenceNotCached : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct Reference {
    io::Image image;
    // How it was made: "random" (the passes above), "wheel-exact" or "volume-rays"
    // (exact_reference.hpp).
    std::string method = "random";
    // The table it is the reference of ("" for all the rows of its filter; volumes: the xys
    // table whose rays it integrates).
    std::string pattern;
    std::string filter;
    int spp = 0;
    int passes = 0;
    int passSpp = 0;
    std::vector<std::uint32_t> seeds;
    double rmseEstimate = 0;         // rmse(A, B) / 2, see above
    double lowpassRmseEstimate = 0;  // lowpassRmse(A, B) / 2
    std::string key;                 // 16 hex digits
    std::filesystem::path cacheFile; // empty without a cache
    bool fromCache = false;
    double renderMs = 0;                // wall time spent rendering it (0 from the cache)
    std::size_t validationMessages = 0; // over its renders, with validation on
};

// Checks spp and passSpp (passes even and >= 2, passSpp within the random scheme's range)
// and the exact references' numbers; std::invalid_argument naming the field otherwise.
void validate(const ReferenceOptions& options);

// The cache key of a reference (16 hex digits). Reads a scene file to hash its bytes; a
// built-in name is hashed as it is.
std::string referenceKey(const std::string& scene, int width, int height,
                         const resolve::Filter& filter, const ReferenceOptions& options);

// Messages for the user ("reference cache ... is invalid: ...; rendering it again").
using ReferenceLog = std::function<void(const std::string&)>;

// Loads the reference from options.cacheDir when a valid cache file exists, else renders
// it (one renderScene per pass, with `context`) and stores it there. Throws what
// renderScene throws; a cache folder that cannot be written is reported through `log` and
// the reference used uncached.
// `shared`: render on that context (a sweep's one context per process) instead of making one
// from `context`; the reference's validationMessages are then those logged meanwhile.
Reference makeReference(const std::string& scene, int width, int height,
                        const resolve::Filter& filter, const ReferenceOptions& options,
                        const vulkan::ContextOptions& context, const ReferenceLog& log = {},
                        const vulkan::Context* shared = nullptr);

// The reference of a scene whose samples also carry a lens or a light point (compare's lens
// and lit scenes, sweep.hpp), which the random scheme cannot sample: the mean of
// options.spp / options.passSpp passes through multipass, each with its own 1x1 table of
// options.passSpp jittered samples (sp::Method::Jitter, seed firstSeed + pass, on a 1/4096
// sub-pixel lattice): in every pixel the positions are stratified on an a x b grid and the
// lens or light points stratified too and decorrelated from them. Every pixel shares one
// pass's pattern, so a single pass's error is structured, but the passes are independent and
// unbiased, so their mean converges to the integral over pixel area and lens (or light), and
// the two halves estimate its error as above. Cached and checked as makeReference, with
// method "jittered-tables". Throws CompareError for a scene with neither a lens aperture nor
// an area light (or with both), and what rendering throws.
Reference makeTableReference(const std::string& scene, int width, int height,
                             const resolve::Filter& filter, const ReferenceOptions& options,
                             const vulkan::ContextOptions& context, const ReferenceLog& log = {},
                             const vulkan::Context* shared = nullptr);

// The cache file format on its own (for tests): write, and read back with every check;
// readReferenceCache returns nullopt and sets `whyInvalid` when the file is missing,
// truncated, of another key or size, or its checksum does not match.
void writeReferenceCache(const Reference& reference, const std::filesystem::path& file);
std::optional<Reference> readReferenceCache(const std::filesystem::path& file,
                                            const std::string& key, int width, int height,
                                            std::string& whyInvalid);

} // namespace weave::compare
