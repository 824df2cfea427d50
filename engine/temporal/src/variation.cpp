#include "weave/temporal/variation.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "weave/samplepatterns/generator.hpp"
#include "weave/temporal/temporal.hpp"

namespace weave::temporal {

namespace {

// i reversed in log2(n) bits when n is a power of two (consecutive i land far apart), else i.
int spread(int i, int n) {
    if (n < 2 || !std::has_single_bit(unsigned(n))) return i;
    const int bits = std::countr_zero(unsigned(n));
    int r = 0;
    for (int b = 0; b < bits; ++b)
        if (i & (1 << b)) r |= 1 << (bits - 1 - b);
    return r;
}

double radicalInverse(std::uint64_t i, unsigned base) {
    double result = 0, scale = 1.0 / base;
    for (; i > 0; i /= base, scale /= base) result += double(i % base) * scale;
    return result;
}

int mod(int a, int n) {
    return ((a % n) + n) % n;
}

} // namespace

std::string toString(Variation variation) {
    switch (variation) {
    case Variation::Static:
        return "static";
    case Variation::Offset:
        return "offset";
    case Variation::Sequence:
        return "sequence";
    case Variation::Taa8:
        return "taa8";
    case Variation::Taa16:
        return "taa16";
    case Variation::Reseed:
        return "reseed";
    }
    return "static";
}

Variation parseVariation(const std::string& name) {
    for (Variation v : {Variation::Static, Variation::Offset, Variation::Sequence, Variation::Taa8,
                        Variation::Taa16, Variation::Reseed})
        if (toString(v) == name) return v;
    throw TemporalError("unknown variation '" + name +
                        "' (expected static, offset, sequence, taa8, taa16, reseed)");
}

std::string variationProblem(Variation variation, const sp::InterleavedTable* table) {
    switch (variation) {
    case Variation::Static:
        return "";
    case Variation::Reseed:
        return table ? "reseed varies the random scheme's seed; a table has none" : "";
    case Variation::Offset:
        if (!table) return "offset moves a table's cell index; random has no table";
        if (table->cellCount() == 1)
            return "offset needs a tile larger than 1x1 (" + table->name + " has one cell)";
        return "";
    case Variation::Taa8:
    case Variation::Taa16:
        if (!table) return "taa jitters a table; random has none";
        if (table->cellCount() != 1)
            return "taa jitters one pattern everywhere (a 1x1 table); " + table->name + " has a " +
                   std::to_string(table->tileWidth) + "x" + std::to_string(table->tileHeight) +
                   " tile";
        return "";
    case Variation::Sequence:
        if (!table) return "sequence reruns a table's generator; random has none (see reseed)";
        try {
            (void)sp::regenerationOptions(*table);
        } catch (const std::exception& e) {
            return "sequence reruns the table's generator: " + std::string(e.what());
        }
        return "";
    }
    return "";
}

std::array<int, 2> cellOffsetOf(std::uint64_t frame, int tileWidth, int tileHeight) {
    const std::uint64_t cells = std::uint64_t(tileWidth) * std::uint64_t(tileHeight);
    const int i = int(frame % cells);
    const int a = i % tileWidth, b = i / tileWidth;
    // (a, b) -> (a, a + b mod Th) is a bijection of the cells; spread() keeps it one.
    return {spread(a, tileWidth), spread((a + b) % tileHeight, tileHeight)};
}

sp::InterleavedTable offsetTable(const sp::InterleavedTable& table, int dx, int dy) {
    const int tw = table.tileWidth, th = table.tileHeight;
    dx = mod(dx, tw);
    dy = mod(dy, th);
    sp::InterleavedTable out = table;
    out.name = table.name + "+o" + std::to_string(dx) + "." + std::to_string(dy);
    out.samples.clear();
    // Cell by cell of the new table (row-major, contiguous per cell as the table's own order):
    // new cell n takes old cell (n + d) mod T.
    for (int ny = 0; ny < th; ++ny)
        for (int nx = 0; nx < tw; ++nx) {
            const int ox = (nx + dx) % tw, oy = (ny + dy) % th;
            for (const sp::Sample& s : table.samples) {
                if (int(std::floor(s.pos[0])) != ox || int(std::floor(s.pos[1])) != oy) continue;
                sp::Sample moved = s;
                moved.pos = {s.pos[0] - ox + nx, s.pos[1] - oy + ny};
                out.samples.push_back(moved);
            }
        }
    sp::validate(out, out.name);
    return out;
}

std::array<double, 2> haltonJitter(std::uint64_t frame, int phases) {
    const std::uint64_t i = 1 + frame % std::uint64_t(std::max(phases, 1));
    return {radicalInverse(i, 2) - 0.5, radicalInverse(i, 3) - 0.5};
}

sp::InterleavedTable jitteredTable(const sp::InterleavedTable& table, std::uint64_t frame,
                                   int phases) {
    if (table.cellCount() != 1) throw TemporalError("taa: " + table.name + " is not a 1x1 table");
    const std::array<double, 2> j = haltonJitter(frame, phases);
    const double k = table.lattice();
    // The jitter on the lattice: every moved sample stays a lattice point.
    const double jx = std::round(j[0] * k) / k, jy = std::round(j[1] * k) / k;
    sp::InterleavedTable out = table;
    out.name = table.name + "+j" + std::to_string(1 + frame % std::uint64_t(phases)) + "of" +
               std::to_string(phases);
    for (sp::Sample& s : out.samples) {
        const auto wrap = [&](double v) {
            const double w = v - std::floor(v);
            return std::round(w * k) / k >= 1.0 ? 0.0 : std::round(w * k) / k;
        };
        s.pos = {wrap(s.pos[0] + jx), wrap(s.pos[1] + jy)};
    }
    sp::validate(out, out.name);
    return out;
}

sp::InterleavedTable sequenceTable(const sp::InterleavedTable& table, std::uint64_t frame) {
    if (frame == 0) return table;
    sp::GeneratorOptions options;
    try {
        options = sp::regenerationOptions(table);
    } catch (const std::exception& e) {
        throw TemporalError("sequence: " + table.name + ": " + e.what());
    }
    options.seed += frame;
    options.name = table.name + "+s" + std::to_string(frame);
    return sp::generateTable(options);
}

sp::InterleavedTable tableOfFrame(const sp::InterleavedTable& table, Variation variation,
                                  std::uint64_t frame) {
    switch (variation) {
    case Variation::Static:
    case Variation::Reseed:
        return table;
    case Variation::Offset: {
        const std::array<int, 2> d = cellOffsetOf(frame, table.tileWidth, table.tileHeight);
        return offsetTable(table, d[0], d[1]);
    }
    case Variation::Sequence:
        return sequenceTable(table, frame);
    case Variation::Taa8:
        return jitteredTable(table, frame, 8);
    case Variation::Taa16:
        return jitteredTable(table, frame, 16);
    }
    return table;
}

} // namespace weave::temporal
