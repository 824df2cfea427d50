// Table generators (generator.hpp): option checks, the five methods, ordering and the
// generator record.
#include "weave/samplepatterns/generator.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <unordered_set>

#include "extra_dims.hpp"
#include "prng.hpp"
#include "weave/samplepatterns/detail/relaxation.hpp"

namespace weave::sp {

namespace {

using detail::Lattice;
using detail::Point;
using detail::Rng;

// Version of the algorithms behind each method; bump it when a change alters the output
// for the same options, so recorded tables say which generator made them.
constexpr int kAlgorithmVersion = 1;
constexpr int kRelaxationIterations = 128; // continuous steps (both bluenoise paths)
constexpr std::size_t kLatticeMovesPerSample = 64;
// Small tiles crystallise and tile into strong grid harmonics; up to this many samples a
// final pass flattens the periodogram's peaks (detail::flattenSpectrum). Beyond it each
// peak carries a small share of the power anyway, and the pass costs O(N^2).
constexpr std::size_t kFlattenMaxSamples = 1024;
constexpr int kFlattenRounds = 20;
// The spacing the flattening may trade for flatter spectra, in hexagonal spacings: the
// Poisson-disk level, or diagonal lattice neighbours (0.66) on lattices of fewer than 16
// points per sample (1/4 px at 4 spp, 1/16 px at 32 and 64 spp), which cannot hold the
// Poisson-disk level.
constexpr double kFineSpacingFloor = 0.78;
constexpr double kCoarseSpacingFloor = 0.6;
constexpr double kCoarseCandidatesPerSample = 16.0;

struct Resolved {
    GeneratorOptions options;
    Lattice lattice;
    std::size_t samples = 0;
    double candidatesPerSample = 0; // lattice points per sample
    bool discrete = false;          // bluenoise on a coarse lattice
};

std::string optionError(const std::string& option, const std::string& what) {
    return option + ": " + what;
}

Resolved resolve(const GeneratorOptions& in) {
    const int maxTile = InterleavedTable::kMaxTileSize;
    if (in.tileWidth < 1 || in.tileWidth > maxTile || in.tileHeight < 1 || in.tileHeight > maxTile)
        throw TableError(
            optionError("tile", std::to_string(in.tileWidth) + "x" + std::to_string(in.tileHeight) +
                                    " must be between 1x1 and " + std::to_string(maxTile) + "x" +
                                    std::to_string(maxTile)));
    if (in.spp < 1)
        throw TableError(optionError("spp", std::to_string(in.spp) + " must be at least 1"));
    const std::size_t n =
        std::size_t(in.spp) * std::size_t(in.tileWidth) * std::size_t(in.tileHeight);
    if (n > kMaxSamples)
        throw TableError(optionError("spp", std::to_string(in.spp) + " x tile " +
                                                std::to_string(in.tileWidth) + "x" +
                                                std::to_string(in.tileHeight) + " = " +
                                                std::to_string(n) + " samples, more than the " +
                                                std::to_string(kMaxSamples) + " a table may hold"));
    const int bits = in.subPixelBits.value_or(defaultSubPixelBits(in.spp));
    if (bits < 0 || bits > InterleavedTable::kMaxSubPixelBits)
        throw TableError(
            optionError("subpixel-bits", std::to_string(bits) + " must be between 0 and " +
                                             std::to_string(InterleavedTable::kMaxSubPixelBits)));
    const double candidatesPerPixel = std::ldexp(1.0, 2 * bits);
    if (double(in.spp) > candidatesPerPixel)
        throw TableError(
            optionError("spp", std::to_string(in.spp) + " samples per pixel need more than the " +
                                   std::to_string(std::int64_t(candidatesPerPixel)) +
                                   " lattice points of subpixel-bits " + std::to_string(bits)));
    if (in.method == Method::Regular) {
        const int side = int(std::lround(std::sqrt(double(in.spp))));
        if (side * side != in.spp)
            throw TableError(
                optionError("spp", "method regular needs a square number of samples per pixel "
                                   "(1, 4, 9, 16, ...), got " +
                                       std::to_string(in.spp)));
    }

    Resolved r;
    r.options = in;
    r.options.subPixelBits = bits;
    r.options.stratified =
        in.stratified || in.method == Method::Jitter || in.method == Method::Regular;
    if (r.options.name.empty()) {
        r.options.name = methodName(in.method) + "-" + std::to_string(in.tileWidth) + "x" +
                         std::to_string(in.tileHeight) + "-" + std::to_string(in.spp);
        if (!in.dims.onlyXY()) r.options.name += "-" + in.dims.shortName();
    }
    r.lattice = Lattice{in.tileWidth, in.tileHeight, 1 << bits};
    r.samples = n;
    r.candidatesPerSample = candidatesPerPixel / double(in.spp);
    r.discrete =
        in.method == Method::BlueNoise && r.candidatesPerSample <= kDiscreteCandidatesPerSample;
    return r;
}

// Columns x rows of the per-pixel strata: the factor pair of spp closest to square.
std::pair<int, int> strataGrid(int spp) {
    int columns = int(std::sqrt(double(spp)));
    while (columns > 1 && spp % columns != 0) --columns;
    return {std::max(columns, 1), spp / std::max(columns, 1)};
}

// spp points per pixel cell, one uniform point in each stratum of strataGrid(spp).
std::vector<Point> jitteredPoints(const Resolved& r, Rng& rng) {
    const auto [columns, rows] = strataGrid(r.options.spp);
    std::vector<Point> points;
    points.reserve(r.samples);
    for (int cy = 0; cy < r.lattice.tileHeight; ++cy)
        for (int cx = 0; cx < r.lattice.tileWidth; ++cx)
            for (int j = 0; j < rows; ++j)
                for (int i = 0; i < columns; ++i)
                    points.push_back(
                        {cx + (i + rng.uniform()) / columns, cy + (j + rng.uniform()) / rows});
    return points;
}

// Stratum centres, rounded to the nearest lattice point; spp <= K^2 implies sqrt(spp) <= K,
// so centres one stratum apart never round to the same point.
std::vector<std::uint64_t> regularKeys(const Resolved& r) {
    const int side = int(std::lround(std::sqrt(double(r.options.spp))));
    const std::int64_t k = r.lattice.k;
    std::vector<std::uint64_t> keys;
    for (int cy = 0; cy < r.lattice.tileHeight; ++cy)
        for (int cx = 0; cx < r.lattice.tileWidth; ++cx)
            for (int j = 0; j < side; ++j)
                for (int i = 0; i < side; ++i) {
                    const auto centre = [&](int s) {
                        return std::min(
                            k - 1, std::int64_t(std::floor((s + 0.5) * double(k) / side + 0.5)));
                    };
                    keys.push_back(r.lattice.key(cx * k + centre(i), cy * k + centre(j)));
                }
    return keys;
}

// Distinct lattice points drawn uniformly: over the tile, or spp in each cell.
std::vector<std::uint64_t> randomKeys(const Resolved& r, Rng& rng) {
    const Lattice& l = r.lattice;
    std::unordered_set<std::uint64_t> taken; // membership only
    std::vector<std::uint64_t> keys;
    const auto draw = [&](std::int64_t x0, std::int64_t y0, std::int64_t w, std::int64_t h) {
        for (;;) {
            const std::uint64_t key = l.key(x0 + std::int64_t(rng.below(std::uint64_t(w))),
                                            y0 + std::int64_t(rng.below(std::uint64_t(h))));
            if (taken.insert(key).second) return key;
        }
    };
    if (!r.options.stratified) {
        for (std::size_t s = 0; s < r.samples; ++s)
            keys.push_back(draw(0, 0, l.width(), l.height()));
        return keys;
    }
    for (int cy = 0; cy < l.tileHeight; ++cy)
        for (int cx = 0; cx < l.tileWidth; ++cx)
            for (int s = 0; s < r.options.spp; ++s)
                keys.push_back(draw(cx * l.k, cy * l.k, l.k, l.k));
    return keys;
}

// Halton (2, 3) points with a seeded toroidal rotation: index i over the whole tile, or
// indices c*spp .. c*spp+spp-1 inside cell c when stratified.
std::vector<Point> haltonPoints(const Resolved& r, Rng& rng, std::vector<std::uint64_t>& indices) {
    const double shiftX = rng.uniform(), shiftY = rng.uniform();
    const auto rotate = [](double v, double s) { return v + s >= 1.0 ? v + s - 1.0 : v + s; };
    const double w = r.lattice.tileWidth, h = r.lattice.tileHeight;
    std::vector<Point> points;
    for (std::uint64_t i = 0; i < r.samples; ++i) {
        const double u = rotate(detail::radicalInverse(i, 2), shiftX);
        const double v = rotate(detail::radicalInverse(i, 3), shiftY);
        if (r.options.stratified) {
            const auto cell = std::int64_t(i / std::uint64_t(r.options.spp));
            points.push_back(
                {double(cell % r.lattice.tileWidth) + u, double(cell / r.lattice.tileWidth) + v});
        } else {
            points.push_back(
                {std::min(u * w, std::nextafter(w, 0.0)), std::min(v * h, std::nextafter(h, 0.0))});
        }
        indices.push_back(i);
    }
    return points;
}

// spp points per cell, spread over strata of about four points each: the density is even
// above the stratum scale, yet no sub-pixel grid near the final spacing is imprinted for
// the relaxation to lock into.
std::vector<Point> relaxationStart(const Resolved& r, Rng& rng) {
    const int strata = std::max(1, r.options.spp / 4);
    const auto [columns, rows] = strataGrid(strata);
    std::vector<Point> points;
    points.reserve(r.samples);
    for (int cy = 0; cy < r.lattice.tileHeight; ++cy)
        for (int cx = 0; cx < r.lattice.tileWidth; ++cx)
            for (int s = 0; s < r.options.spp; ++s) {
                const int i = s % strata % columns, j = s % strata / columns;
                points.push_back(
                    {cx + (i + rng.uniform()) / columns, cy + (j + rng.uniform()) / rows});
            }
    return points;
}

// Continuous relaxation, then lattice points: snapped (fine lattice) and moved by void and
// cluster (coarse lattice); small tiles finally have their periodogram peaks flattened.
std::vector<std::uint64_t> blueNoiseKeys(const Resolved& r, Rng& rng) {
    std::vector<Point> points = relaxationStart(r, rng);
    const bool keep = r.options.stratified;
    detail::relaxContinuous(points, r.lattice.tileWidth, r.lattice.tileHeight,
                            kRelaxationIterations, keep);
    std::vector<std::uint64_t> keys = detail::snapToLattice(points, r.lattice, keep);
    if (r.discrete)
        detail::relaxOnLattice(keys, r.lattice, keep, kLatticeMovesPerSample * r.samples);
    if (r.samples <= kFlattenMaxSamples) {
        const bool coarse = r.candidatesPerSample < kCoarseCandidatesPerSample;
        const double floor = coarse ? kCoarseSpacingFloor : kFineSpacingFloor;
        detail::flattenSpectrum(keys, r.lattice, keep, floor, kFlattenRounds, rng.next());
    }
    return keys;
}

nlohmann::json parameters(const Resolved& r) {
    const GeneratorOptions& o = r.options;
    nlohmann::json p = {
        {"version", kAlgorithmVersion},
        {"tile", {o.tileWidth, o.tileHeight}},
        {"spp", o.spp},
        {"dims", o.dims.names()},
        {"stratified", o.stratified},
        {"subPixelBits", *o.subPixelBits},
    };
    if (o.method == Method::BlueNoise) {
        p["relaxation"] = r.discrete ? "lattice" : "continuous";
        p["relaxationIterations"] = kRelaxationIterations;
        if (r.discrete) p["latticeMovesPerSample"] = kLatticeMovesPerSample;
        if (r.samples <= kFlattenMaxSamples) p["spectrumFlatteningRounds"] = kFlattenRounds;
    }
    return p;
}

} // namespace

Method parseMethod(const std::string& name) {
    for (Method m :
         {Method::BlueNoise, Method::Jitter, Method::Halton, Method::Random, Method::Regular})
        if (methodName(m) == name) return m;
    throw TableError("unknown method '" + name +
                     "' (expected bluenoise, jitter, halton, random, regular)");
}

std::string methodName(Method method) {
    switch (method) {
    case Method::BlueNoise:
        return "bluenoise";
    case Method::Jitter:
        return "jitter";
    case Method::Halton:
        return "halton";
    case Method::Random:
        return "random";
    case Method::Regular:
        return "regular";
    }
    return "unknown";
}

InterleavedTable generateTable(const GeneratorOptions& options) {
    const Resolved r = resolve(options);
    const GeneratorOptions& o = r.options;
    Rng rng = Rng::stream(o.seed, detail::kStreamPositions);

    std::vector<std::uint64_t> keys, haltonIndex;
    switch (o.method) {
    case Method::BlueNoise:
        keys = blueNoiseKeys(r, rng);
        break;
    case Method::Jitter:
        keys = detail::snapToLattice(jitteredPoints(r, rng), r.lattice, true);
        break;
    case Method::Halton:
        keys = detail::snapToLattice(haltonPoints(r, rng, haltonIndex), r.lattice, o.stratified);
        break;
    case Method::Random:
        keys = randomKeys(r, rng);
        break;
    case Method::Regular:
        keys = regularKeys(r);
        break;
    }

    // Cell, then y, then x: masks are contiguous and the order does not depend on how
    // the method happened to produce its samples.
    std::vector<std::size_t> order(keys.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    const auto rank = [&](std::size_t i) {
        return std::make_tuple(r.lattice.cellOf(keys[i]), r.lattice.gy(keys[i]),
                               r.lattice.gx(keys[i]));
    };
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return rank(a) < rank(b); });

