// What `weave pattern info` and `weave pattern spectrum` show of a table.
#pragma once

#include <cstdint>
#include <vector>

#include "weave/samplepatterns/analysis.hpp"
#include "weave/samplepatterns/table.hpp"

namespace weave::sp {

// One JSON object: name, tile, samples, samples_per_pixel, subPixelBits, dims, generator,
// per_cell {min, max}, min_distance_px, delta, mean_nn_distance, low_frequency_energy,
// screen_peak (the highest non-DC bin of the default screen periodogram) and its region.
nlohmann::json describeTable(const InterleavedTable& table);

// The screen region a periodogram is taken over, and how far out it looks.
struct SpectrumView {
    int periods = 0;         // region side in units of lcm(Tw, Th); 0: the region nearest 64 px
    double maxFrequency = 0; // cycles per pixel; 0: min(2 sqrt(spp), K/2), K the lattice rate
};

// The pattern tiled over the screen region of `view` (the paper's Figure 1), so that tables
// of different tile sizes are compared over the same number of pixels.
Periodogram screenPeriodogram(const InterleavedTable& table, const SpectrumView& view);
int defaultPeriods(const InterleavedTable& table);

struct GrayImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels; // row-major, top row = highest ky
};

// log10 of the power, one square of pixels per frequency bin (enlarged to at least 512 px a
// side), mapped linearly from [-1, 5] to black .. white with a fixed scale so that pictures of
// different tables compare; bins without power are black, the DC bin is mid grey (a landmark
// for the centre, its power N left out). Each bin with power is drawn as a square of
// 2 dotRadius + 1 bins (a max filter) so that isolated peaks can be seen.
GrayImage renderLogPeriodogram(const Periodogram& periodogram, int dotRadius = 0);
// The dot radius for a tiled periodogram of `table`: at most a third of the peak spacing.
int spectrumDotRadius(const InterleavedTable& table, const Periodogram& periodogram);

} // namespace weave::sp
