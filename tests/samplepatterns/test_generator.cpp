// The generators: what each method promises (spacing, spectrum, strata), the option errors,
// the sample order, and the record that regenerates a table bit for bit.
#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

#include <catch2/catch.hpp>

#include "weave/samplepatterns/analysis.hpp"
#include "weave/samplepatterns/generator.hpp"

using namespace weave::sp;
using Catch::Matchers::Contains;

namespace {

GeneratorOptions options(Method method, int tile, int spp, std::optional<int> bits = {}) {
    GeneratorOptions o;
    o.method = method;
    o.tileWidth = o.tileHeight = tile;
    o.spp = spp;
    o.subPixelBits = bits;
    return o;
}

std::string errorOf(const GeneratorOptions& o) {
    try {
        generateTable(o);
    } catch (const TableError& e) {
        return e.what();
    }
    return "no error";
}

// The four sizes of the issue: N = 64, 256, 1024, 4096.
const std::vector<std::pair<int, int>> kTileAndSpp{{4, 4}, {8, 4}, {16, 4}, {16, 16}};

} // namespace

TEST_CASE("method names parse, print, and unknown ones are rejected with the list") {
    for (Method m :
         {Method::BlueNoise, Method::Jitter, Method::Halton, Method::Random, Method::Regular})
        CHECK(parseMethod(methodName(m)) == m);
    CHECK(methodName(Method::BlueNoise) == "bluenoise");
    CHECK_THROWS_WITH(
        parseMethod("poisson"),
        "unknown method 'poisson' (expected bluenoise, jitter, halton, random, regular)");
}

TEST_CASE("bad options throw TableError naming the option") {
    GeneratorOptions o = options(Method::BlueNoise, 4, 4);
    o.tileWidth = 0;
    CHECK_THAT(errorOf(o), Contains("tile") && Contains("0x4"));
    o.tileWidth = InterleavedTable::kMaxTileSize + 1;
    CHECK_THAT(errorOf(o), Contains("tile"));
    o = options(Method::BlueNoise, 4, 0);
    CHECK_THAT(errorOf(o), Contains("spp") && Contains("at least 1"));
    o.spp = -1;
    CHECK_THAT(errorOf(o), Contains("spp") && Contains("-1"));
    o = options(Method::Random, 1024, 2); // 2 Mi samples: over the 1 Mi limit
    CHECK_THAT(errorOf(o), Contains("spp") && Contains("1048576"));
    o = options(Method::Random, 4, 4, 17);
    CHECK_THAT(errorOf(o), Contains("subpixel-bits") && Contains("17"));
    o = options(Method::Random, 4, 4, -1);
    CHECK_THAT(errorOf(o), Contains("subpixel-bits"));
    o = options(Method::BlueNoise, 4, 5, 1); // a 1/2 lattice has 4 points per pixel
    CHECK_THAT(errorOf(o), Contains("spp") && Contains("lattice points"));
    o = options(Method::Regular, 4, 8);
    CHECK_THAT(errorOf(o), Contains("regular") && Contains("square"));
}

TEST_CASE("bluenoise on a fine lattice is Poisson-disk spaced with little low-frequency power") {
    for (auto [tile, spp] : kTileAndSpp) {
        const InterleavedTable table = generateTable(options(Method::BlueNoise, tile, spp, 8));
        const PatternStats s = analysePattern(table);
        INFO(table.name << " N=" << s.samples << " delta=" << s.delta
                        << " lfe=" << s.lowFrequencyEnergy);
        // A relaxed pattern is at least as well spaced as Poisson-disk sampling (0.75).
        CHECK(s.delta >= 0.75);
        // White noise has 1 here; blue noise removes most of it.
        CHECK(s.lowFrequencyEnergy < 0.2);
    }
}

