#include "weave/compare/reference.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "hash.hpp"
#include "render_cache.hpp"
#include "weave/compare/metrics.hpp"
#include "weave/compare/sweep.hpp"
#include "weave/render/renderer.hpp"
#include "weave/render/session.hpp"
#include "weave/resolve/random_pattern.hpp"
#include "weave/samplepatterns/generator.hpp"
#include "weave/scene/builtin_scenes.hpp"
#include "weave/scene/scene_loader.hpp"
#include "weave/shaders/registry.hpp"
#include "weave/vk/context.hpp"

namespace weave::compare {

namespace {

constexpr const char* kCacheFormat = "weave-reference-cache";
constexpr int kCacheVersion = 3; // 2: method and pattern in the header; 3: single-sided glTF culls

io::Image meanOf(const std::vector<const io::Image*>& images) {
    io::Image mean(images.front()->width(), images.front()->height());
    const double scale = 1.0 / double(images.size());
    for (std::size_t i = 0; i < mean.pixelCount(); ++i) {
        double r = 0, g = 0, b = 0, a = 0;
        for (const io::Image* image : images) {
            const io::Rgba c = image->data()[i];
            r += double(c.r), g += double(c.g), b += double(c.b), a += double(c.a);
        }
        mean.data()[i] = {float(r * scale), float(g * scale), float(b * scale), float(a * scale)};
    }
    return mean;
}

std::uint64_t pixelChecksum(const io::Image& image) {
    return fnv1a(image.data(), image.pixelCount() * sizeof(io::Rgba));
}

} // namespace

void validate(const ReferenceOptions& options) {
    if (options.passSpp < 1 || options.passSpp > resolve::kMaxRandomSpp)
        throw std::invalid_argument("reference pass spp " + std::to_string(options.passSpp) +
                                    " must be between 1 and " +
                                    std::to_string(resolve::kMaxRandomSpp));
    if (options.spp < 2 * options.passSpp || options.spp % (2 * options.passSpp) != 0)
        throw std::invalid_argument("--reference-spp " + std::to_string(options.spp) +
                                    " must be an even number (>= 2) of passes of " +
                                    std::to_string(options.passSpp) + " spp");
    if (options.wheelPointsPerAxis < 1 || options.wheelPointsPerAxis > 64)
        throw std::invalid_argument("wheel reference points per axis " +
                                    std::to_string(options.wheelPointsPerAxis) +
                                    " must be between 1 and 64");
    if (!(options.volumeStepsPerVoxel >= 1 && options.volumeStepsPerVoxel <= 1024))
        throw std::invalid_argument("volume reference steps per voxel must be between 1 and 1024");
}

namespace {

// The key of a pass reference made by `method` ("random", "jittered-tables").
std::string passReferenceKey(const std::string& method, const std::string& scene, int width,
                             int height, const resolve::Filter& filter,
                             const ReferenceOptions& options) {
    Fnv1a hash;
    hash.addString(kCacheFormat);
    hash.addString(std::to_string(kCacheVersion));
    hash.addString(WEAVE_VERSION);
    if (method != "random") hash.addString(method); // the random key as it always was
    if (scene::isBuiltinScene(scene)) {
        hash.addString("builtin:" + scene);
    } else {
        std::ifstream in(scene, std::ios::binary);
        if (!in)
            throw std::invalid_argument("reference: cannot read the scene file '" + scene + "'");
        const std::string bytes{std::istreambuf_iterator<char>(in), {}};
        hash.addString("file:" + bytes);
    }
    for (const int value : {width, height, options.spp, options.passSpp})
        hash.addString(std::to_string(value));
    hash.addString(filter.name());
    hash.addString(std::to_string(options.firstSeed));
    // The shaders decide every pixel; their SPIR-V changes whenever their code does.
    for (const std::string& name : shaders::names()) {
        hash.addString(name);
        const auto words = shaders::get(name);
        hash.add(words.data(), words.size_bytes());
    }
    return hash.hex();
}

// A pass reference before its passes: method, key, filter, spp, passes and their seeds.
Reference passReferenceHeader(const std::string& method, const std::string& scene, int width,
                              int height, const resolve::Filter& filter,
                              const ReferenceOptions& options) {
    Reference reference;
    reference.method = method;
    reference.key = passReferenceKey(method, scene, width, height, filter, options);
    reference.filter = filter.name();
    reference.spp = options.spp;
    reference.passSpp = options.passSpp;
    reference.passes = options.spp / options.passSpp;
    for (int pass = 0; pass < reference.passes; ++pass)
        reference.seeds.push_back(options.firstSeed + std::uint32_t(pass));
    return reference;
}

// The reference `reference` describes (passReferenceHeader): loaded from the
// cache when valid, else the mean of renderPass(0 .. passes - 1), its halves' error estimate,
// stored in the cache.
Reference passReference(Reference reference, int width, int height, const ReferenceOptions& options,
                        const ReferenceLog& log, const std::function<io::Image(int)>& renderPass) {
    std::filesystem::path file;
    if (!options.cacheDir.empty()) {
        file = options.cacheDir / ("reference-" + reference.key + ".bin");
        std::string whyInvalid;
        if (std::optional<Reference> cached =
                readReferenceCache(file, reference.key, width, height, whyInvalid))
            return *cached;
        if (!options.renderMissing)
            throw ReferenceNotCached(
                "the reference cache " + file.string() + " is " +
                (whyInvalid == "missing" ? "missing" : "invalid: " + whyInvalid));
        if (whyInvalid != "missing" && log)
            log("reference cache " + file.string() + " is invalid: " + whyInvalid +
                "; rendering it again");
    }
    if (!options.renderMissing) throw ReferenceNotCached("no reference cache folder");
    const auto start = std::chrono::steady_clock::now();
    std::vector<io::Image> passes;
    for (int pass = 0; pass < reference.passes; ++pass) passes.push_back(renderPass(pass));
    reference.renderMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::vector<const io::Image*> even, odd, all;
    for (std::size_t i = 0; i < passes.size(); ++i) {
        (i % 2 == 0 ? even : odd).push_back(&passes[i]);
        all.push_back(&passes[i]);
    }
    const io::Image halfA = meanOf(even), halfB = meanOf(odd);
    reference.rmseEstimate = rmse(halfA, halfB) / 2;
    reference.lowpassRmseEstimate = lowpassRmse(halfA, halfB) / 2;
    reference.image = meanOf(all);

    if (!file.empty()) {
        try {
            std::filesystem::create_directories(options.cacheDir);
            writeReferenceCache(reference, file);
            reference.cacheFile = file;
        } catch (const std::exception& e) {
            if (log) log(std::string("reference not cached: ") + e.what());
        }
    }
    return reference;
}

} // namespace

std::string referenceKey(const std::string& scene, int width, int height,
                         const resolve::Filter& filter, const ReferenceOptions& options) {
    return passReferenceKey("random", scene, width, height, filter, options);
}

void writeReferenceCache(const Reference& reference, const std::filesystem::path& file) {
    const nlohmann::json header = {
        {"format", kCacheFormat},
        {"version", kCacheVersion},
        {"key", reference.key},
        {"width", reference.image.width()},
        {"height", reference.image.height()},
        {"filter", reference.filter},
        {"method", reference.method},
        {"pattern", reference.pattern},
        {"spp", reference.spp},
        {"passes", reference.passes},
        {"pass_spp", reference.passSpp},
        {"seeds", reference.seeds},
        {"rmse_estimate", reference.rmseEstimate},
        {"lowpass_rmse_estimate", reference.lowpassRmseEstimate},
        {"pixel_checksum", toHex(pixelChecksum(reference.image))},
        {"runner", runnerInfo()}, // where it was made; not read back
    };
    std::filesystem::path temporary = file;
    temporary += ".partial-" + std::to_string(::getpid());
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out << header.dump() << "\n";
        out.write(reinterpret_cast<const char*>(reference.image.data()),
                  std::streamsize(reference.image.pixelCount() * sizeof(io::Rgba)));
        if (!out)
            throw std::runtime_error("cannot write the reference cache " + temporary.string());
    }
    std::filesystem::rename(temporary, file);
}

