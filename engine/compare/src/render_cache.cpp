#include "render_cache.hpp"

#include <unistd.h>

#include <climits>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>

#include <nlohmann/json.hpp>

#include "hash.hpp"
#include "weave/io/image_io.hpp"
#include "weave/scene/builtin_scenes.hpp"
#include "weave/shaders/registry.hpp"

namespace weave::compare {

namespace {

constexpr const char* kFormat = "weave-render-result";
constexpr int kVersion = 2; // 2: the image checksum, the device, the runner

// JSON has no infinity or NaN: those are written as strings.
nlohmann::json exactNumber(double value) {
    if (std::isfinite(value)) return value;
    return std::isnan(value) ? "nan" : value > 0 ? "inf" : "-inf";
}

double numberOf(const nlohmann::json& j) {
    if (j.is_number()) return j.get<double>();
    const std::string text = j.get<std::string>();
    if (text == "inf") return std::numeric_limits<double>::infinity();
    if (text == "-inf") return -std::numeric_limits<double>::infinity();
    if (text == "nan") return std::numeric_limits<double>::quiet_NaN();
    throw std::invalid_argument("not a number: " + text);
}

std::string fileChecksum(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw CompareError("cannot read " + file.string());
    const std::string bytes{std::istreambuf_iterator<char>(in), {}};
    return toHex(fnv1a(bytes.data(), bytes.size()));
}

void writeTextAtomically(const std::string& text, const std::filesystem::path& file) {
    std::filesystem::path temporary = file;
    temporary += ".partial-" + std::to_string(::getpid());
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out << text;
        if (!out) throw CompareError("cannot write " + temporary.string());
    }
    std::filesystem::rename(temporary, file);
}

nlohmann::json rowJson(const SweepRow& r) {
    const render::HardwareCost& hw = r.hardwareCost;
    nlohmann::json j = {{"scene", r.scene},
                        {"scheme", r.scheme},
                        {"pattern", r.pattern},
                        {"backend", r.backend},
                        {"filter", r.filter},
                        {"spp", r.spp},
                        {"width", r.width},
                        {"height", r.height},
                        {"planes", r.planes},
                        {"framebuffer", r.framebuffer},
                        {"raster_ms", r.rasterMs},
                        {"resolve_ms", r.resolveMs},
                        {"total_ms", r.totalMs},
                        {"wall_ms", r.wallMs},
                        {"rmse", exactNumber(r.metrics.rmse)},
                        {"psnr", exactNumber(r.metrics.psnr)},
                        {"ssim", exactNumber(r.metrics.ssim)},
                        {"lowpass_rmse", exactNumber(r.metrics.lowpassRmse)},
                        {"spectrum_peak_ratio", exactNumber(r.metrics.spectrumPeakRatio)},
                        {"rmse_std", exactNumber(r.rmseStd)},
                        {"lowpass_rmse_std", exactNumber(r.lowpassRmseStd)},
                        {"seeds", r.seeds},
                        {"modelled_samples_shaded", r.modelledSamplesShaded},
                        {"hw_primitives", hw.primitives},
                        {"hw_coverage_tests", hw.coverageTests},
                        {"hw_resolve_bytes_read", hw.resolveBytesRead},
                        {"hw_resolve_bytes_written", hw.resolveBytesWritten},
                        {"hw_table_bits", hw.tableBits},
                        {"nan_samples", r.nanSamples},
                        {"image", r.image},
                        {"tile_width", r.tileWidth},
                        {"tile_height", r.tileHeight},
                        {"subpixel_bits", r.subPixelBits}};
    if (hw.samplesShaded) j["hw_samples_shaded"] = *hw.samplesShaded;
    return j;
}

SweepRow rowOf(const nlohmann::json& j) {
    SweepRow r;
    r.scene = j.at("scene");
    r.scheme = j.at("scheme");
    r.pattern = j.at("pattern");
    r.backend = j.at("backend");
    r.filter = j.at("filter");
    r.spp = j.at("spp");
    r.width = j.at("width");
    r.height = j.at("height");
    r.planes = j.at("planes");
    r.framebuffer = j.at("framebuffer");
    r.rasterMs = j.at("raster_ms");
    r.resolveMs = j.at("resolve_ms");
    r.totalMs = j.at("total_ms");
    r.wallMs = j.at("wall_ms");
    r.metrics.rmse = numberOf(j.at("rmse"));
    r.metrics.psnr = numberOf(j.at("psnr"));
    r.metrics.ssim = numberOf(j.at("ssim"));
    r.metrics.lowpassRmse = numberOf(j.at("lowpass_rmse"));
    r.metrics.spectrumPeakRatio = numberOf(j.at("spectrum_peak_ratio"));
    r.rmseStd = numberOf(j.at("rmse_std"));
    r.lowpassRmseStd = numberOf(j.at("lowpass_rmse_std"));
    r.seeds = j.at("seeds");
    r.modelledSamplesShaded = j.at("modelled_samples_shaded");
    r.hardwareCost.primitives = j.at("hw_primitives");
    r.hardwareCost.coverageTests = j.at("hw_coverage_tests");
    r.hardwareCost.resolveBytesRead = j.at("hw_resolve_bytes_read");
    r.hardwareCost.resolveBytesWritten = j.at("hw_resolve_bytes_written");
    r.hardwareCost.tableBits = j.at("hw_table_bits");
    if (j.contains("hw_samples_shaded")) r.hardwareCost.samplesShaded = j.at("hw_samples_shaded");
    r.nanSamples = j.at("nan_samples");
    r.image = j.at("image");
    r.tileWidth = j.at("tile_width");
    r.tileHeight = j.at("tile_height");
    r.subPixelBits = j.at("subpixel_bits");
    return r;
}

} // namespace