TEST_CASE("bluenoise on a coarse lattice keeps samples off 4-neighbouring points") {
    for (auto [tile, spp] : kTileAndSpp) {
        // The coarsest lattice with K >= 2 sqrt(spp) (2 bits at 4 spp, 3 at 16): a quarter of
        // the lattice is used, so diagonal neighbours (delta 0.658) are the closest possible
        // without a regular grid; a 4-neighbour pair would be 0.465.
        const int coarse = spp == 4 ? 2 : 3;
        const InterleavedTable table = generateTable(options(Method::BlueNoise, tile, spp, coarse));
        const PatternStats s = analysePattern(table);
        INFO(table.name << " N=" << s.samples << " delta=" << s.delta
                        << " lfe=" << s.lowFrequencyEnergy);
        CHECK(s.delta >= 0.6);
        CHECK(s.lowFrequencyEnergy < 0.2);
    }
}

TEST_CASE("bluenoise on the default 1/16 lattice is well spaced with little low-frequency power") {
    for (auto [tile, spp] : kTileAndSpp) {
        const InterleavedTable table = generateTable(options(Method::BlueNoise, tile, spp));
        CHECK(table.subPixelBits == 4);
        const PatternStats s = analysePattern(table);
        INFO(table.name << " N=" << s.samples << " delta=" << s.delta
                        << " lfe=" << s.lowFrequencyEnergy);
        // Measured (seed 1): delta 0.780 at 4 spp, the flattening's floor, where 64 lattice
        // points per sample leave room for the Poisson-disk level; 0.658 for the 16x16 tile
        // at 16 spp (16 points per sample, too many samples to flatten), never a 4-neighbour
        // pair (0.116 at 4 spp, 0.233 at 16).
        CHECK(s.delta >= (spp == 4 ? 0.75 : 0.6));
        CHECK(s.lowFrequencyEnergy < 0.2);
    }
}

TEST_CASE("random is white noise: close pairs and flat low frequencies") {
    const PatternStats s = analysePattern(generateTable(options(Method::Random, 16, 16, 8)));
    INFO("delta=" << s.delta << " lfe=" << s.lowFrequencyEnergy);
    // Of 4096 uniform points some pair is far closer than the spacing (expected ~0.02).
    CHECK(s.delta < 0.1);
    // White noise: the periodogram averages 1 at every k != 0 (about 800 bins averaged).
    CHECK(s.lowFrequencyEnergy == Approx(1.0).margin(0.3));
}

TEST_CASE("regular puts the same stratum centres in every pixel") {
    const InterleavedTable table = generateTable(options(Method::Regular, 3, 4));
    const CellMasks masks = buildCellMasks(table);
    // 2x2 centres of the unit pixel, all on the default 1/16 lattice.
    const std::vector<std::array<double, 2>> centres{
        {0.25, 0.25}, {0.75, 0.25}, {0.25, 0.75}, {0.75, 0.75}};
    for (int c = 0; c < masks.cellCount(); ++c) {
        REQUIRE(masks.count(c) == 4);
        for (std::uint32_t j = 0; j < 4; ++j) {
            const auto& p = table.samples[masks.indices[masks.offsets[c] + j]].pos;
            CHECK(p[0] - (c % 3) == centres[j][0]);
            CHECK(p[1] - (c / 3) == centres[j][1]);
        }
    }
}

TEST_CASE("jitter puts exactly one sample in each stratum of each pixel") {
    const InterleavedTable table = generateTable(options(Method::Jitter, 4, 16, 8));
    // 16 spp: 4x4 strata of a quarter pixel; the 1/256 lattice lies on their edges.
    std::set<std::pair<int, int>> strata;
    for (const Sample& s : table.samples) strata.insert({int(s.pos[0] * 4), int(s.pos[1] * 4)});
    CHECK(strata.size() == table.samples.size());
    CHECK(table.generator.parameters.at("stratified") == true);
    CHECK(analysePattern(table).delta < 0.5); // independent jitter leaves close pairs
}

TEST_CASE("halton fills x in equal intervals and takes t from base 5") {
    GeneratorOptions o = options(Method::Halton, 8, 4, 8);
    o.dims = DimSet::parse("xy,t");
    const InterleavedTable table = generateTable(o);
    const double n = double(table.sampleCount());
    // The first 256 base-2 radical inverses are k/256; a rotation keeps one per interval.
    std::set<int> xIntervals, tIntervals;
    for (const Sample& s : table.samples) xIntervals.insert(int(s.pos[0] / table.tileWidth * n));
    CHECK(xIntervals.size() == table.sampleCount());
    // Base 5 is stratified on 5^3 = 125 intervals for any 125 consecutive indices.
    for (const Sample& s : table.samples) tIntervals.insert(int(s.t * 125.0));
    CHECK(tIntervals.size() == 125);
}