    InterleavedTable table;
    table.name = o.name;
    table.tileWidth = o.tileWidth;
    table.tileHeight = o.tileHeight;
    table.subPixelBits = *o.subPixelBits;
    table.dims = o.dims;
    table.samples.resize(keys.size());
    std::vector<std::uint64_t> sortedHalton;
    for (std::size_t i = 0; i < order.size(); ++i) {
        table.samples[i].pos = r.lattice.position(keys[order[i]]);
        if (!haltonIndex.empty()) sortedHalton.push_back(haltonIndex[order[i]]);
    }
    if (o.method == Method::Halton)
        detail::assignHaltonDims(table, sortedHalton, o.seed);
    else
        detail::assignStratifiedDims(table, o.seed);

    table.generator.method = methodName(o.method);
    table.generator.seed = o.seed;
    table.generator.parameters = parameters(r);
    validate(table, "generateTable");
    return table;
}

GeneratorOptions regenerationOptions(const InterleavedTable& table) {
    const GeneratorRecord& g = table.generator;
    const std::string where = "table '" + table.name + "': generator";
    GeneratorOptions o;
    try {
        o.method = parseMethod(g.method);
    } catch (const TableError& e) {
        throw TableError(where + ".method: " + e.what());
    }
    try {
        const nlohmann::json& p = g.parameters;
        o.tileWidth = p.at("tile").at(0).get<int>();
        o.tileHeight = p.at("tile").at(1).get<int>();
        o.spp = p.at("spp").get<int>();
        o.stratified = p.at("stratified").get<bool>();
        o.subPixelBits = p.at("subPixelBits").get<int>();
        std::string dims = "xy";
        for (const auto& d : p.at("dims"))
            if (d != "x" && d != "y") dims += "," + d.get<std::string>();
        o.dims = DimSet::parse(dims);
        if (p.value("version", 0) != kAlgorithmVersion)
            throw TableError(where + ".parameters.version: made by generator version " +
                             std::to_string(p.value("version", 0)) + ", this is version " +
                             std::to_string(kAlgorithmVersion));
    } catch (const nlohmann::json::exception& e) {
        throw TableError(where + ".parameters: " + e.what());
    }
    o.seed = g.seed;
    o.name = table.name;
    return o;
}

} // namespace weave::sp