std::string renderKey(const RenderKeyInputs& in) {
    Fnv1a hash;
    hash.addString(kFormat);
    hash.addString(std::to_string(kVersion));
    hash.addString(WEAVE_VERSION);
    if (scene::isBuiltinScene(in.scene)) {
        hash.addString("builtin:" + in.scene);
    } else {
        std::ifstream file(in.scene, std::ios::binary);
        if (!file) throw CompareError("--scene: cannot read the scene file '" + in.scene + "'");
        hash.addString("file:" + std::string{std::istreambuf_iterator<char>(file), {}});
    }
    for (const int value : {in.width, in.height, in.spp, in.seeds, in.planes, in.repeat, in.warmup})
        hash.addString(std::to_string(value));
    for (const std::string* text :
         {&in.backend, &in.filter, &in.table, &in.framebuffer, &in.referenceKey})
        hash.addString(*text);
    // The shaders decide every pixel; their SPIR-V changes whenever their code does.
    for (const std::string& name : shaders::names()) {
        hash.addString(name);
        const auto words = shaders::get(name);
        hash.add(words.data(), words.size_bytes());
    }
    return hash.hex();
}

nlohmann::json runnerInfo() {
    char host[HOST_NAME_MAX + 1] = {};
    if (::gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
    nlohmann::json threads = nullptr;
    if (const char* value = std::getenv("LP_NUM_THREADS")) {
        char* end = nullptr;
        const long n = std::strtol(value, &end, 10);
        threads = (end != value && *end == '\0') ? nlohmann::json(n) : nlohmann::json(value);
    }
    return {{"host", std::string(host)}, {"lp_num_threads", threads}};
}

std::filesystem::path renderResultFile(const std::filesystem::path& outDir,
                                       const std::string& key) {
    return outDir / "renders" / (key + ".json");
}

std::optional<StoredRender> readRenderResult(const std::filesystem::path& outDir,
                                             const std::string& key) {
    std::ifstream in(renderResultFile(outDir, key));
    if (!in) return std::nullopt;
    try {
        const nlohmann::json j = nlohmann::json::parse(in);
        if (j.at("format") != kFormat || j.at("version") != kVersion || j.at("key") != key)
            return std::nullopt;
        StoredRender stored;
        if (j.contains("skipped")) {
            stored.skipReason = j.at("skipped");
            return stored;
        }
        stored.device = j.at("device");
        SweepRow row = rowOf(j.at("row"));
        if (fileChecksum(outDir / row.image) != j.at("image_checksum")) return std::nullopt;
        row.rendered = io::readExr((outDir / row.image).string());
        if (row.rendered.width() != row.width || row.rendered.height() != row.height)
            return std::nullopt;
        stored.row = std::move(row);
        return stored;
    } catch (const std::exception&) {
        return std::nullopt; // damaged or from another version: rendered again
    }
}

void writeExrAtomically(const io::Image& image, const std::filesystem::path& file) {
    std::filesystem::create_directories(file.parent_path());
    const std::filesystem::path temporary =
        file.parent_path() /
        (".partial-" + std::to_string(::getpid()) + "-" + file.filename().string());
    io::writeExr(image, temporary.string());
    std::filesystem::rename(temporary, file);
}

void writeRenderResult(const std::filesystem::path& outDir, const std::string& key,
                       const StoredRender& stored) {
    nlohmann::json j = {{"format", kFormat},
                        {"version", kVersion},
                        {"key", key},
                        {"device", stored.device},
                        {"runner", runnerInfo()}};
    if (stored.row) {
        const std::filesystem::path image = outDir / stored.row->image;
        writeExrAtomically(stored.row->rendered, image);
        j["image_checksum"] = fileChecksum(image);
        j["row"] = rowJson(*stored.row);
    } else {
        j["skipped"] = stored.skipReason;
    }
    std::filesystem::create_directories(outDir / "renders");
    writeTextAtomically(j.dump(1) + "\n", renderResultFile(outDir, key));
}

} // namespace weave::compare
