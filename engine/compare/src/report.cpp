#include "weave/compare/report.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>

#include "insets.hpp"
#include "weave/io/image_io.hpp"

namespace weave::compare {

namespace {

std::string number(double value) {
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    if (std::isnan(value)) return "nan";
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", value);
    return text;
}

std::string timing(double ms) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4f", ms);
    return text;
}

// JSON has no infinity: +inf PSNR (an exact match) is written as null.
nlohmann::json jsonNumber(double value) {
    return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

std::string csvField(const std::string& text) {
    if (text.find_first_of(",\"\n") == std::string::npos) return text;
    std::string quoted = "\"";
    for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

std::string shellQuote(const std::string& text) {
    std::string quoted = "'";
    for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

// Runs a shell command, returns (exit status, stdout + stderr).
std::pair<int, std::string> runCommand(const std::string& command) {
    std::string output;
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    if (!pipe) return {-1, "cannot start: " + command};
    std::array<char, 4096> buffer;
    while (const std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe))
        output.append(buffer.data(), n);
    const int status = pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

std::string htmlEscape(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '&': out += "&amp;"; break;
        case '"': out += "&quot;"; break;
        default: out += c;
        }
    }
    return out;
}

std::string pngName(const std::string& exrName) {
    return exrName.substr(0, exrName.size() - 4) + ".png";
}

void commit(const std::filesystem::path& temporary, const std::filesystem::path& final) {
    std::filesystem::rename(temporary, final);
}

std::filesystem::path partial(const std::filesystem::path& final) {
    return final.parent_path() / (".partial-" + final.filename().string());
}

const char* kResultFiles[] = {"results.csv", "results.json", "error_vs_time.png", "index.html"};

// What a reference is, in words, for labels.
std::string describeReference(const Reference& ref) {
    if (ref.method == "wheel-exact")
        return "exact time integral, " + std::to_string(ref.spp) + " stratified points per pixel";
    if (ref.method == "volume-rays") return "CPU ray integral at the rays of " + ref.pattern;
    if (ref.method == "jittered-tables")
        return "jittered, " + std::to_string(ref.spp) + " spp in " + std::to_string(ref.passes) +
               " independent tables of " + std::to_string(ref.passSpp);
    return "random, " + std::to_string(ref.spp) + " spp";
}

} // namespace

const std::vector<std::string>& timingColumns() {
    static const std::vector<std::string> columns{"raster_ms", "resolve_ms", "total_ms", "wall_ms"};
    return columns;
}

void writeResultsCsv(const SweepResult& result, std::ostream& out) {
    out << "scene,scheme,pattern,backend,filter,spp,width,height,raster_ms,resolve_ms,total_ms,"
           "wall_ms,rmse,psnr,ssim,lowpass_rmse,spectrum_peak_ratio,rmse_std,lowpass_rmse_std,"
           "seeds,modelled_samples_shaded,hw_primitives,hw_coverage_tests,hw_samples_shaded,"
           "hw_resolve_bytes,hw_table_bits,nan_samples,image,planes,framebuffer\n";
    for (const SweepRow& r : result.rows) {
        const render::HardwareCost& hw = r.hardwareCost; // hw_samples_shaded empty: not counted
        out << csvField(r.scene) << "," << r.scheme << "," << csvField(r.pattern) << ","
            << r.backend << "," << r.filter << "," << r.spp << "," << r.width << "," << r.height
            << "," << timing(r.rasterMs) << "," << timing(r.resolveMs) << "," << timing(r.totalMs)
            << "," << timing(r.wallMs) << "," << number(r.metrics.rmse) << ","
            << number(r.metrics.psnr) << "," << number(r.metrics.ssim) << ","
            << number(r.metrics.lowpassRmse) << "," << number(r.metrics.spectrumPeakRatio) << ","
            << number(r.rmseStd) << "," << number(r.lowpassRmseStd) << "," << r.seeds << ","
            << r.modelledSamplesShaded << "," << hw.primitives << "," << hw.coverageTests << ","
            << (hw.samplesShaded ? std::to_string(*hw.samplesShaded) : "") << ","
            << hw.resolveBytes() << "," << hw.tableBits << "," << r.nanSamples << ","
            << csvField(r.image) << "," << r.planes << "," << r.framebuffer << "\n";
    }
}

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
    for (render::FramebufferFormat f : request.framebuffers) framebuffers.push_back(render::toString(f));
    for (Scheme s : request.schemes) schemes.push_back(toString(s));
    for (render::BackendKind b : request.backends) backends.push_back(render::toString(b));
    for (const resolve::Filter& f : request.filters) filters.push_back(f.name());
    j["options"] = {{"scene", request.scene},   {"schemes", schemes},
                    {"backends", backends},     {"spp", request.spp},
                    {"filters", filters},       {"width", request.width},
                    {"height", request.height}, {"seeds", request.seeds},
                    {"repeat", request.repeat}, {"warmup", request.warmup},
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
                        {"framebuffer", r.framebuffer}});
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
        references.push_back({{"filter", ref.filter},
                              {"method", ref.method},
                              {"pattern", ref.pattern},
                              {"scheme", random ? "random" : ""},
                              {"backend", random ? "mask" : tables ? "multipass" : "cpu"},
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

std::filesystem::path plotScript() {
    if (const char* env = std::getenv("WEAVE_PLOT_COMPARE"); env && *env) return env;
    return std::filesystem::path(WEAVE_SOURCE_DIR) / "tools" / "plot_compare.py";
}

std::string plotInterpreter() {
    if (const char* env = std::getenv("WEAVE_PYTHON"); env && *env) return env;
    return "/usr/bin/python3";
}

void checkPlotting() {
    const std::filesystem::path script = plotScript();
    if (!std::filesystem::is_regular_file(script))
        throw CompareError("the plot script " + script.string() +
                           " is missing (set WEAVE_PLOT_COMPARE, or pass --no-plot)");
    const auto [status, output] =
        runCommand(shellQuote(plotInterpreter()) + " -c 'import matplotlib'");
    if (status != 0)
        throw CompareError("cannot plot: " + plotInterpreter() +
                           " with matplotlib is unavailable (set WEAVE_PYTHON, or pass "
                           "--no-plot): " +
                           output.substr(0, output.find('\n')));
}

void prepareOutputDir(const std::filesystem::path& outDir) {
    std::error_code ec;
    std::filesystem::create_directories(outDir / "images", ec);
    if (ec) throw CompareError("--out: cannot create '" + outDir.string() + "': " + ec.message());
    const std::filesystem::path probe = outDir / ".weave-write-test";
    {
        std::ofstream out(probe);
        out << "probe\n";
        if (!out) throw CompareError("--out: cannot write in '" + outDir.string() + "'");
    }
    std::filesystem::remove(probe, ec);
    for (const char* name : kResultFiles) {
        std::filesystem::remove(outDir / name, ec);
        if (ec)
            throw CompareError("--out: cannot remove the old " + (outDir / name).string() + ": " +
                               ec.message());
    }
}

void writeReport(const SweepResult& result, const SweepRequest& request,
                 const std::filesystem::path& outDir, const ReportOptions& options) {
    const std::filesystem::path images = outDir / "images";
    // PNG copies, error maps and insets of every image, grouped by (filter, spp, and for
    // volumes framebuffer and planes).
    using GroupKey = std::tuple<std::string, int, std::string, int>;
    std::map<GroupKey, std::vector<const SweepRow*>> groups;
    for (const SweepRow& row : result.rows)
        groups[{row.filter, row.spp, row.framebuffer, row.planes}].push_back(&row);
    const auto referenceOf = [&](const SweepRow& row) -> const Reference& {
        for (const Reference& ref : result.references)
            if (ref.filter == row.filter && (ref.pattern.empty() || ref.pattern == row.pattern))
                return ref;
        throw CompareError("no reference for the " + row.filter + " row " + row.image);
    };
    for (const Reference& ref : result.references)
        io::writePng(ref.image,
                     (images / pngName(referenceImageName(request.scene, ref.filter, ref.pattern))).string());
    std::ostringstream sections;
    for (const auto& [key, rows] : groups) {
        // The group's references (volumes: one per table), in the order of their rows.
        std::vector<const Reference*> groupReferences;
        for (const SweepRow* row : rows)
            if (std::find(groupReferences.begin(), groupReferences.end(), &referenceOf(*row)) ==
                groupReferences.end())
                groupReferences.push_back(&referenceOf(*row));
        const Reference& ref = *groupReferences.front();
        std::vector<const io::Image*> imagesOfGroup;
        for (const SweepRow* row : rows) imagesOfGroup.push_back(&row->rendered);
        const InsetPlan plan = planInsets(imagesOfGroup, ref.image);
        const auto& [filterName, spp, framebuffer, planes] = key;
        sections << "<h2>" << htmlEscape(filterName) << ", " << spp << " spp"
                 << (planes > 0 ? ", " + std::to_string(planes) + " planes, " + framebuffer : "")
                 << "</h2>\n"
                 << "<p>Insets (x" << plan.zoom << ", nearest neighbour) are the regions of "
                 << plan.size << "x" << plan.size
                 << " px with the largest summed luminance error over this group; error maps "
                    "show |error| with white at "
                 << number(plan.errorScale) << ".</p>\n<table class=\"images\"><tr><th>"
                 << "image</th><th>full</th><th>error</th>";
        for (std::size_t i = 0; i < plan.regions.size(); ++i)
            sections << "<th>inset " << i + 1 << " (" << plan.regions[i].x << ", "
                     << plan.regions[i].y << ")</th>";
        sections << "</tr>\n";
        const auto addRow = [&](const std::string& label, const io::Image& image,
                                const std::string& exrName, const Reference* judgedBy) {
            const std::string base = exrName.substr(0, exrName.size() - 4);
            io::writePng(image, (images / (base + ".png")).string());
            sections << "<tr><td>" << label << "</td><td><img src=\"images/" << base
                     << ".png\"></td><td>";
            if (judgedBy) {
                writeErrorMap(image, judgedBy->image, plan.errorScale,
                              (images / (base + ".error.png")).string());
                sections << "<img src=\"images/" << base << ".error.png\">";
            }
            sections << "</td>";
            for (std::size_t i = 0; i < plan.regions.size(); ++i) {
                const std::string inset = base + ".inset" + std::to_string(i + 1) + ".png";
                writeInset(image, plan.regions[i], plan.size, plan.zoom,
                           (images / inset).string());
                sections << "<td><img src=\"images/" << inset << "\"></td>";
            }
            sections << "</tr>\n";
        };
        for (const Reference* r : groupReferences)
            addRow("reference (" + htmlEscape(describeReference(*r)) + ")", r->image,
                   referenceImageName(request.scene, r->filter, r->pattern), nullptr);
        for (const SweepRow* row : rows) {
            const std::string exrName = row->image.substr(std::string("images/").size());
            addRow(htmlEscape(row->scheme + " / " + row->backend) + "<br><small>" +
                       htmlEscape(row->pattern) + ", RMSE " + number(row->metrics.rmse) +
                       ", low-pass " + number(row->metrics.lowpassRmse) + ", " +
                       timing(row->totalMs) + " ms</small>",
                   row->rendered, exrName, &referenceOf(*row));
        }
        sections << "</table>\n";
    }

    const std::filesystem::path csvFinal = outDir / "results.csv", jsonFinal = outDir / "results.json",
                                plotFinal = outDir / "error_vs_time.png",
                                htmlFinal = outDir / "index.html";
    {
        std::ofstream csv(partial(csvFinal));
        writeResultsCsv(result, csv);
        if (!csv) throw CompareError("cannot write " + partial(csvFinal).string());
    }
    const nlohmann::json json = resultsJson(result, request);
    {
        std::ofstream out(partial(jsonFinal));
        out << json.dump(2) << "\n";
        if (!out) throw CompareError("cannot write " + partial(jsonFinal).string());
    }
    if (options.plot) {
        const std::string command = shellQuote(plotInterpreter()) + " " +
                                    shellQuote(plotScript().string()) + " --csv " +
                                    shellQuote(partial(csvFinal).string()) + " --out " +
                                    shellQuote(partial(plotFinal).string()) + " --title " +
                                    shellQuote(sceneLabel(request.scene) + ", " +
                                               std::to_string(request.width) + "x" +
                                               std::to_string(request.height) + ", " +
                                               result.device);
        const auto [status, output] = runCommand(command);
        if (status != 0 || !std::filesystem::exists(partial(plotFinal)))
            throw CompareError("the plot failed (" + command + "): " + output);
    }

    std::ostringstream html;
    html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>weave compare: "
         << htmlEscape(sceneLabel(request.scene)) << "</title>\n<style>"
         << "body{font-family:sans-serif;margin:1em}table{border-collapse:collapse}"
            "td,th{border:1px solid #ccc;padding:3px 6px;font-size:13px;vertical-align:top}"
            "table.images img{image-rendering:pixelated;max-width:256px}"
            ".bad{color:#b00;font-weight:bold}</style></head><body>\n"
         << "<h1>weave compare: " << htmlEscape(sceneLabel(request.scene)) << ", "
         << request.width << "x" << request.height << "</h1>\n<p>Device: "
         << htmlEscape(result.device) << ". Errors against "
         << (result.kind == SceneKind::Moving
                 ? "the exact time integral of the wheels, filtered over stratified points. "
                 : result.kind == SceneKind::Volume
                       ? "the CPU ray integral in double precision at each table's own rays, "
                         "resolved with the same filter: what remains is the slicing's error "
                         "(depth aliasing, quantisation). "
                   : result.kind == SceneKind::Lens || result.kind == SceneKind::Lit
                       ? "the mean of many independent 1x1 tables of jittered samples (position "
                         "and lens or light point stratified in every pixel, a new seed per "
                         "table) through multipass. "
                       : "a reference of uncorrelated stratified samples (random scheme, mask "
                         "backend). ")
         << "Low-pass RMSE blurs both images "
            "with a Gaussian of sigma 1.5 px first: structured aliasing survives it, fine noise "
            "does not. Times are GPU timestamps (median).</p>\n";
    html << "<h2>References</h2>\n<table><tr><th>filter</th><th>method</th><th>spp</th><th>passes</th>"
            "<th>error estimate (RMSE)</th><th>smallest RMSE judged</th><th>low-pass estimate"
            "</th><th>smallest low-pass judged</th><th>converged</th><th>cache</th></tr>\n";
    for (std::size_t i = 0; i < result.references.size(); ++i) {
        const Reference& ref = result.references[i];
        const SweepResult::ReferenceCheck& check = result.referenceChecks[i];
        html << "<tr><td>" << htmlEscape(ref.filter) << "</td><td>" << htmlEscape(describeReference(ref))
             << "</td><td>" << ref.spp << "</td><td>"
             << ref.passes << "</td><td>" << number(ref.rmseEstimate) << "</td><td>"
             << number(check.smallestRmse) << "</td><td>" << number(ref.lowpassRmseEstimate)
             << "</td><td>" << number(check.smallestLowpassRmse) << "</td><td"
             << (check.converged ? ">yes" : " class=\"bad\">NO: the reference is not 10x "
                                           "better than what it judges")
             << "</td><td>" << (ref.fromCache ? "loaded" : "rendered") << "</td></tr>\n";
    }
    html << "</table>\n";
    if (options.plot) html << "<h2>Error against time</h2>\n<img src=\"error_vs_time.png\">\n";
    html << "<h2>Results</h2>\n<table><tr>";
    std::istringstream csvText([&] {
        std::ostringstream s;
        writeResultsCsv(result, s);
        return s.str();
    }());
    std::string line;
    bool header = true;
    while (std::getline(csvText, line)) {
        if (!header) html << "<tr>";
        std::string cell;
        std::istringstream cells(line);
        while (std::getline(cells, cell, ','))
            html << (header ? "<th>" : "<td>") << htmlEscape(cell) << (header ? "</th>" : "</td>");
        html << "</tr>\n";
        header = false;
    }
    html << "</table>\n";
    if (!result.skipped.empty()) {
        html << "<h2>Skipped combinations</h2>\n<table><tr><th>scheme</th><th>backend</th>"
                "<th>filter</th><th>spp</th><th>planes</th><th>framebuffer</th><th>reason</th></tr>\n";
        for (const SkippedCombination& s : result.skipped)
            html << "<tr><td>" << htmlEscape(s.scheme) << "</td><td>" << htmlEscape(s.backend)
                 << "</td><td>" << htmlEscape(s.filter) << "</td><td>" << s.spp << "</td><td>"
                 << (s.planes > 0 ? std::to_string(s.planes) : "") << "</td><td>"
                 << htmlEscape(s.framebuffer) << "</td><td>"
                 << htmlEscape(s.reason) << "</td></tr>\n";
        html << "</table>\n";
    }
    html << "<h1>Images</h1>\n" << sections.str() << "</body></html>\n";
    {
        std::ofstream out(partial(htmlFinal));
        out << html.str();
        if (!out) throw CompareError("cannot write " + partial(htmlFinal).string());
    }
    commit(partial(jsonFinal), jsonFinal);
    if (options.plot) commit(partial(plotFinal), plotFinal);
    commit(partial(htmlFinal), htmlFinal);
    commit(partial(csvFinal), csvFinal); // last: its presence means the run finished
}

} // namespace weave::compare