TEST_CASE("stratified tables have exactly spp samples in every pixel, for every method") {
    for (Method m :
         {Method::BlueNoise, Method::Jitter, Method::Halton, Method::Random, Method::Regular})
        for (std::optional<int> bits : {std::optional<int>{}, std::optional<int>{8}}) {
            GeneratorOptions o = options(m, 8, 4, bits);
            o.tileHeight = 4;
            o.stratified = true;
            const InterleavedTable table = generateTable(o);
            const CellMasks masks = buildCellMasks(table);
            INFO(table.name << " bits " << table.subPixelBits);
            // The stratified constraint: one count everywhere, the requested one.
            CHECK(masks.minCount() == 4);
            CHECK(masks.maxCount() == 4);
            CHECK(table.generator.parameters.at("stratified") == true);
        }
    // Unstratified bluenoise may shift samples between pixels, yet stays blue noise.
    const InterleavedTable free = generateTable(options(Method::BlueNoise, 8, 4, 8));
    CHECK(free.generator.parameters.at("stratified") == false);
}

TEST_CASE("samples are ordered by cell, then y, then x, so masks are contiguous") {
    for (Method m : {Method::BlueNoise, Method::Halton, Method::Random}) {
        const InterleavedTable table = generateTable(options(m, 5, 3));
        const CellMasks masks = buildCellMasks(table);
        for (std::size_t k = 0; k < table.sampleCount(); ++k) CHECK(masks.indices[k] == k);
        for (std::size_t k = 1; k < table.sampleCount(); ++k) {
            const auto& a = table.samples[k - 1].pos;
            const auto& b = table.samples[k].pos;
            const bool sameCell = table.cellOf(k - 1) == table.cellOf(k);
            CHECK((!sameCell || a[1] < b[1] || (a[1] == b[1] && a[0] < b[0])));
        }
    }
}

TEST_CASE("extra dimensions are stratified per pixel and over the table, and leave xy alone") {
    GeneratorOptions o = options(Method::BlueNoise, 4, 16);
    o.stratified = true;
    const InterleavedTable plain = generateTable(o);
    o.dims = DimSet::parse("xy,t,lens,light,slice");
    const InterleavedTable table = generateTable(o);
    REQUIRE(table.sampleCount() == plain.sampleCount());
    for (std::size_t k = 0; k < table.sampleCount(); ++k)
        CHECK(table.samples[k].pos == plain.samples[k].pos);

    const CellMasks masks = buildCellMasks(table);
    const auto n = std::size_t(table.sampleCount());
    const auto strataOf = [&](auto value, std::size_t count, std::size_t begin, std::size_t end) {
        std::set<int> seen;
        for (std::size_t k = begin; k < end; ++k)
            seen.insert(int(value(table.samples[k]) * double(count)));
        return seen.size();
    };
    const std::vector<std::function<double(const Sample&)>> coordinates{
        [](const Sample& s) { return s.t; },        [](const Sample& s) { return s.slice; },
        [](const Sample& s) { return s.lens[0]; },  [](const Sample& s) { return s.lens[1]; },
        [](const Sample& s) { return s.light[0]; }, [](const Sample& s) { return s.light[1]; }};
    for (const auto& value : coordinates) {
        // One value in each of the N strata over the table...
        CHECK(strataOf(value, n, 0, n) == n);
        // ...and in each of the 16 strata of every pixel (the shutter covered evenly).
        for (int c = 0; c < masks.cellCount(); ++c)
            CHECK(strataOf(value, 16, masks.offsets[c], masks.offsets[c + 1]) == 16);
    }
    // The lens is also stratified in 2D: 4x4 strata of the unit square per pixel.
    for (int c = 0; c < masks.cellCount(); ++c) {
        std::set<std::pair<int, int>> cells;
        for (std::uint32_t k = masks.offsets[c]; k < masks.offsets[c + 1]; ++k)
            cells.insert({int(table.samples[k].lens[0] * 4), int(table.samples[k].lens[1] * 4)});
        CHECK(cells.size() == 16);
    }
    // Decorrelated from xy: t against x inside the pixel has near-zero correlation
    // (256 pairs: |r| ~ 1/16 by chance, 0.25 is 4 sigma).
    double sx = 0, st = 0, sxx = 0, stt = 0, sxt = 0;
    for (const Sample& s : table.samples) {
        const double x = s.pos[0] - std::floor(s.pos[0]);
        sx += x, st += s.t, sxx += x * x, stt += s.t * s.t, sxt += x * s.t;
    }
    const double dn = double(n);
    const double r = (sxt - sx * st / dn) / std::sqrt((sxx - sx * sx / dn) * (stt - st * st / dn));
    CHECK(std::abs(r) < 0.25);
}

