// The zoomed insets of index.html: the regions where the images of one group (same filter
// and spp) are worst, picked from their error maps, and the PNGs that show them.
#pragma once

#include <string>
#include <vector>

#include "weave/io/image.hpp"

namespace weave::compare {

struct InsetRegion {
    int x = 0; // upper-left pixel
    int y = 0;
};

struct InsetPlan {
    int size = 0; // side of every region, pixels: min(W, H) / 8 clamped to [8, 64], <= W, H
    int zoom = 1; // nearest-neighbour magnification: about 128 px per inset
    double errorScale = 1;            // error maps are |error| / errorScale (white at 1)
    std::vector<InsetRegion> regions; // at most kInsetCount, not overlapping, worst first
};

inline constexpr int kInsetCount = 2;

// The regions of largest luminance error summed over `images` against `reference`, scanned
// on a grid of half the region size; errorScale the 99th percentile of those errors (so
// that a few extreme pixels do not turn every map black), at least 1e-6.
InsetPlan planInsets(const std::vector<const io::Image*>& images, const io::Image& reference);

void writeErrorMap(const io::Image& image, const io::Image& reference, double errorScale,
                   const std::string& path);
void writeInset(const io::Image& image, const InsetRegion& region, int size, int zoom,
                const std::string& path);

} // namespace weave::compare
