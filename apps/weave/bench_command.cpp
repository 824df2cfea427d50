// weave bench: timings of backends side by side, with ratios against ssaa.
#include <algorithm>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli_util.hpp"
#include "commands.hpp"
#include "weave/measure/bench.hpp"
#include "weave/measure/temporal_bench.hpp"

namespace weave::cli {

namespace {

struct BenchFlags {
    std::string scenes = "fence";
    std::string backends = "mask,grids,ssaa";
    std::string spp = "4,16";
    std::string patterns; // "": the default table per spp
    std::string shadingCosts = "cheap,expensive";
    std::string maskResolves = "auto";
    std::string size = "1024x1024";
    int repeat = 5;
    int warmup = 1;
    int rounds = 1;
    std::string csv;
    std::string device;
    bool validate = false;
    std::string temporal; // "": the bench matrix; else the temporal passes' share of a frame
    int temporalWindow = 16;
    float emaAlpha = 0.1f;
};

// --temporal: the modes with their parameters, validated (UsageError naming the flag).
std::vector<temporal::TemporalOptions> temporalModes(const BenchFlags& f,
                                                     const std::vector<std::string>& names) {
    std::vector<temporal::TemporalOptions> modes;
    for (const std::string& name : names) {
        temporal::TemporalOptions m;
        try {
            m = {temporal::parseTemporalMode(name), f.temporalWindow, f.emaAlpha};
            temporal::validate(m);
        } catch (const std::exception& e) {
            throw UsageError(std::string("--temporal: ") + e.what());
        }
        modes.push_back(m);
    }
    return modes;
}

std::vector<std::string> splitList(const std::string& flag, const std::string& text) {
    std::vector<std::string> items;
    std::stringstream stream(text);
    std::string item;
    while (std::getline(stream, item, ','))
        if (!item.empty()) items.push_back(item);
    if (items.empty())
        throw UsageError(flag + ": expected a comma-separated list, got '" + text + "'");
    return items;
}

void runBenchCommand(const BenchFlags& f) {
    measure::BenchRequest request;
    request.scenes = splitList("--scenes", f.scenes);
    request.backends.clear();
    for (const auto& name : splitList("--backends", f.backends)) {
        try {
            request.backends.push_back(render::parseBackend(name));
        } catch (const std::exception& e) {
            throw UsageError(std::string("--backends: ") + e.what());
        }
    }
    request.spp.clear();
    for (const auto& item : splitList("--spp", f.spp)) {
        int value = 0;
        try {
            std::size_t used = 0;
            value = std::stoi(item, &used);
            if (used != item.size()) value = 0;
        } catch (const std::exception&) {
        }
        if (value < 1 || value > 1024)
            throw UsageError("--spp: '" + item + "' must be a whole number between 1 and 1024");
        request.spp.push_back(value);
    }
    if (!f.patterns.empty()) {
        for (const auto& item : splitList("--patterns", f.patterns)) {
            render::TableRequest table = render::requestTable(item); // names or files
            if (!table.hasTable())
                throw UsageError("--patterns: '" + item +
                                 "' is not a table (random is a scheme of "
                                 "`weave render` and `weave compare`)");
            request.patterns.push_back(std::move(table));
        }
    }
    request.shadingCosts.clear();
    for (const auto& name : splitList("--shading-cost", f.shadingCosts)) {
        if (name == "cheap")
            request.shadingCosts.push_back(render::ShadingCost::Cheap);
        else if (name == "expensive")
            request.shadingCosts.push_back(render::ShadingCost::Expensive);
        else
            throw UsageError("--shading-cost: '" + name + "' (expected cheap or expensive)");
    }
    request.maskResolves.clear();
    for (const auto& name : splitList("--mask-resolve", f.maskResolves)) {
        if (name == "auto")
            request.maskResolves.push_back(render::MaskResolve::Auto);
        else if (name == "sample-buffer")
            request.maskResolves.push_back(render::MaskResolve::SampleBuffer);
        else
            throw UsageError("--mask-resolve: '" + name + "' (expected auto or sample-buffer)");
    }
    request.sizes.clear();
    for (const auto& item : splitList("--size", f.size)) {
        const Size2 size = parseSize("--size", item, 16384);
        request.sizes.emplace_back(size.width, size.height);
    }
    if (f.repeat < 1 || f.repeat > 1000) throw UsageError("--repeat: must be between 1 and 1000");
    if (f.warmup < 0 || f.warmup > 100) throw UsageError("--warmup: must be between 0 and 100");
    if (f.rounds < 1 || f.rounds > 100) throw UsageError("--rounds: must be between 1 and 100");
    request.repeat = f.repeat;
    request.warmup = f.warmup;
    request.rounds = f.rounds;
    request.context.device = f.device;
    request.context.validation = f.validate;
    request.context = vulkan::withEnvironment(request.context);
    if (!f.csv.empty()) prepareOutputFile("--csv", f.csv);

    if (!f.temporal.empty()) {
        const auto rows = measure::runTemporalBench(
            request, temporalModes(f, splitList("--temporal", f.temporal)),
            [](const measure::TemporalBenchRow& row) {
                std::cerr << "weave bench: " << row.scene << " " << row.width << "x" << row.height
                          << " " << row.backend << " " << row.spp << " spp " << row.temporal << ": "
                          << row.temporalMs << " of " << row.frameMs << " ms\n";
                if (row.validationMessages > 0)
                    std::cerr << "weave bench: " << row.validationMessages
                              << " validation message(s):\n"
                              << row.validationSummary << "\n";
            });
        measure::writeTemporalBenchTable(rows, std::cout);
        if (!f.csv.empty()) {
            std::ofstream out(f.csv);
            measure::writeTemporalBenchCsv(rows, out);
            if (!out) throw UsageError("--csv: cannot write '" + f.csv + "'");
        }
        return;
    }
    const auto rows = measure::runBench(request, [](const measure::BenchRow& row) {
        std::cerr << "weave bench: " << row.scene << " " << row.width << "x" << row.height << " "
                  << row.backend << " " << row.pattern << " " << row.spp << " spp "
                  << row.shadingCost << ": " << row.totalMs << " ms\n";
    });
    std::vector<std::string> printed;
    for (const measure::BenchRow& row : rows)
        for (const std::string& line : row.diagnostics)
            if (std::find(printed.begin(), printed.end(), line) == printed.end()) {
                std::cerr << "weave bench: " << line << "\n";
                printed.push_back(line);
            }
    measure::writeBenchTable(rows, std::cout);
    if (!f.csv.empty()) {
        std::ofstream out(f.csv);
        measure::writeBenchCsv(rows, out);
        if (!out) throw UsageError("--csv: cannot write '" + f.csv + "'");
        std::cerr << "weave bench: wrote " << f.csv << "\n";
    }
}

} // namespace

void addBenchCommand(CLI::App& app, Actions& actions) {
    auto flags = std::make_shared<BenchFlags>();
    CLI::App* cmd = app.add_subcommand(
        "bench", "Time backends side by side (GPU timestamps), with ratios against ssaa");
    cmd->add_option("--scenes", flags->scenes, "Comma-separated scenes (names or files)")
        ->capture_default_str();
    cmd->add_option("--backends", flags->backends, "Comma-separated backends")
        ->capture_default_str();
    cmd->add_option("--spp", flags->spp, "Comma-separated samples per pixel")
        ->capture_default_str();
    cmd->add_option("--patterns", flags->patterns,
                    "Comma-separated tables (shipped names or files) for mask, grids and "
                    "multipass, each at its own spp (default: the shipped table per --spp, "
                    "which then applies to ssaa and msaa only)");
    cmd->add_option("--shading-cost", flags->shadingCosts, "cheap,expensive")
        ->capture_default_str();
    cmd->add_option(
           "--mask-resolve", flags->maskResolves,
           "mask: auto (in the shade pass where the filter allows), sample-buffer, or both")
        ->capture_default_str();
    cmd->add_option("--size", flags->size, "Comma-separated image sizes WxH")
        ->capture_default_str();
    cmd->add_option("--repeat", flags->repeat, "Timed frames per configuration")
        ->capture_default_str();
    cmd->add_option("--warmup", flags->warmup, "Untimed frames first")->capture_default_str();
    cmd->add_option("--rounds", flags->rounds, "Passes over the whole matrix")
        ->capture_default_str();
    cmd->add_option("--csv", flags->csv, "Also write the rows as CSV");
    cmd->add_option(
        "--temporal", flags->temporal,
        "Instead of the matrix: the temporal resolve's share of each frame, modes none, mean, "
        "ema (comma-separated), each pass timed in the frame's own command buffer");
    cmd->add_option("--temporal-window", flags->temporalWindow, "--temporal mean's window")
        ->capture_default_str();
    cmd->add_option("--ema-alpha", flags->emaAlpha, "--temporal ema's alpha")
        ->capture_default_str();
    cmd->add_option("--device", flags->device, "Vulkan device by name substring");
    cmd->add_flag("--validate", flags->validate, "Khronos validation layer on");
    actions.emplace_back(cmd, [flags] { runBenchCommand(*flags); });
}

} // namespace weave::cli
