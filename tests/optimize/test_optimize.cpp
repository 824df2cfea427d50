// The search of `weave pattern optimize` (weave/optimize/pattern_optimize.hpp) on the device
// at hand, under the validation layer: it finds the known best table of a case built for it,
// is deterministic, writes valid tables, and refuses bad options by name.
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <catch2/catch.hpp>

#include "../vk/vk_test_context.hpp"
#include "test_files.hpp"
#include "weave/optimize/pattern_optimize.hpp"
#include "weave/samplepatterns/generator.hpp"
#include "weave/samplepatterns/table_io.hpp"

using weave::vulkan::testing::ValidatedContext;
namespace optimize = weave::optimize;
namespace sp = weave::sp;

namespace {

std::filesystem::path scratch(const std::string& tag) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                      ("weave-optimize-" + tag + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

// A scene of one edge direction: white bars on black whose edges are all near vertical,
// leaning 3 px over the 64 px height so that they cross every sub-pixel x. Coverage of such
// a pixel depends only on its samples' x: samples sharing an x see the same thing.
std::string edgeScene(const std::filesystem::path& dir) {
    std::ostringstream json;
    json << R"({"camera": {"type": "pixel"}, "background": [0, 0, 0], "objects": [)";
    for (int bar = 0; bar < 8; ++bar) {
        const double x0 = 3.0 + 7.37 * bar, x1 = x0 + 2.61, lean = 3.0;
        json << (bar ? "," : "")
             << R"({"type": "mesh", "material": {"type": "flat", "color": [1, 1, 1]},)"
             << R"("positions": [)"
             << "[" << x0 << ",0,0],[" << x1 << ",0,0],[" << x0 + lean << ",64,0],"
             << "[" << x1 << ",0,0],[" << x1 + lean << ",64,0],[" << x0 + lean << ",64,0]]}";
    }
    json << "]}";
    const std::filesystem::path file = dir / "edges.json";
    std::ofstream(file) << json.str();
    return file.string();
}

// 4x4 tile, 4 spp, every pixel's samples in one column x = 1/2: the worst table there is for
// vertical edges (each pixel is all or nothing).
sp::InterleavedTable columnsTable() {
    sp::InterleavedTable t;
    t.name = "columns-4x4-4";
    t.tileWidth = t.tileHeight = 4;
    t.subPixelBits = 4;
    t.generator.method = "columns";
    for (int cy = 0; cy < 4; ++cy)
        for (int cx = 0; cx < 4; ++cx)
            for (const int y : {2, 6, 10, 14}) t.samples.push_back({{cx + 0.5, cy + y / 16.0}});
    sp::validate(t);
    return t;
}

optimize::OptimizeOptions small(const std::vector<std::string>& train,
                                const std::filesystem::path& cache) {
    optimize::OptimizeOptions o;
    o.train = train;
    o.width = o.height = 64;
    o.reference.spp = 256;
    o.reference.cacheDir = cache;
    return o;
}

// Per pixel of the tile, how many different x its samples have (1 to spp).
double meanDistinctX(const sp::InterleavedTable& t) {
    std::vector<std::set<double>> xs(std::size_t(t.cellCount()));
    for (std::size_t i = 0; i < t.samples.size(); ++i)
        xs[std::size_t(t.cellOf(i))].insert(t.samples[i].pos[0]);
    double sum = 0;
    for (const auto& s : xs) sum += double(s.size());
    return sum / double(xs.size());
}

std::string bytesOf(const sp::InterleavedTable& t, const std::filesystem::path& file) {
    sp::writeTableFile(t, file.string());
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

} // namespace

TEST_CASE_METHOD(ValidatedContext,
                 "optimize: on a scene of vertical edges it spreads each pixel's samples in x") {
    const std::filesystem::path dir = scratch("edges");
    optimize::OptimizeOptions o = small({edgeScene(dir)}, dir / "cache");
    o.budget = 1000;
    o.temperature = 0; // greedy: every kept move lowers the error
    const sp::InterleavedTable start = columnsTable();
    REQUIRE(meanDistinctX(start) == 1.0);
    const optimize::OptimizeResult r = optimize::optimizeTable(ctx, start, o);
    INFO("low-pass ratio " << r.bestScores.lowpassRatio << ", RMSE ratio " << r.bestScores.rmseRatio
                           << ", different x per pixel " << meanDistinctX(r.table));
    // Known best: no two samples of a pixel aligned along the edges, 4 different x in every
    // pixel (5 coverage levels at each edge instead of 2). Where the samples go in x beyond
    // that is the low-pass error's choice (it rewards neighbours that complement each other).
    CHECK(meanDistinctX(r.table) == 4.0);
    CHECK(r.bestScores.lowpassRatio < 0.5);
    CHECK(r.bestScores.rmseRatio < 0.8);
    CHECK(r.accepted > 10);
    std::filesystem::remove_all(dir);
}

TEST_CASE_METHOD(
    ValidatedContext,
    "optimize: the same seed gives the same bytes, and the table is valid and keeps its layout") {
    const std::filesystem::path dir = scratch("determinism");
    optimize::OptimizeOptions o = small({"fence", "checker-horizon"}, dir / "cache");
    o.budget = 40;
    const sp::InterleavedTable start = sp::loadTable("il-4x4-4");
    const optimize::OptimizeResult a = optimize::optimizeTable(ctx, start, o);
    const optimize::OptimizeResult b = optimize::optimizeTable(ctx, start, o);
    CHECK(bytesOf(a.table, dir / "a.json") == bytesOf(b.table, dir / "b.json"));
    o.seed = 2;
    const optimize::OptimizeResult c = optimize::optimizeTable(ctx, start, o);
    CHECK(bytesOf(c.table, dir / "c.json") != bytesOf(a.table, dir / "a.json"));

    // Valid, on the lattice, every pixel's count kept, its provenance recorded.
    const sp::InterleavedTable read = sp::readTableFile((dir / "a.json").string());
    CHECK_NOTHROW(sp::validate(read));
    CHECK(sp::buildCellMasks(read).offsets == sp::buildCellMasks(start).offsets);
    CHECK(read.generator.method == "optimized");
    CHECK(read.generator.seed == 1);
    const nlohmann::json& p = read.generator.parameters;
    CHECK(p.at("start") == "il-4x4-4");
    CHECK(p.at("train") == nlohmann::json::array({"fence", "checker-horizon"}));
    CHECK(p.at("budget") == 40);
    CHECK(p.at("objective").at("peak_weight") == 0.0);
    CHECK(p.at("history").size() == 11);
    // The best is never worse than the start, and obeys the RMSE bound.
    CHECK(a.bestScores.lowpassRatio <= 1.0);
    CHECK(a.bestScores.rmseRatio <= 1.0 + o.rmseBound);
    std::filesystem::remove_all(dir);
}

TEST_CASE_METHOD(ValidatedContext, "optimize: --stratified keeps one sample per stratum") {
    const std::filesystem::path dir = scratch("stratified");
    optimize::OptimizeOptions o = small({"fence"}, dir / "cache");
    o.budget = 40;
    o.stratified = true;
    sp::GeneratorOptions g;
    g.tileWidth = g.tileHeight = 4;
    g.spp = 4;
    g.method = sp::Method::Jitter;
    const sp::InterleavedTable start = sp::generateTable(g);
    const optimize::OptimizeResult r = optimize::optimizeTable(ctx, start, o);
    CHECK(optimize::stratificationProblem(r.table, optimize::strataFor(4)).empty());
    CHECK(r.accepted > 0);
    CHECK_THROWS_WITH(optimize::optimizeTable(ctx, sp::loadTable("il-4x4-4"), o),
                      Catch::Contains("is not stratified"));
    std::filesystem::remove_all(dir);
}

TEST_CASE_METHOD(ValidatedContext,
                 "optimize: bad options are refused by name before anything renders") {
    optimize::OptimizeOptions o;
    o.train = {"fence"};
    const auto refused = [](optimize::OptimizeOptions bad, const std::string& what) {
        INFO(what);
        CHECK_THROWS_WITH(optimize::validate(bad), Catch::Contains(what));
    };
    CHECK_NOTHROW(optimize::validate(o));
    optimize::OptimizeOptions bad = o;
    bad.train.clear();
    refused(bad, "--train: at least one training scene");
    bad = o;
    bad.holdout = {"grass", "fence"};
    refused(bad, "--holdout: scene 'fence' is also a training scene");
    bad = o;
    bad.budget = 0;
    refused(bad, "--budget: 0 must be at least 1");
    bad = o;
    bad.train = {"fence", "fence"};
    refused(bad, "scene 'fence' is given twice");
    bad = o;
    bad.temperature = std::nan("");
    refused(bad, "--temperature");
    bad = o;
    bad.rmseBound = -1;
    refused(bad, "--rmse-bound");
    bad = o;
    bad.width = 8;
    refused(bad, "--size");
    // Scenes are loaded before any reference renders.
    bad = o;
    bad.train = {"no-such-scene"};
    CHECK_THROWS_WITH(optimize::optimizeTable(ctx, sp::loadTable("il-4x4-4"), bad),
                      Catch::Contains("no-such-scene"));
    bad.train = {"wheel"};
    CHECK_THROWS_WITH(optimize::optimizeTable(ctx, sp::loadTable("il-4x4-4"), bad),
                      Catch::Contains("training scene 'wheel' is a moving scene"));
    CHECK_THROWS_WITH(optimize::optimizeTable(ctx, sp::loadTable("il-4x4-4-xyt"), o),
                      Catch::Contains("optimize takes xy tables"));
}
