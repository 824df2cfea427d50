#include "insets.hpp"

#include <algorithm>
#include <cmath>

#include "weave/compare/metrics.hpp"
#include "weave/io/image_io.hpp"

namespace weave::compare {

InsetPlan planInsets(const std::vector<const io::Image*>& images, const io::Image& reference) {
    const int w = reference.width(), h = reference.height();
    InsetPlan plan;
    plan.size = std::min({std::clamp(std::min(w, h) / 8, 8, 64), w, h});
    plan.zoom = std::max(1, 128 / plan.size);
    std::vector<double> total(reference.pixelCount(), 0.0);
    std::vector<float> all;
    for (const io::Image* image : images) {
        const std::vector<float> map = luminanceErrorMap(*image, reference);
        for (std::size_t i = 0; i < map.size(); ++i)
            if (std::isfinite(map[i])) total[i] += double(map[i]);
        all.insert(all.end(), map.begin(), map.end());
    }
    all.erase(std::remove_if(all.begin(), all.end(), [](float v) { return !std::isfinite(v); }),
              all.end());
    if (!all.empty()) {
        const auto at = all.begin() + std::ptrdiff_t(double(all.size() - 1) * 0.99);
        std::nth_element(all.begin(), at, all.end());
        plan.errorScale = double(*at);
    }
    plan.errorScale = std::max(plan.errorScale, 1e-6);

    // Summed-area table: the error of any square in O(1).
    std::vector<double> sat(std::size_t(w + 1) * std::size_t(h + 1), 0.0);
    const auto s = [&](int x, int y) -> double& {
        return sat[std::size_t(y) * std::size_t(w + 1) + std::size_t(x)];
    };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            s(x + 1, y + 1) = total[std::size_t(y) * std::size_t(w) + std::size_t(x)] +
                              s(x, y + 1) + s(x + 1, y) - s(x, y);
    const int stride = std::max(1, plan.size / 2);
    struct Candidate {
        double error;
        InsetRegion region;
    };
    std::vector<Candidate> candidates;
    for (int y = 0; y + plan.size <= h; y += stride)
        for (int x = 0; x + plan.size <= w; x += stride)
            candidates.push_back({s(x + plan.size, y + plan.size) - s(x, y + plan.size) -
                                      s(x + plan.size, y) + s(x, y),
                                  {x, y}});
    // Worst first; ties in scan order, so that the same images give the same insets.
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate& a, const Candidate& b) { return a.error > b.error; });
    for (const Candidate& c : candidates) {
        if (int(plan.regions.size()) == kInsetCount) break;
        const bool overlaps =
            std::any_of(plan.regions.begin(), plan.regions.end(), [&](const InsetRegion& r) {
                return std::abs(r.x - c.region.x) < plan.size &&
                       std::abs(r.y - c.region.y) < plan.size;
            });
        if (!overlaps) plan.regions.push_back(c.region);
    }
    return plan;
}

void writeErrorMap(const io::Image& image, const io::Image& reference, double errorScale,
                   const std::string& path) {
    const std::vector<float> map = luminanceErrorMap(image, reference);
    io::Image out(image.width(), image.height());
    for (std::size_t i = 0; i < map.size(); ++i) {
        // Non-finite errors in red: a broken sample must be visible, not black.
        if (!std::isfinite(map[i])) {
            out.data()[i] = {1, 0, 0, 1};
            continue;
        }
        const float v = float(std::min(1.0, double(map[i]) / errorScale));
        out.data()[i] = {v, v, v, 1};
    }
    io::writePng(out, path);
}

void writeInset(const io::Image& image, const InsetRegion& region, int size, int zoom,
                const std::string& path) {
    io::Image out(size * zoom, size * zoom);
    for (int y = 0; y < size * zoom; ++y)
        for (int x = 0; x < size * zoom; ++x)
            out.at(x, y) = image.at(region.x + x / zoom, region.y + y / zoom);
    io::writePng(out, path);
}

} // namespace weave::compare
