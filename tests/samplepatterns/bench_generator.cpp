// Generator timings (Google Benchmark; not a test). The budget: a 4096-sample
// bluenoise table (16x16 tile, 16 spp, default lattice) in at most 2 s on 2 cores.
// Each benchmark also reports the delta and low-frequency energy of what it made.
#include <benchmark/benchmark.h>

#include "weave/samplepatterns/analysis.hpp"
#include "weave/samplepatterns/generator.hpp"

namespace {

using weave::sp::GeneratorOptions;
using weave::sp::Method;

void generate(benchmark::State& state, Method method, int tile, int spp, int bits) {
    GeneratorOptions o;
    o.method = method;
    o.tileWidth = o.tileHeight = tile;
    o.spp = spp;
    if (bits >= 0) o.subPixelBits = bits;
    weave::sp::InterleavedTable table;
    for (auto _ : state) {
        table = weave::sp::generateTable(o);
        benchmark::DoNotOptimize(table.samples.data());
    }
    const weave::sp::PatternStats s = weave::sp::analysePattern(table);
    state.counters["samples"] = double(s.samples);
    state.counters["subPixelBits"] = table.subPixelBits;
    state.counters["delta"] = s.delta;
    state.counters["lowFreq"] = s.lowFrequencyEnergy;
}

} // namespace

// The budgeted case, on the default (discrete) lattice path and on the fine continuous one.
BENCHMARK_CAPTURE(generate, bluenoise_16x16_16spp_default, Method::BlueNoise, 16, 16, -1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(generate, bluenoise_16x16_16spp_8bits, Method::BlueNoise, 16, 16, 8)
    ->Unit(benchmark::kMillisecond);
// Tiles small enough for the spectrum flattening pass (N <= 1024).
BENCHMARK_CAPTURE(generate, bluenoise_4x4_4spp_default, Method::BlueNoise, 4, 4, -1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(generate, bluenoise_16x16_4spp_default, Method::BlueNoise, 16, 4, -1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(generate, bluenoise_16x16_4spp_8bits, Method::BlueNoise, 16, 4, 8)
    ->Unit(benchmark::kMillisecond);
// The extreme size of DESIGN.md section 10.
BENCHMARK_CAPTURE(generate, bluenoise_64x64_16spp_default, Method::BlueNoise, 64, 16, -1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
// The other methods, for scale.
BENCHMARK_CAPTURE(generate, jitter_16x16_16spp, Method::Jitter, 16, 16, -1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(generate, halton_16x16_16spp, Method::Halton, 16, 16, -1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(generate, random_16x16_16spp, Method::Random, 16, 16, -1)
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