std::optional<Reference> readReferenceCache(const std::filesystem::path& file,
                                            const std::string& key, int width, int height,
                                            std::string& whyInvalid) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        whyInvalid = "missing";
        return std::nullopt;
    }
    std::string line;
    std::getline(in, line);
    nlohmann::json header;
    try {
        header = nlohmann::json::parse(line);
        if (header.at("format") != kCacheFormat || header.at("version") != kCacheVersion) {
            whyInvalid = "not a version " + std::to_string(kCacheVersion) + " reference cache";
            return std::nullopt;
        }
        if (header.at("key") != key) {
            whyInvalid = "its key is " + header.at("key").dump() + ", not " + key;
            return std::nullopt;
        }
        if (header.at("width") != width || header.at("height") != height) {
            whyInvalid = "its size is " + header.at("width").dump() + "x" +
                         header.at("height").dump() + ", not " + std::to_string(width) + "x" +
                         std::to_string(height);
            return std::nullopt;
        }
        Reference reference;
        reference.image = io::Image(width, height);
        const std::size_t bytes = reference.image.pixelCount() * sizeof(io::Rgba);
        in.read(reinterpret_cast<char*>(reference.image.data()), std::streamsize(bytes));
        if (std::size_t(in.gcount()) != bytes || in.peek() != std::char_traits<char>::eof()) {
            whyInvalid = "its pixel data is not " + std::to_string(bytes) + " bytes";
            return std::nullopt;
        }
        if (header.at("pixel_checksum") != toHex(pixelChecksum(reference.image))) {
            whyInvalid = "the checksum of its pixels does not match its header";
            return std::nullopt;
        }
        reference.key = key;
        reference.filter = header.at("filter").get<std::string>();
        reference.method = header.at("method").get<std::string>();
        reference.pattern = header.at("pattern").get<std::string>();
        reference.spp = header.at("spp").get<int>();
        reference.passes = header.at("passes").get<int>();
        reference.passSpp = header.at("pass_spp").get<int>();
        reference.seeds = header.at("seeds").get<std::vector<std::uint32_t>>();
        reference.rmseEstimate = header.at("rmse_estimate").get<double>();
        reference.lowpassRmseEstimate = header.at("lowpass_rmse_estimate").get<double>();
        reference.cacheFile = file;
        reference.fromCache = true;
        return reference;
    } catch (const nlohmann::json::exception& e) {
        whyInvalid = std::string("its header is unreadable (") + e.what() + ")";
        return std::nullopt;
    }
}

