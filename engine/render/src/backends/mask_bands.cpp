// Splitting the mask backend's coverage buffer into pixel-aligned bands
// (frame_plan.hpp: the plan's bands, and the backend's when a test forces other limits), and
// the order its shade pass visits a band's rows in (mask_backend.hpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "weave/render/backends/mask_backend.hpp"
#include "weave/render/frame_plan.hpp"
#include "weave/samplepatterns/table.hpp"

namespace weave::render {

std::uint32_t maskSlots(const sp::InterleavedTable& table) {
    const sp::CellMasks masks = sp::buildCellMasks(table);
    std::uint32_t slots = 1; // an empty table still gets a (never read) slot
    for (std::size_t c = 0; c + 1 < masks.offsets.size(); ++c)
        slots = std::max(slots, masks.offsets[c + 1] - masks.offsets[c]);
    return slots;
}

std::uint64_t maskCoverageBytesPerPixel(std::uint32_t slots) {
    return std::uint64_t{sizeof(std::uint64_t)} * slots;
}

namespace {

// `count` near-equal pieces of [0, total): the first total % count one longer.
std::vector<std::pair<int, int>> split(int total, int count) {
    std::vector<std::pair<int, int>> pieces;
    int start = 0;
    for (int i = 0; i < count; ++i) {
        const int length = total / count + (i < total % count ? 1 : 0);
        pieces.emplace_back(start, length);
        start += length;
    }
    return pieces;
}

int ceilDiv(std::uint64_t a, std::uint64_t b) {
    return static_cast<int>((a + b - 1) / b);
}

} // namespace

std::vector<MaskBand> planMaskBands(int width, int height, std::uint32_t maxDimension,
                                    std::uint64_t budgetBytes, std::uint64_t pixelBytes) {
    if (width < 1 || height < 1 || pixelBytes < 1)
        throw RenderError("mask: bands need a size of at least 1x1 and pixels of at least a byte");
    const std::uint64_t maxPixelsPerAxis = maxDimension;
    if (maxPixelsPerAxis < 1 || pixelBytes > budgetBytes)
        throw RenderError("mask: one pixel's " + std::to_string(pixelBytes) +
                          " coverage bytes do not fit the band limits (" +
                          std::to_string(maxDimension) + " px, " + std::to_string(budgetBytes) +
                          " bytes)");
    // Columns only where one row is too wide for the viewport limit or the budget.
    const std::uint64_t maxColumnsWidth =
        std::min<std::uint64_t>(maxPixelsPerAxis, budgetBytes / pixelBytes);
    const int columns = ceilDiv(static_cast<std::uint64_t>(width), maxColumnsWidth);
    const int columnWidth = ceilDiv(static_cast<std::uint64_t>(width), columns);
    const std::uint64_t maxRows = std::min<std::uint64_t>(
        maxPixelsPerAxis, budgetBytes / (pixelBytes * static_cast<std::uint64_t>(columnWidth)));
    const int rows = ceilDiv(static_cast<std::uint64_t>(height), maxRows);

    std::vector<MaskBand> bands;
    for (const auto& [y, h] : split(height, rows))
        for (const auto& [x, w] : split(width, columns)) bands.push_back({x, y, w, h});
    return bands;
}

namespace {

// How unevenly the order j -> (j s) mod rows hands rows to T threads that take one contiguous
// run of j each, for T = 2 and 4: the largest |(rows below k in a run) / (its length) - k /
// rows| over runs and k.
double runDiscrepancy(std::uint32_t rows, std::uint32_t s) {
    double worst = 0;
    for (const std::uint32_t runs : {2u, 4u}) {
        if (rows < runs) continue;
        std::vector<std::uint8_t> runOf(rows);
        std::array<std::uint32_t, 4> length{};
        for (std::uint64_t j = 0; j < rows; ++j) {
            const auto run = static_cast<std::uint8_t>(j * runs / rows);
            runOf[(j * s) % rows] = run;
            ++length[run];
        }
        std::array<std::uint32_t, 4> below{};
        for (std::uint32_t k = 1; k <= rows; ++k) {
            ++below[runOf[k - 1]];
            for (std::uint32_t t = 0; t < runs; ++t)
                worst = std::max(worst, std::abs(double(below[t]) / length[t] - double(k) / rows));
        }
    }
    return worst;
}

} // namespace

std::uint32_t shadeRowStride(std::uint32_t rows) {
    if (rows <= 2) return 1;
    // Strides coprime to rows near rows / phi^2 (the golden ratio's even spread), the most
    // even one for 2 and 4 threads: within 12 / rows of uniform (tests).
    std::uint32_t best = 1;
    double bestDiscrepancy = runDiscrepancy(rows, 1);
    for (std::uint32_t s = std::max<std::uint32_t>(2, rows * 3 / 10);
         s <= rows * 45 / 100 + 1 && s < rows; ++s) {
        if (std::gcd(s, rows) != 1) continue;
        const double d = runDiscrepancy(rows, s);
        if (d < bestDiscrepancy) {
            best = s;
            bestDiscrepancy = d;
        }
    }
    return best;
}

} // namespace weave::render
