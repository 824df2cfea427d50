#include "weave/compare/exact_reference.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>
#include <thread>
#include <vector>

#include "hash.hpp"
#include "weave/compare/metrics.hpp"
#include "weave/compare/sweep.hpp"
#include "weave/render/backends/volume_pass.hpp"
#include "weave/resolve/cpu_resolve.hpp"
#include "weave/resolve/gather_table.hpp"
#include "weave/scene/builtin_scenes.hpp"
#include "weave/scene/scene_loader.hpp"
#include "weave/scene/wheel.hpp"
#include "weave/volume/reference.hpp"

namespace weave::compare {

namespace {

// A uniform number in [0, 1) from (seed, axis, index): splitmix64's finaliser, so that the
// lattice of a seed is the same on every machine.
double uniform(std::uint32_t seed, std::uint64_t axis, std::uint64_t index) {
    std::uint64_t z = (std::uint64_t(seed) << 32) ^ (axis << 62) ^ index;
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return double(z >> 11) * 0x1.0p-53;
}

// One axis of the lattice: the coordinates of its n points per pixel, and per output pixel
// the (point, weight) pairs of its support with their sums (S, and the positive and negative
// parts of P, for the resolve's rules).
struct Axis {
    std::vector<double> coordinate; // n * pixels
    struct Tap {
        int point;
        double weight;
    };
    std::vector<std::vector<Tap>> taps; // per output pixel
    std::vector<double> sum, positive, negative;
};

Axis makeAxis(int pixels, int n, const resolve::Filter& filter, std::uint32_t seed, int axisId) {
    Axis axis;
    axis.coordinate.resize(std::size_t(pixels) * n);
    std::vector<double> frac(axis.coordinate.size());
    for (int i = 0; i < pixels * n; ++i) {
        frac[std::size_t(i)] =
            ((i % n) + uniform(seed, std::uint64_t(axisId), std::uint64_t(i))) / n;
        axis.coordinate[std::size_t(i)] = (i / n) + frac[std::size_t(i)];
    }
    const int reach = int(std::ceil(filter.radius() - 0.5));
    axis.taps.resize(std::size_t(pixels));
    axis.sum.assign(std::size_t(pixels), 0.0);
    axis.positive.assign(std::size_t(pixels), 0.0);
    axis.negative.assign(std::size_t(pixels), 0.0);
    for (int x = 0; x < pixels; ++x)
        for (int i = std::max(0, x - reach); i <= std::min(pixels - 1, x + reach); ++i)
            for (int a = 0; a < n; ++a) {
                const int point = i * n + a;
                const double w = filter.axisWeight(i - x, frac[std::size_t(point)]);
                if (w == 0.0) continue;
                axis.taps[std::size_t(x)].push_back({point, w});
                axis.sum[std::size_t(x)] += w;
                (w > 0 ? axis.positive[std::size_t(x)] : axis.negative[std::size_t(x)]) +=
                    std::abs(w);
            }
    return axis;
}

std::string sceneSource(const std::string& scene) {
    if (scene::isBuiltinScene(scene)) return "builtin:" + scene;
    std::ifstream in(scene, std::ios::binary);
    if (!in) throw CompareError("reference: cannot read the scene file '" + scene + "'");
    return "file:" + std::string{std::istreambuf_iterator<char>(in), {}};
}

Fnv1a keyBase(const std::string& method, const std::string& scene, int width, int height,
              const resolve::Filter& filter) {
    Fnv1a hash;
    hash.addString("weave-exact-reference");
    hash.addString(WEAVE_VERSION);
    hash.addString(method);
    hash.addString(sceneSource(scene));
    hash.addString(std::to_string(width) + "x" + std::to_string(height));
    hash.addString(filter.name());
    return hash;
}

// Loads the reference of `key` from the cache when valid (reporting an invalid file), else
// makes it and stores it.
Reference cached(const ReferenceOptions& options, const std::string& key, int width, int height,
                 const ReferenceLog& log, const std::function<Reference()>& make) {
    const std::filesystem::path& cacheDir = options.cacheDir;
    std::filesystem::path file;
    if (!cacheDir.empty()) {
        file = cacheDir / ("reference-" + key + ".bin");
        std::string whyInvalid;
        if (std::optional<Reference> hit = readReferenceCache(file, key, width, height, whyInvalid))
            return *hit;
        if (!options.renderMissing)
            throw ReferenceNotCached(
                "the reference cache " + file.string() + " is " +
                (whyInvalid == "missing" ? "missing" : "invalid: " + whyInvalid));
        if (whyInvalid != "missing" && log)
            log("reference cache " + file.string() + " is invalid: " + whyInvalid +
                "; computing it again");
    }
    if (!options.renderMissing) throw ReferenceNotCached("no reference cache folder");
    const auto start = std::chrono::steady_clock::now();
    Reference reference = make();
    reference.key = key;
    reference.renderMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (!file.empty()) {
        try {
            std::filesystem::create_directories(cacheDir);
            writeReferenceCache(reference, file);
            reference.cacheFile = file;
        } catch (const std::exception& e) {
            if (log) log(std::string("reference not cached: ") + e.what());
        }
    }
    return reference;
}

io::Image meanOfTwo(const io::Image& a, const io::Image& b) {
    io::Image mean(a.width(), a.height());
    for (std::size_t i = 0; i < mean.pixelCount(); ++i) {
        const io::Rgba p = a.data()[i], q = b.data()[i];
        mean.data()[i] = {float((double(p.r) + double(q.r)) / 2),
                          float((double(p.g) + double(q.g)) / 2),
                          float((double(p.b) + double(q.b)) / 2), 1.0f};
    }
    return mean;
}

// Runs body(i) for i in [0, count) on the machine's cores.
void parallelFor(int count, const std::function<void(int)>& body) {
    const int threads = int(std::clamp(std::thread::hardware_concurrency(), 1u, 16u));
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
        pool.emplace_back([&, t] {
            for (int i = t; i < count; i += threads) body(i);
        });
    for (std::thread& thread : pool) thread.join();
}

} // namespace

std::string exactWheelProblem(const scene::Scene& scene) {
    if (scene.wheels.empty()) return "it has no wheel";
    if (scene.camera.type != scene::CameraType::pixel) return "its camera is not the pixel camera";
    if (scene.wheels.size() != scene.objects.size())
        return "it holds objects other than wheels (only wheels have an exact time integral)";
    for (std::size_t i = 0; i < scene.wheels.size(); ++i)
        for (std::size_t j = i + 1; j < scene.wheels.size(); ++j)
            if (glm::length(scene.wheels[i].center - scene.wheels[j].center) <
                scene.wheels[i].radiusOut + scene.wheels[j].radiusOut)
                return "its wheels " + std::to_string(i) + " and " + std::to_string(j) + " overlap";
    return {};
}

io::Image filteredIntegral(const std::function<glm::dvec3(double x, double y)>& radiance, int width,
                           int height, const resolve::Filter& filter, int n, std::uint32_t seed) {
    const Axis ax = makeAxis(width, n, filter, seed, 0), ay = makeAxis(height, n, filter, seed, 1);
    // Horizontal pass per lattice row: the positive- and negative-weight parts separately,
    // for the positive-only rule.
    const std::size_t rows = ay.coordinate.size();
    std::vector<glm::dvec3> positivePart(rows * std::size_t(width)),
        negativePart(positivePart.size());
    parallelFor(int(rows), [&](int j) {
        std::vector<glm::dvec3> values(ax.coordinate.size());
        for (std::size_t i = 0; i < values.size(); ++i)
            values[i] = radiance(ax.coordinate[i], ay.coordinate[std::size_t(j)]);
        for (int x = 0; x < width; ++x) {
            glm::dvec3 p(0.0), q(0.0);
            for (const Axis::Tap& tap : ax.taps[std::size_t(x)])
                (tap.weight > 0 ? p : q) += tap.weight * values[std::size_t(tap.point)];
            positivePart[std::size_t(j) * width + x] = p;
            negativePart[std::size_t(j) * width + x] = q;
        }
    });
    io::Image image(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            glm::dvec3 all(0.0), positiveOnly(0.0);
            for (const Axis::Tap& tap : ay.taps[std::size_t(y)]) {
                const std::size_t at = std::size_t(tap.point) * width + x;
                const glm::dvec3 p = tap.weight * positivePart[at],
                                 q = tap.weight * negativePart[at];
                all += p + q;
                positiveOnly += tap.weight > 0 ? p : q; // the products with a positive weight
            }
            const std::size_t ix = std::size_t(x), iy = std::size_t(y);
            const double s = ax.sum[ix] * ay.sum[iy];
            const double positive =
                ax.positive[ix] * ay.positive[iy] + ax.negative[ix] * ay.negative[iy];
            glm::dvec3 c(0.0);
            if (positive > 0) c = s >= positive * 0.25 ? all / s : positiveOnly / positive;
            c = glm::max(c, glm::dvec3(0.0));
            image.at(x, y) = {float(c.r), float(c.g), float(c.b), 1.0f};
        }
    return image;
}

glm::dvec3 wheelSceneRadiance(const scene::Scene& scene, glm::dvec2 point) {
    const glm::dvec3 background(scene.background);
    glm::dvec3 value = background;
    for (const scene::WheelShape& wheel : scene.wheels)
        value += scene::wheelCoverage(wheel, point, scene.shutter.open, scene.shutter.close) *
                 (glm::dvec3(wheel.color) - background);
    return value;
}

Reference makeWheelReference(const std::string& sceneName, int width, int height,
                             const resolve::Filter& filter, const ReferenceOptions& options,
                             const ReferenceLog& log) {
    const scene::Scene scene = scene::loadScene(sceneName, width, height);
    if (const std::string problem = exactWheelProblem(scene); !problem.empty())
        throw CompareError("scene '" + sceneName +
                           "' has no exact motion-blur reference: " + problem);
    const int n = options.wheelPointsPerAxis;
    Fnv1a hash = keyBase("wheel-exact", sceneName, width, height, filter);
    hash.addString(std::to_string(n) + "/" + std::to_string(options.firstSeed));
    return cached(options, hash.hex(), width, height, log, [&] {
        const auto radiance = [&](double x, double y) { return wheelSceneRadiance(scene, {x, y}); };
        const io::Image a = filteredIntegral(radiance, width, height, filter, n, options.firstSeed);
        const io::Image b =
            filteredIntegral(radiance, width, height, filter, n, options.firstSeed + 1);
        Reference r;
        r.method = "wheel-exact";
        r.filter = filter.name();
        r.spp = 2 * n * n;
        r.passes = 2;
        r.passSpp = n * n;
        r.seeds = {options.firstSeed, options.firstSeed + 1};
        r.rmseEstimate = rmse(a, b) / 2;
        r.lowpassRmseEstimate = lowpassRmse(a, b) / 2;
        r.image = meanOfTwo(a, b);
        return r;
    });
}

Reference makeVolumeReference(const std::string& sceneName, int width, int height,
                              const resolve::Filter& filter, const sp::InterleavedTable& table,
                              const ReferenceOptions& options, const ReferenceLog& log) {
    const scene::Scene scene = scene::loadScene(sceneName, width, height);
    if (!scene.volume) throw CompareError("scene '" + sceneName + "' has no volume");
    const volume::Volume& vol = *scene.volume;

    Fnv1a hash = keyBase("volume-rays", sceneName, width, height, filter);
    // The voxels themselves: a built-in or a scene file may read a raw file elsewhere.
    hash.add(vol.grid.values.data(), vol.grid.values.size() * sizeof(float));
    hash.addString(std::to_string(options.volumeStepsPerVoxel));
    hash.addString(table.name);
    for (const sp::Sample& s : table.samples) {
        hash.add(s.pos.data(), sizeof s.pos);
        hash.add(&s.slice, sizeof s.slice);
    }
    return cached(options, hash.hex(), width, height, log, [&] {
        const volume::VolumeView view = render::volumeView(scene.camera, width, height);
        const glm::dvec3 voxel = vol.boxSize() / glm::dvec3(vol.grid.dims);
        const double fine = std::min({voxel.x, voxel.y, voxel.z}) / options.volumeStepsPerVoxel;
        const glm::dvec3 background(scene.background);
        resolve::SampleBuffer fineSamples = resolve::SampleBuffer::zeros(table, width, height);
        resolve::SampleBuffer coarseSamples = fineSamples;
        // Every texel of every grid, at pos_k + (a Tw, b Th), as the slicing pass casts them.
        const int rows = fineSamples.layers * fineSamples.texelsY;
        parallelFor(rows, [&](int row) {
            const int k = row / fineSamples.texelsY, b = row % fineSamples.texelsY;
            const sp::Sample& s = table.samples[std::size_t(k)];
            for (int a = 0; a < fineSamples.texelsX; ++a) {
                const volume::VolumeView::Ray ray =
                    view.ray({s.pos[0] + double(a) * table.tileWidth,
                              s.pos[1] + double(b) * table.tileHeight});
                const glm::dvec3 f = volume::integrateRay(vol, ray, background, fine);
                const glm::dvec3 c = volume::integrateRay(vol, ray, background, 2 * fine);
                fineSamples.set(k, a, b, {float(f.r), float(f.g), float(f.b), 1.0f});
                coarseSamples.set(k, a, b, {float(c.r), float(c.g), float(c.b), 1.0f});
            }
        });
        const resolve::GatherTable gather = resolve::buildGatherTable(table, filter);
        const auto toImage = [&](const resolve::SampleBuffer& samples) {
            const resolve::RgbaImage resolved =
                resolve::resolveWithGatherTable(gather, samples).image;
            io::Image image(width, height);
            for (int y = 0; y < height; ++y)
                for (int x = 0; x < width; ++x) {
                    const resolve::Rgba c = resolved.at(x, y);
                    image.at(x, y) = {c[0], c[1], c[2], c[3]};
                }
            return image;
        };
        const io::Image fineImage = toImage(fineSamples), coarseImage = toImage(coarseSamples);
        Reference r;
        r.method = "volume-rays";
        r.pattern = table.name;
        r.filter = filter.name();
        r.spp = 1;
        r.passes = 1;
        r.passSpp = 1;
        // Richardson: the midpoint rule's error falls as h^2, so I(h) - I(2h) is 3 times the
        // error of I(h).
        r.rmseEstimate = rmse(fineImage, coarseImage) / 3;
        r.lowpassRmseEstimate = lowpassRmse(fineImage, coarseImage) / 3;
        r.image = fineImage;
        return r;
    });
}

} // namespace weave::compare
