// Not a test: a side-by-side timing of the mask backend against plain supersampling and the
// grids (hidden: run with `test_render "[.mask-bench]" -s`). Validation off, median of 3.
#include <algorithm>
#include <cstdio>

#include <catch2/catch.hpp>

#include "test_mask_util.hpp"
#include "weave/scene/scene_loader.hpp"

using namespace weave;
using namespace weave::render;
using namespace weave::render::testing;

TEST_CASE("mask vs ssaa and grids timings, fence, il-4x4-4", "[.mask-bench]") {
    vulkan::Context ctx(vulkan::withEnvironment({}));
    const sp::InterleavedTable table = testTable(4, 4, sp::Method::BlueNoise, 2001);
    for (const int size : {512, 1024}) {
        const scene::Scene s = scene::loadScene("fence", size, size);
        const auto time = [&](const char* label, RenderSettings settings) {
            BackendRun run(ctx, s, settings);
            run.render(); // warm-up
            std::vector<double> total, raster;
            FrameResult last;
            for (int i = 0; i < 3; ++i) {
                last = run.render();
                total.push_back(last.timings.totalMs);
                raster.push_back(last.timings.rasterMs);
            }
            std::sort(total.begin(), total.end());
            std::sort(raster.begin(), raster.end());
            std::printf("%4d^2 %-28s total %8.1f ms  raster %8.1f ms  shaded %llu\n", size, label,
                        total[1], raster[1],
                        static_cast<unsigned long long>(last.cost.samplesShaded));
        };
        for (const ShadingCost cost : {ShadingCost::Cheap, ShadingCost::Expensive}) {
            const bool cheap = cost == ShadingCost::Cheap;
            RenderSettings mask = maskSettings(size, size, table);
            mask.shadingCost = cost;
            time(cheap ? "mask per-sample cheap" : "mask per-sample expensive", mask);
            mask.shading = ShadingRate::PerPixel;
            time(cheap ? "mask per-pixel cheap" : "mask per-pixel expensive", mask);
            RenderSettings ssaa = backendSettings(BackendKind::Ssaa, size, size, std::nullopt);
            ssaa.shadingCost = cost;
            time(cheap ? "ssaa 4 cheap" : "ssaa 4 expensive", ssaa);
            RenderSettings grids = backendSettings(BackendKind::Grids, size, size, table);
            grids.shadingCost = cost;
            time(cheap ? "grids cheap" : "grids expensive", grids);
        }
    }
}