TEST_CASE("extra dimensions stay per-pixel stratified when pixel counts differ") {
    GeneratorOptions o = options(Method::Random, 4, 4);
    o.dims = DimSet::parse("xy,t");
    const InterleavedTable table = generateTable(o);
    const CellMasks masks = buildCellMasks(table);
    REQUIRE(masks.minCount() != masks.maxCount()); // white noise: uneven counts (seed 1)
    for (int c = 0; c < masks.cellCount(); ++c) {
        std::set<int> strata;
        const std::uint32_t count = masks.count(c);
        for (std::uint32_t k = masks.offsets[c]; k < masks.offsets[c + 1]; ++k)
            strata.insert(int(table.samples[k].t * count));
        CHECK(strata.size() == count); // each of the cell's own strata once
    }
}

TEST_CASE("the record names method, seed and parameters, and regenerates the same table") {
    GeneratorOptions o = options(Method::BlueNoise, 2, 4);
    o.dims = DimSet::parse("xy,t");
    o.seed = 42;
    const InterleavedTable table = generateTable(o);
    CHECK(table.name == "bluenoise-2x2-4-xyt"); // derived: method, tile, spp, dims
    CHECK(table.generator.method == "bluenoise");
    CHECK(table.generator.seed == 42);
    const nlohmann::json& p = table.generator.parameters;
    CHECK(p.at("tile") == nlohmann::json({2, 2}));
    CHECK(p.at("spp") == 4);
    CHECK(p.at("subPixelBits") == 4);       // the default, the hardware's 1/16 px
    CHECK(p.at("relaxation") == "lattice"); // 64 lattice points per sample: the discrete path
    CHECK(p.at("dims") == nlohmann::json({"x", "y", "t"}));

    const InterleavedTable again = generateTable(regenerationOptions(table));
    CHECK(again.name == table.name);
    REQUIRE(again.sampleCount() == table.sampleCount());
    for (std::size_t k = 0; k < table.sampleCount(); ++k) {
        CHECK(again.samples[k].pos == table.samples[k].pos);
        CHECK(again.samples[k].t == table.samples[k].t);
    }
    CHECK(again.generator.parameters == p);

    InterleavedTable fixed = table;
    fixed.generator.method = "fixed";
    CHECK_THROWS_AS(regenerationOptions(fixed), TableError);
    fixed.generator.method = "bluenoise";
    fixed.generator.parameters.erase("spp");
    CHECK_THROWS_WITH(regenerationOptions(fixed), Contains("parameters"));
}

TEST_CASE("seeds give different tables, and a given name is recorded") {
    GeneratorOptions o = options(Method::BlueNoise, 4, 4);
    const InterleavedTable a = generateTable(o);
    o.seed = 2;
    o.name = "mine";
    const InterleavedTable b = generateTable(o);
    CHECK(b.name == "mine");
    bool differs = false;
    for (std::size_t k = 0; k < a.sampleCount() && k < b.sampleCount(); ++k)
        differs = differs || a.samples[k].pos != b.samples[k].pos;
    CHECK(differs);
}
