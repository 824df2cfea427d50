// results.json (report.hpp).
#include "report_format.hpp"
#include "weave/compare/report.hpp"
#include "weave/compare/temporal_sweep.hpp"

namespace weave::compare {

nlohmann::json resultsJson(const SweepResult& result, const SweepRequest& given) {
    // The options as run: the scene's defaults filled in (the request given when the result
    // is not from runSweep).
    const SweepRequest& request = result.request.scene.empty() ? given : result.request;
    nlohmann::json j;
    j["format"] = "weave-compare";
    j["version"] = 1;
    j["device"] = result.device;
    j["validation_messages"] = result.validationMessages;
    std::vector<std::string> schemes, backends, filters, framebuffers;
    for (render::FramebufferFormat f : request.framebuffers)
        framebuffers.push_back(render::toString(f));
    for (Scheme s : request.schemes) schemes.push_back(toString(s));
    for (render::BackendKind b : request.backends) backends.push_back(render::toString(b));
    for (const resolve::Filter& f : request.filters) filters.push_back(f.name());
    j["options"] = {{"scene", request.scene},
                    {"schemes", schemes},
                    {"backends", backends},
                    {"spp", request.spp},
                    {"filters", filters},
                    {"width", request.width},
                    {"height", request.height},
                    {"seeds", request.seeds},
                    {"repeat", request.repeat},
                    {"warmup", request.warmup},
                    {"reference_spp", request.reference.spp},
                    {"reference_pass_spp", request.reference.passSpp},
                    {"cache", request.reference.cacheDir.string()},
                    {"scene_kind", toString(result.kind)},
                    {"planes", request.planes},
                    {"framebuffers", framebuffers}};
    if (!request.tables.empty()) {
        nlohmann::json tables = nlohmann::json::array();
        for (const render::TableRequest& t : request.tables) tables.push_back(t.source);
        j["options"]["tables"] = tables;
    }
    if (!request.frames.empty()) { // the sweep over frames (temporal_sweep.hpp)
        nlohmann::json modes = nlohmann::json::array(), variations = nlohmann::json::array();
        for (const temporal::TemporalOptions& m : temporalModes(request))
            modes.push_back(m.label());
        for (temporal::Variation v : request.variations)
            variations.push_back(temporal::toString(v));
        j["options"]["frames"] = request.frames;
        j["options"]["temporal"] = modes;
        j["options"]["variations"] = variations;
    }
    j["metrics"] = {{"psnr_peak", kPsnrPeak},
                    {"ssim", "mean SSIM of Rec. 709 luminance, Gaussian window sigma 1.5 "
                             "(radius 5), C1 = 0.01^2, C2 = 0.03^2"},
                    {"lowpass_sigma_px", kLowpassSigma},
                    {"spectrum", "Hann-windowed periodogram of the luminance error; "
                                 "spectrum_peak_ratio = max / median without DC"}};
    nlohmann::json rows = nlohmann::json::array();
    for (const SweepRow& r : result.rows)
        rows.push_back({{"scene", r.scene},
                        {"scheme", r.scheme},
                        {"pattern", r.pattern},
                        {"backend", r.backend},
                        {"filter", r.filter},
                        {"spp", r.spp},
                        {"width", r.width},
                        {"height", r.height},
                        {"raster_ms", r.rasterMs},
                        {"resolve_ms", r.resolveMs},
                        {"total_ms", r.totalMs},
                        {"wall_ms", r.wallMs},
                        {"rmse", r.metrics.rmse},
                        {"psnr", jsonNumber(r.metrics.psnr)},
                        {"ssim", r.metrics.ssim},
                        {"lowpass_rmse", r.metrics.lowpassRmse},
                        {"spectrum_peak_ratio", jsonNumber(r.metrics.spectrumPeakRatio)},
                        {"rmse_std", r.rmseStd},
                        {"lowpass_rmse_std", r.lowpassRmseStd},
                        {"seeds", r.seeds},
                        {"modelled_samples_shaded", r.modelledSamplesShaded},
                        {"hardware_cost", r.hardwareCost.toJson()},
                        {"nan_samples", r.nanSamples},
                        {"image", r.image},
                        {"planes", r.planes},
                        {"framebuffer", r.framebuffer},
                        {"tile", {r.tileWidth, r.tileHeight}},
                        {"subpixel_bits", r.subPixelBits}});
    for (std::size_t i = 0; i < result.rows.size(); ++i) {
        const SweepRow& r = result.rows[i];
        if (!r.overFrames) continue;
        rows[i]["frames"] = r.frames;
        rows[i]["temporal"] = r.temporal;
        rows[i]["temporal_parameter"] = r.temporalParameter;
        rows[i]["variation"] = r.variation;
        rows[i]["hw_accumulated"] = {{"coverage_tests", r.accumulatedCoverageTests},
                                     {"bytes", r.accumulatedBytes},
                                     {"table_bits", r.accumulatedTableBits}};
        rows[i]["temporal_rejected_pixels"] = r.temporalRejectedPixels;
    }
    j["rows"] = rows;
    nlohmann::json skipped = nlohmann::json::array();
    for (const SkippedCombination& s : result.skipped)
        skipped.push_back({{"scheme", s.scheme},
                           {"backend", s.backend},
                           {"filter", s.filter},
                           {"spp", s.spp},
                           {"planes", s.planes},
                           {"framebuffer", s.framebuffer},
                           {"reason", s.reason}});
    j["skipped"] = skipped;
    nlohmann::json references = nlohmann::json::array();
    for (std::size_t i = 0; i < result.references.size(); ++i) {
        const Reference& ref = result.references[i];
        const SweepResult::ReferenceCheck& check = result.referenceChecks[i];
        const bool random = ref.method == "random";
        const bool tables = ref.method == "jittered-tables";
        references.push_back(
            {{"filter", ref.filter},
             {"method", ref.method},
             {"pattern", ref.pattern},
             {"scheme", random ? "random" : ""},
             {"backend", random   ? "mask"
                         : tables ? "multipass"
                                  : "cpu"},
             {"spp", ref.spp},
             {"passes", ref.passes},
             {"pass_spp", ref.passSpp},
             {"seeds", ref.seeds},
             {"rmse_estimate", ref.rmseEstimate},
             {"lowpass_rmse_estimate", ref.lowpassRmseEstimate},
             {"smallest_rmse_judged", jsonNumber(check.smallestRmse)},
             {"smallest_lowpass_rmse_judged", jsonNumber(check.smallestLowpassRmse)},
             {"converged", check.converged},
             {"key", ref.key},
             {"cache_file", ref.cacheFile.string()},
             {"from_cache", ref.fromCache},
             {"render_ms", ref.renderMs},
             {"image", "images/" + referenceImageName(request.scene, ref.filter, ref.pattern)}});
    }
    j["references"] = references;
    return j;
}

nlohmann::json studyJson(const std::vector<const SweepResult*>& results,
                         const std::vector<SummaryRow>& summary) {
    if (results.size() == 1) {
        nlohmann::json j = resultsJson(*results.front(), results.front()->request);
        j["summary"] = summaryJson(summary);
        return j;
    }
    // Several scenes: the first scene's options with the scene list, and every scene's rows,
    // skipped combinations and references (each with its scene) in scene order.
    nlohmann::json j;
    std::vector<std::string> scenes;
    std::size_t messages = 0;
    nlohmann::json rows = nlohmann::json::array(), skipped = nlohmann::json::array(),
                   references = nlohmann::json::array(), kinds = nlohmann::json::array();
    for (const SweepResult* scene : results) {
        const SweepResult& result = *scene;
        nlohmann::json one = resultsJson(result, result.request);
        if (j.is_null()) j = one;
        scenes.push_back(result.request.scene);
        kinds.push_back(toString(result.kind));
        messages += result.validationMessages;
        for (auto& row : one["rows"]) rows.push_back(row);
        for (auto& s : one["skipped"]) {
            s["scene"] = sceneLabel(result.request.scene);
            skipped.push_back(s);
        }
        for (auto& r : one["references"]) {
            r["scene"] = sceneLabel(result.request.scene);
            references.push_back(r);
        }
        if (j["device"] == "") j["device"] = result.device;
    }
    j["options"].erase("scene");
    j["options"].erase("scene_kind");
    j["options"]["scenes"] = scenes;
    j["options"]["scene_kinds"] = kinds;
    j["validation_messages"] = messages;
    j["rows"] = rows;
    j["skipped"] = skipped;
    j["references"] = references;
    j["summary"] = summaryJson(summary);
    return j;
}

nlohmann::json summaryJson(const std::vector<SummaryRow>& summary) {
    nlohmann::json out = nlohmann::json::array();
    for (const SummaryRow& r : summary)
        out.push_back({{"pattern", r.pattern},
                       {"backend", r.backend},
                       {"filter", r.filter},
                       {"spp", r.spp},
                       {"tile", {r.tileWidth, r.tileHeight}},
                       {"subpixel_bits", r.subPixelBits},
                       {"models", r.models},
                       {"scenes", r.scenes},
                       {"geomean_rmse_ratio", jsonNumber(r.rmseRatio)},
                       {"geomean_lowpass_ratio", jsonNumber(r.lowpassRatio)},
                       {"geomean_peak_ratio", jsonNumber(r.peakRatio)},
                       {"worst_scene", r.worstScene},
                       {"worst_lowpass_ratio", jsonNumber(r.worstLowpassRatio)},
                       {"mean_rank", jsonNumber(r.meanRank)},
                       {"hw_table_bits", r.tableBits},
                       {"hw_coverage_tests_per_pixel", r.coverageTestsPerPixel}});
    return out;
}

} // namespace weave::compare
