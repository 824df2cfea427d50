// The Vulkan CTS's edge check ported to the emulator (DESIGN.md section 9): "an edge image
// has exactly N+1 coverage levels per cell". White triangles with long slanted edges on
// black, box filter: every pixel's value is (covered samples) / N, so over the pixels of one
// tile cell an edge sweeping across its N samples must produce exactly the N+1 levels
// 0, 1/N, ..., 1, and each pixel exactly the count computed here on the CPU from the
// table's positions. Run for mask and grids.
//
// Why the counts can be exact. Every vertex has an integer y and an x that is an odd
// multiple of 1/(2K) (K the lattice), and every visible edge spans an odd number dy of rows
// and an integer number of columns: then no lattice point lies on an edge (at a lattice row
// the edge's x minus a lattice x is an odd multiple of 1/(2K dy)), so no rasterisation
// tie-break is involved. The vertices also lie exactly on the sub-pixel snap
// grids of both backends (mask: 1/256 of a lattice step; grids: 1/256 of a grid texel,
// Tw/256 px, which divides 1/(2K) while K Tw <= 128), so float rounding in the transforms is
// snapped away.
#include <cmath>
#include <set>
#include <sstream>

#include <catch2/catch.hpp>

#include "test_mask_util.hpp"
#include "weave/samplepatterns/standard_tables.hpp"

using namespace weave;
using namespace weave::render;
using namespace weave::render::testing;

namespace {

constexpr int kWidth = 256;
constexpr int kHeight = 256; // the edges span kHeight + 1 rows: odd

// Stripes: triangle (x0, -1), (x0 + 5, -1), (x0 + 98, H), x0 = 10 i + (2 q + 1) / (2K) with
// q = 3 i mod K, so that the stripes' edges cross their rows at K different sub-pixel
// phases. Left and right edges have slopes 98/(H+1) and 93/(H+1); the top edge lies above
// the image.
std::vector<FlatTriangle> stripes(int lattice) {
    std::vector<FlatTriangle> triangles;
    for (int i = -10; i * 10 < kWidth; ++i) {
        const int q = ((3 * i) % lattice + lattice) % lattice;
        const double x0 = 10.0 * i + (2.0 * q + 1.0) / (2.0 * lattice);
        triangles.push_back({{x0, -1.0}, {x0 + 5.0, -1.0}, {x0 + 98.0, double(kHeight)}});
    }
    return triangles;
}

// The sign of the edge function of (a, b) at p: which side of the line p lies on.
double edgeFunction(glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

bool inside(const FlatTriangle& t, glm::dvec2 p) {
    const double e0 = edgeFunction(t.a, t.b, p), e1 = edgeFunction(t.b, t.c, p),
                 e2 = edgeFunction(t.c, t.a, p);
    return (e0 > 0 && e1 > 0 && e2 > 0) || (e0 < 0 && e1 < 0 && e2 < 0);
}

struct CellSamples {
    std::vector<glm::dvec2> offsets; // frac(pos_k) of the cell's samples
};

std::vector<CellSamples> cellSamples(const sp::InterleavedTable& table) {
    std::vector<CellSamples> cells(std::size_t(table.tileWidth) * std::size_t(table.tileHeight));
    for (const sp::Sample& s : table.samples) {
        const int cx = int(std::floor(s.pos[0])), cy = int(std::floor(s.pos[1]));
        cells[std::size_t(cy * table.tileWidth + cx)].offsets.push_back(
            {s.pos[0] - cx, s.pos[1] - cy});
    }
    return cells;
}

void checkEdgeLevels(const vulkan::Context& ctx, BackendKind backend,
                     const sp::InterleavedTable& table) {
    INFO(table.name << " through " << toString(backend));
    REQUIRE(table.lattice() * table.tileWidth <= 128); // the snap argument above
    const std::vector<FlatTriangle> triangles = stripes(table.lattice());
    BackendRun run(ctx, flatScene(triangles), backendSettings(backend, kWidth, kHeight, table));
    const FrameResult frame = run.render();
    REQUIRE(frame.image.width() == kWidth);

    const std::vector<CellSamples> cells = cellSamples(table);
    std::vector<std::set<int>> expectedLevels(cells.size()), renderedLevels(cells.size());
    std::size_t wrong = 0, notLevels = 0;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const std::size_t c =
                std::size_t((y % table.tileHeight) * table.tileWidth + x % table.tileWidth);
            const auto& offsets = cells[c].offsets;
            int covered = 0;
            for (const glm::dvec2& o : offsets) {
                const glm::dvec2 p{x + o.x, y + o.y};
                for (const FlatTriangle& t : triangles)
                    if (inside(t, p)) {
                        ++covered;
                        break;
                    }
            }
            expectedLevels[c].insert(covered);
            const double scaled = double(frame.image.at(x, y).r) * double(offsets.size());
            const int level = int(std::lround(scaled));
            if (std::abs(scaled - level) > 1e-3) {
                if (notLevels++ < 5)
                    UNSCOPED_INFO("pixel " << x << "," << y << " value " << scaled << " / N");
                continue;
            }
            renderedLevels[c].insert(level);
            if (level != covered && wrong++ < 5)
                UNSCOPED_INFO("pixel " << x << "," << y << ": " << level
                                       << " samples covered, expected " << covered << " of "
                                       << offsets.size());
        }
    CHECK(notLevels == 0);
    CHECK(wrong == 0);
    for (std::size_t c = 0; c < cells.size(); ++c) {
        const int n = int(cells[c].offsets.size());
        INFO("cell " << c << " with " << n << " samples");
        // The scene is rich enough: the CPU finds all N+1 levels in every cell...
        REQUIRE(int(expectedLevels[c].size()) == n + 1);
        // ...and so does the GPU, exactly those.
        CHECK(renderedLevels[c] == expectedLevels[c]);
    }
}

} // namespace

TEST_CASE_METHOD(ValidatedContext,
                 "cts: an edge sweeps through exactly N+1 coverage levels per cell",
                 "[mask][grids][cts]") {
    const std::vector<sp::InterleavedTable> tables = {
        sp::msaa4StandardTable(), testTable(1, 8),
        testTable(2, 4),          testTable(4, 4, sp::Method::BlueNoise),
        testTable(4, 16),         testTable(2, 2, sp::Method::Random)};
    for (const sp::InterleavedTable& table : tables) {
        checkEdgeLevels(ctx, BackendKind::Mask, table);
        checkEdgeLevels(ctx, BackendKind::Grids, table);
    }
}