Reference makeReference(const std::string& scene, int width, int height,
                        const resolve::Filter& filter, const ReferenceOptions& options,
                        const vulkan::ContextOptions& context, const ReferenceLog& log,
                        const vulkan::Context* shared) {
    validate(options);
    Reference reference = passReferenceHeader("random", scene, width, height, filter, options);
    std::size_t validationMessages = 0;
    reference = passReference(std::move(reference), width, height, options, log, [&](int pass) {
        render::RenderRequest request;
        request.scene = scene;
        request.settings.width = width;
        request.settings.height = height;
        request.settings.spp = options.passSpp;
        request.settings.filter = filter;
        request.backendName = "mask";
        request.table = render::TableRequest::random();
        request.seed = options.firstSeed + std::uint32_t(pass);
        request.repeat = 1;
        request.warmup = 0;
        request.context = context;
        render::RenderReport report =
            shared ? render::renderScene(request, *shared) : render::renderScene(request);
        validationMessages += report.validationMessages;
        if (report.validationMessages > 0 && log)
            log(std::to_string(report.validationMessages) +
                " validation message(s) in the reference:\n" + report.validationSummary);
        return std::move(report.frame.image);
    });
    reference.validationMessages = validationMessages;
    return reference;
}

Reference makeTableReference(const std::string& sceneName, int width, int height,
                             const resolve::Filter& filter, const ReferenceOptions& options,
                             const vulkan::ContextOptions& context, const ReferenceLog& log,
                             const vulkan::Context* shared) {
    validate(options);
    const scene::Scene scene = scene::loadScene(sceneName, width, height);
    const scene::SceneFeatures features = scene.features();
    if (features.hasAperture == features.hasAreaLight)
        throw CompareError("scene '" + sceneName +
                           "': a jittered-table reference needs a lens "
                           "aperture or an area light (" +
                           (features.hasAperture ? "it has both" : "it has neither") + ")");
    Reference reference =
        passReferenceHeader("jittered-tables", sceneName, width, height, filter, options);

    // One context for every pass; each pass is a session of its own (render::RenderSession,
    // the setup path of every render) with its own table, over the same loaded scene.
    std::shared_ptr<const vulkan::ValidationLog> validation;
    std::optional<vulkan::Context> ctx;
    const std::size_t before = shared ? shared->sharedValidationLog()->count() : 0;
    reference = passReference(std::move(reference), width, height, options, log, [&](int pass) {
        if (!ctx && !shared) {
            ctx.emplace(vulkan::withEnvironment(context));
            validation = ctx->sharedValidationLog();
        }
        if (shared) validation = shared->sharedValidationLog();
        sp::GeneratorOptions generator;
        generator.method = sp::Method::Jitter;
        generator.spp = options.passSpp;
        generator.dims.lens = features.hasAperture;
        generator.dims.light = features.hasAreaLight;
        generator.seed = options.firstSeed + std::uint32_t(pass);
        generator.subPixelBits = 12;
        render::RenderRequest request;
        request.settings.width = width;
        request.settings.height = height;
        request.settings.filter = filter;
        request.backendName = "multipass";
        request.table = render::TableRequest::of(sp::generateTable(generator));
        render::RenderSession session(shared ? *shared : *ctx, request, scene);
        return std::move(session.renderFrame().image);
    });
    ctx.reset(); // its last messages (object destruction) are in the log now
    if (validation) {
        reference.validationMessages = validation->count() - before;
        if (reference.validationMessages > 0 && log)
            log(std::to_string(reference.validationMessages) +
                " validation message(s) in the reference:\n" + validation->summary());
    }
    return reference;
}

} // namespace weave::compare
