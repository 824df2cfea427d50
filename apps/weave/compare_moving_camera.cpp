#include "compare_moving_camera.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cli_util.hpp"
#include "weave/compare/moving_camera.hpp"
#include "weave/compare/sweep.hpp"

namespace weave::cli {

namespace {

constexpr int kMaxSide = 4096;

compare::MovingCameraRequest toRequest(const MovingCameraFlags& f, const CLI::App& cmd) {
    for (const char* flag : {"--scenes", "--spp", "--backends", "--schemes", "--filters",
                             "--emit-jobs", "--temporal-window", "--quick"})
        if (cmd.count(flag) > 0)
            throw UsageError(std::string("--camera-path: ") + flag +
                             " is not taken (one scene, its tables through mask, box filter)");
    if (f.scene.empty()) throw UsageError("--camera-path: --scene is required");
    if (f.out.empty()) throw UsageError("--out: an output folder is required");
    if (f.frames.size() != 1)
        throw UsageError("--camera-path: --frames takes one frame count (the path's length)");
    if (f.variations.size() > 1)
        throw UsageError("--camera-path: --variations takes one variation");
    for (const std::string& mode : f.temporal)
        if (mode != "ema")
            throw UsageError("--camera-path: --temporal '" + mode +
                             "': a reprojected history is an ema (mean's ring does not move)");
    if (f.referenceSpp < 0) throw UsageError("--reference-spp: must be 0 (automatic) or positive");
    compare::MovingCameraRequest r;
    r.scene = f.scene;
    const Size2 size = parseSize("--size", f.size, kMaxSide);
    r.width = size.width;
    r.height = size.height;
    r.frames = f.frames.front();
    r.alpha = f.alpha;
    r.referenceSpp = f.referenceSpp > 0 ? f.referenceSpp : 1024;
    r.cutAt = f.cut;
    try {
        r.path = compare::CameraPath::parse(f.cameraPath);
        if (!f.variations.empty()) r.variation = temporal::parseVariation(f.variations.front());
    } catch (const std::exception& e) {
        throw UsageError(std::string("--camera-path: ") + e.what());
    }
    return r;
}

} // namespace

void runMovingCameraCompare(const MovingCameraFlags& f, const CLI::App& cmd) {
    compare::MovingCameraRequest request = toRequest(f, cmd);
    const std::vector<std::string> tables =
        f.tables.empty() ? std::vector<std::string>{"il-4x4-4"} : f.tables;
    vulkan::ContextOptions options;
    options.device = f.device;
    options.validation = f.validate;
    options = vulkan::withEnvironment(options);
    vulkan::Context ctx(options);
    // Every table's rows first: a refusal leaves no file behind.
    std::vector<std::vector<compare::MovingCameraRow>> all;
    for (const std::string& table : tables) {
        request.table = table;
        try {
            all.push_back(compare::runMovingCamera(ctx, request));
        } catch (const compare::CompareError& e) {
            throw UsageError(e.what());
        }
        const std::vector<compare::MovingCameraRow>& rows = all.back();
        for (std::size_t i = 0; i + 2 < rows.size(); i += 3)
            std::fprintf(stderr,
                         "weave compare: %s frame %d rmse none %.4f, reprojected %.4f "
                         "(clamped %.4f)\n",
                         table.c_str(), rows[i].frame, rows[i].rmse, rows[i + 2].rmse,
                         rows[i + 1].rmse);
    }
    std::filesystem::create_directories(f.out);
    const std::filesystem::path csv = std::filesystem::path(f.out) / "moving_camera.csv";
    std::ofstream out(csv);
    out << "scene,table,variation,camera_path,cut_at,alpha,frame,temporal,rmse,lowpass_rmse,"
           "reference_rmse_estimate,reference_lowpass_rmse_estimate,off_screen,disoccluded,"
           "clamped,non_finite\n";
    for (std::size_t t = 0; t < tables.size(); ++t)
        for (const compare::MovingCameraRow& row : all[t])
            out << request.scene << ',' << tables[t] << ',' << temporal::toString(request.variation)
                << ',' << request.path.toString() << ',' << request.cutAt << ',' << request.alpha
                << ',' << row.frame << ',' << row.temporal << ',' << row.rmse << ','
                << row.lowpassRmse << ',' << row.referenceRmseEstimate << ','
                << row.referenceLowpassRmseEstimate << ',' << row.counts.offScreen << ','
                << row.counts.disoccluded << ',' << row.counts.clamped << ','
                << row.counts.nonFinite << '\n';
    if (ctx.validationEnabled() && ctx.sharedValidationLog()->count() > 0)
        throw std::runtime_error(std::to_string(ctx.sharedValidationLog()->count()) +
                                 " validation message(s):\n" +
                                 ctx.sharedValidationLog()->summary());
    std::fprintf(stderr, "weave compare: wrote %s\n", csv.string().c_str());
}

} // namespace weave::cli
