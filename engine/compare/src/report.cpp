#include "weave/compare/report.hpp"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "report_format.hpp"
#include "report_html.hpp"

namespace weave::compare {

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

namespace {

const char* kResultFiles[] = {"results.csv",        "summary.csv",       "results.json",
                              "index.html",         "error_vs_time.png", "error_vs_cost.png",
                              "error_vs_frames.png"};

void writeText(const std::string& text, const std::filesystem::path& file) {
    std::ofstream out(file);
    out << text;
    if (!out) throw CompareError("cannot write " + file.string());
}

void plot(const std::filesystem::path& script, const std::filesystem::path& csv,
          const std::filesystem::path& png, const std::string& title) {
    const std::string command = shellQuote(plotInterpreter()) + " " + shellQuote(script.string()) +
                                " --csv " + shellQuote(csv.string()) + " --out " +
                                shellQuote(png.string()) + " --title " + shellQuote(title);
    const auto [status, output] = runCommand(command);
    if (status != 0 || !std::filesystem::exists(png))
        throw CompareError("the plot failed (" + command + "): " + output);
}

struct Scene {
    const SweepResult* result;
    const SweepRequest* request;
};

void writeScenes(const std::vector<Scene>& scenes, const std::filesystem::path& outDir,
                 const ReportOptions& options) {
    std::vector<const SweepResult*> results;
    for (const Scene& s : scenes) results.push_back(s.result);
    const std::filesystem::path images = outDir / "images";
    const std::vector<SummaryRow> summary = summarize(results);
    const bool study = scenes.size() > 1;
    std::ostringstream sections;
    for (const Scene& s : scenes)
        sections << sceneSectionHtml(*s.result, *s.request, images, options.plot && !study,
                                     study ? 2 : 1);

    const std::filesystem::path csvFinal = outDir / "results.csv",
                                summaryFinal = outDir / "summary.csv",
                                jsonFinal = outDir / "results.json",
                                plotFinal = outDir / "error_vs_time.png",
                                costFinal = outDir / "error_vs_cost.png",
                                htmlFinal = outDir / "index.html",
                                framesFinal = outDir / "error_vs_frames.png";
    std::ostringstream csv, summaryCsv;
    writeResultsCsv(results, csv);
    writeSummaryCsv(summary, summaryCsv);
    writeText(csv.str(), partial(csvFinal));
    writeText(summaryCsv.str(), partial(summaryFinal));
    writeText((study ? studyJson(results, summary)
                     : [&] {
                           nlohmann::json j = resultsJson(*scenes.front().result,
                                                          *scenes.front().request);
                           j["summary"] = summaryJson(summary);
                           return j;
                       }())
                      .dump(2) +
                  "\n",
              partial(jsonFinal));
    const SweepRequest& first = *scenes.front().request;
    const std::string size = std::to_string(first.width) + "x" + std::to_string(first.height);
    std::string label;
    for (const Scene& s : scenes)
        label += (label.empty() ? "" : ", ") + sceneLabel(s.request->scene);
    const bool costPlot = options.plot && !summary.empty();
    bool overFrames = false; // the sweep over frames: error against frames and accumulated cost
    for (const SweepResult* r : results)
        for (const SweepRow& row : r->rows) overFrames = overFrames || row.overFrames;
    const bool framesPlot = options.plot && overFrames;
    if (options.plot)
        plot(plotScript(), partial(csvFinal), partial(plotFinal),
             label + ", " + size + ", " + scenes.front().result->device);
    if (costPlot)
        plot(summaryPlotScript(), partial(summaryFinal), partial(costFinal),
             std::to_string(scenes.size()) + " scene" + (study ? "s" : "") + " (" + label + "), " +
                 size);

    if (framesPlot)
        plot(temporalPlotScript(), partial(csvFinal), partial(framesFinal), label + ", " + size);

    std::ostringstream html;
    html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>weave compare: "
         << htmlEscape(label) << "</title>\n<style>"
         << "body{font-family:sans-serif;margin:1em}table{border-collapse:collapse}"
            "td,th{border:1px solid #ccc;padding:3px 6px;font-size:13px;vertical-align:top}"
            "table.images img{image-rendering:pixelated;max-width:256px}"
            ".bad{color:#b00;font-weight:bold}</style></head><body>\n";
    if (study)
        html << "<h1>weave study: " << scenes.size() << " scenes, " << size
             << "</h1>\n<p>Device: " << htmlEscape(scenes.front().result->device) << ".</p>\n";
    if (!summary.empty()) html << summaryHtml(summary, costPlot);
    if (framesPlot)
        html << "<h2>Error over frames</h2>\n<p>Each sequence's error after each frame count, "
                "against "
                "the frames and against the coverage tests per pixel summed over them.</p>\n"
                "<img src=\"error_vs_frames.png\">\n";
    if (study && options.plot)
        html << "<h2>Error against time</h2>\n<img src=\"error_vs_time.png\">\n";
    html << sections.str() << "</body></html>\n";
    writeText(html.str(), partial(htmlFinal));
    std::filesystem::rename(partial(jsonFinal), jsonFinal);
    if (options.plot) std::filesystem::rename(partial(plotFinal), plotFinal);
    if (costPlot) std::filesystem::rename(partial(costFinal), costFinal);
    if (framesPlot) std::filesystem::rename(partial(framesFinal), framesFinal);
    std::filesystem::rename(partial(htmlFinal), htmlFinal);
    std::filesystem::rename(partial(summaryFinal), summaryFinal);
    std::filesystem::rename(partial(csvFinal),
                            csvFinal); // last: its presence means the run finished
}

} // namespace

std::filesystem::path plotScript() {
    if (const char* env = std::getenv("WEAVE_PLOT_COMPARE"); env && *env) return env;
    return std::filesystem::path(WEAVE_SOURCE_DIR) / "tools" / "plot_compare.py";
}

std::filesystem::path summaryPlotScript() {
    if (const char* env = std::getenv("WEAVE_PLOT_SUMMARY"); env && *env) return env;
    return std::filesystem::path(WEAVE_SOURCE_DIR) / "tools" / "plot_summary.py";
}

std::filesystem::path temporalPlotScript() {
    if (const char* env = std::getenv("WEAVE_PLOT_TEMPORAL"); env && *env) return env;
    return std::filesystem::path(WEAVE_SOURCE_DIR) / "tools" / "plot_temporal.py";
}

std::string plotInterpreter() {
    if (const char* env = std::getenv("WEAVE_PYTHON"); env && *env) return env;
    return "/usr/bin/python3";
}

void checkPlotting() {
    for (const std::filesystem::path& script :
         {plotScript(), summaryPlotScript(), temporalPlotScript()})
        if (!std::filesystem::is_regular_file(script))
            throw CompareError("the plot script " + script.string() +
                               " is missing (set WEAVE_PLOT_COMPARE, WEAVE_PLOT_SUMMARY and "
                               "WEAVE_PLOT_TEMPORAL, or "
                               "pass --no-plot)");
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
    const SweepRequest& asRun = result.request.scene.empty() ? request : result.request;
    writeScenes({{&result, &asRun}}, outDir, options);
}

void writeStudyReport(const std::vector<SweepResult>& results, const std::filesystem::path& outDir,
                      const ReportOptions& options) {
    if (results.empty()) throw CompareError("a study report needs at least one scene");
    std::vector<Scene> scenes;
    for (const SweepResult& r : results) scenes.push_back({&r, &r.request});
    writeScenes(scenes, outDir, options);
}

} // namespace weave::compare
