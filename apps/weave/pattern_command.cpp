// weave pattern generate | info | spectrum: the fixed tables of the modelled hardware.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "cli_util.hpp"
#include "commands.hpp"
#include "weave/io/image_io.hpp"
#include "weave/samplepatterns/analysis.hpp"
#include "weave/samplepatterns/generator.hpp"
#include "weave/samplepatterns/standard_tables.hpp"
#include "weave/samplepatterns/table_io.hpp"
#include "weave/samplepatterns/table_report.hpp"

namespace weave::cli {

namespace {

struct GenerateOptions {
    std::string tile = "1x1";
    int spp = 1;
    std::string method = "bluenoise";
    std::string dims = "xy";
    std::uint64_t seed = 1;
    bool stratified = false;
    int subPixelBits = -1; // -1: the default, 4 bits (finer above 64 spp)
    std::string name;
    std::string output;
};

struct SpectrumOptions {
    std::string table;
    int periods = 0; // 0: the default region
    double maxFrequency = 0;
    std::string output;
    std::string csv;
};

void runGenerate(const GenerateOptions& o) {
    sp::GeneratorOptions g;
    const Size2 tile = parseSize("--tile", o.tile, sp::InterleavedTable::kMaxTileSize);
    g.tileWidth = tile.width;
    g.tileHeight = tile.height;
    if (o.spp < 1) throw UsageError("--spp: " + std::to_string(o.spp) + " must be at least 1");
    g.spp = o.spp;
    g.method = sp::parseMethod(o.method);
    g.dims = sp::DimSet::parse(o.dims);
    g.seed = o.seed;
    g.stratified = o.stratified;
    if (o.subPixelBits != -1) {
        if (o.subPixelBits < 0 || o.subPixelBits > sp::InterleavedTable::kMaxSubPixelBits)
            throw UsageError("--subpixel-bits: " + std::to_string(o.subPixelBits) +
                             " must be between 0 and " +
                             std::to_string(sp::InterleavedTable::kMaxSubPixelBits));
        g.subPixelBits = o.subPixelBits;
    }
    g.name = o.name;
    prepareOutputFile("-o", o.output);
    const sp::InterleavedTable table = sp::generateTable(g);
    sp::validate(table, "generated table");
    sp::writeTableFile(table, o.output);
    std::fprintf(stderr, "weave: wrote %s (%zu samples, tile %dx%d, subPixelBits %d)\n",
                 o.output.c_str(), table.sampleCount(), table.tileWidth, table.tileHeight,
                 table.subPixelBits);
}

void runInfo(const std::string& tableName) {
    const sp::InterleavedTable table = sp::loadTable(tableName);
    std::cout << sp::describeTable(table).dump(2) << "\n";
}

void runSpectrum(const SpectrumOptions& o) {
    const sp::InterleavedTable table = sp::loadTable(o.table);
    if (o.periods < 0) throw UsageError("--periods: must be at least 1");
    if (o.maxFrequency < 0) throw UsageError("--max-frequency: must be positive");
    prepareOutputFile("-o", o.output);
    sp::SpectrumView view;
    if (o.periods > 0) view.periods = o.periods;
    if (o.maxFrequency > 0) view.maxFrequency = o.maxFrequency;
    const sp::Periodogram periodogram = sp::screenPeriodogram(table, view);
    const sp::GrayImage picture =
        sp::renderLogPeriodogram(periodogram, sp::spectrumDotRadius(table, periodogram));
    io::writePng8(picture.pixels, picture.width, picture.height, 1, o.output);
    if (!o.csv.empty()) {
        prepareOutputFile("--csv", o.csv);
        std::ofstream csv(o.csv);
        csv << "frequency,power,anisotropy_db\n";
        for (const sp::RapsBin& bin : sp::radialPowerSpectrum(periodogram))
            csv << bin.frequency << "," << bin.power << "," << bin.anisotropyDb << "\n";
        if (!csv) throw UsageError("--csv: cannot write '" + o.csv + "'");
    }
    std::fprintf(stderr, "weave: wrote %s (peak %.3g over %d px region)\n", o.output.c_str(),
                 sp::peakPower(periodogram), periodogram.regionPixels);
}

void runStandard(const std::string& name, const std::string& output) {
    if (name != "msaa4-standard")
        throw UsageError("pattern standard: unknown standard table '" + name +
                         "' (expected msaa4-standard)");
    prepareOutputFile("-o", output);
    sp::writeTableFile(sp::msaa4StandardTable(), output);
}

} // namespace

void addPatternCommand(CLI::App& app, Actions& actions) {
    CLI::App* pattern =
        app.add_subcommand("pattern", "Generate and analyse interleaved sample tables");

    auto generate = std::make_shared<GenerateOptions>();
    CLI::App* gen = pattern->add_subcommand("generate", "Generate a table and write it as JSON");
    gen->add_option("--tile", generate->tile, "Tile size WxH in pixels")->capture_default_str();
    gen->add_option("--spp", generate->spp, "Samples per pixel (N = spp * Tw * Th)")
        ->capture_default_str();
    gen->add_option("--method", generate->method, "bluenoise | jitter | halton | random | regular")
        ->capture_default_str();
    gen->add_option("--dims", generate->dims, "xy[,t][,lens][,light][,slice]")
        ->capture_default_str();
    gen->add_option("--seed", generate->seed, "Random seed")->capture_default_str();
    gen->add_flag("--stratified", generate->stratified, "Exactly spp samples in every pixel");
    gen->add_option("--subpixel-bits", generate->subPixelBits,
                    "Lattice 1/2^B pixel (default: 4, the hardware's 1/16 px; above 64 spp "
                    "the coarsest with 2^B >= 2 sqrt(spp))");
    gen->add_option("--name", generate->name, "Table name to record (default: derived)");
    gen->add_option("-o,--output", generate->output, "Output TABLE.json")->required();
    actions.emplace_back(gen, [generate] { runGenerate(*generate); });

    auto infoTable = std::make_shared<std::string>();
    CLI::App* info = pattern->add_subcommand("info", "Print a table's statistics as JSON");
    info->add_option("table", *infoTable, "Shipped table name or TABLE.json")->required();
    actions.emplace_back(info, [infoTable] { runInfo(*infoTable); });

    auto spectrum = std::make_shared<SpectrumOptions>();
    CLI::App* spec = pattern->add_subcommand(
        "spectrum", "Periodogram of the table tiled over the screen (the paper's Figure 1)");
    spec->add_option("table", spectrum->table, "Shipped table name or TABLE.json")->required();
    spec->add_option("--periods", spectrum->periods,
                     "Region side in units of lcm(Tw, Th) (default: the region nearest 64 px)");
    spec->add_option("--max-frequency", spectrum->maxFrequency,
                     "Highest frequency shown, cycles per pixel");
    spec->add_option("-o,--output", spectrum->output, "Output spectrum.png")->required();
    spec->add_option("--csv", spectrum->csv, "Also write the radially averaged power spectrum");
    actions.emplace_back(spec, [spectrum] { runSpectrum(*spectrum); });

    auto standard = std::make_shared<std::pair<std::string, std::string>>();
    CLI::App* fixed = pattern->add_subcommand("standard", "Write a table fixed by a standard");
    fixed->add_option("name", standard->first, "msaa4-standard (Vulkan's 4x locations)")
        ->required();
    fixed->add_option("-o,--output", standard->second, "Output TABLE.json")->required();
    actions.emplace_back(fixed, [standard] { runStandard(standard->first, standard->second); });

    addPatternOptimizeCommand(*pattern, actions);
}

} // namespace weave::cli
