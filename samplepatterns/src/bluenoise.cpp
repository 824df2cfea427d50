// Continuous blue-noise relaxation on the tile torus, and the snap of its result to the
// sub-pixel lattice (detail/relaxation.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_set>

#include "prng.hpp"
#include "weave/samplepatterns/detail/relaxation.hpp"

namespace weave::sp::detail {

namespace {

// In units of the hexagonal spacing d = sqrt(2 A / (sqrt(3) N)) of N points on area A.
// Neighbours closer than kRadius push apart with a force that falls linearly to zero at
// kRadius (soft disks); a radius a little above d fills the tile without crystallising.
constexpr double kRadius = 1.0;
constexpr double kStep = 0.25;       // displacement per unit force
constexpr double kMaxStep = 0.2;     // largest displacement per iteration
constexpr double kCoincident = 1e-9; // closer than this, the pair direction is undefined

double wrapInto(double v, double extent) {
    v -= extent * std::floor(v / extent);
    return v >= extent ? v - extent : v; // v = -tiny wraps to extent after rounding
}

double minImage(double d, double extent) {
    if (d > 0.5 * extent) return d - extent;
    if (d < -0.5 * extent) return d + extent;
    return d;
}

// Uniform bins of at least the interaction radius, rebuilt every iteration, so that each
// point only looks at its own and the 8 surrounding bins (fewer when the grid wraps).
class NeighbourGrid {
public:
    NeighbourGrid(double width, double height, double radius)
        : width_(width), height_(height), nx_(std::max(1, int(std::min(width / radius, 4096.0)))),
          ny_(std::max(1, int(std::min(height / radius, 4096.0)))) {
        for (int d : {-1, 0, 1}) {
            if (nx_ >= 3 || (d >= 0 && d < nx_)) xOffsets_.push_back(d);
            if (ny_ >= 3 || (d >= 0 && d < ny_)) yOffsets_.push_back(d);
        }
    }

    void build(const std::vector<Point>& points) {
        start_.assign(std::size_t(nx_) * ny_ + 1, 0);
        bins_.resize(points.size());
        for (std::size_t i = 0; i < points.size(); ++i) ++start_[binOf(points[i]) + 1];
        for (std::size_t b = 1; b < start_.size(); ++b) start_[b] += start_[b - 1];
        std::vector<std::size_t> fill(start_.begin(), start_.end() - 1);
        items_.resize(points.size());
        for (std::size_t i = 0; i < points.size(); ++i) {
            const std::size_t b = binOf(points[i]);
            bins_[i] = b;
            items_[fill[b]++] = i;
        }
    }

    // Calls f(j) for every point j in the bins around point i (including i itself).
    template <class F>
    void forNeighbours(std::size_t i, F&& f) const {
        const int bx = int(bins_[i] % std::size_t(nx_));
        const int by = int(bins_[i] / std::size_t(nx_));
        for (int oy : yOffsets_) {
            const int y = (by + oy + ny_) % ny_;
            for (int ox : xOffsets_) {
                const std::size_t b = std::size_t(y) * nx_ + std::size_t((bx + ox + nx_) % nx_);
                for (std::size_t s = start_[b]; s < start_[b + 1]; ++s) f(items_[s]);
            }
        }
    }

private:
    std::size_t binOf(const Point& p) const {
        const int bx = std::min(nx_ - 1, int(p[0] / width_ * nx_));
        const int by = std::min(ny_ - 1, int(p[1] / height_ * ny_));
        return std::size_t(by) * nx_ + std::size_t(bx);
    }

    double width_, height_;
    int nx_, ny_;
    std::vector<int> xOffsets_, yOffsets_;
    std::vector<std::size_t> start_, bins_, items_;
};

// A unit direction for a pair of coincident points: hashed from the pair and the
// iteration, so the push is reproducible and differs between pairs.
Point separatingDirection(std::size_t lower, std::size_t upper, int iteration) {
    const std::uint64_t h = hashMix(lower, upper, std::uint64_t(iteration));
    double x = double(h >> 40) / double(1 << 24) - 0.5;
    double y = double((h >> 16) & 0xffffff) / double(1 << 24) - 0.5;
    const double n = std::sqrt(x * x + y * y);
    if (n < 1e-6) return {1.0, 0.0};
    return {x / n, y / n};
}

} // namespace

void relaxContinuous(std::vector<Point>& points, int tileWidth, int tileHeight, int iterations,
                     bool keepInCells) {
    const double width = tileWidth, height = tileHeight;
    for (Point& p : points) {
        if (!std::isfinite(p[0]) || !std::isfinite(p[1])) p = {0.0, 0.0};
        p = {wrapInto(p[0], width), wrapInto(p[1], height)};
    }
    if (points.size() < 2) return;

    const double spacing =
        std::sqrt(2.0 * width * height / (std::sqrt(3.0) * double(points.size())));
    const double radius = kRadius * spacing;
    const double maxStep = kMaxStep * spacing;

    // A kept point may go up to the last double below its cell's right/bottom edge.
    std::vector<Point> cellMin(keepInCells ? points.size() : 0);
    for (std::size_t i = 0; i < cellMin.size(); ++i)
        cellMin[i] = {std::floor(points[i][0]), std::floor(points[i][1])};

    NeighbourGrid grid(width, height, radius);
    std::vector<Point> step(points.size());
    for (int it = 0; it < iterations; ++it) {
        grid.build(points);
        for (std::size_t i = 0; i < points.size(); ++i) {
            double fx = 0.0, fy = 0.0;
            grid.forNeighbours(i, [&](std::size_t j) {
                if (j == i) return;
                const double dx = minImage(points[i][0] - points[j][0], width);
                const double dy = minImage(points[i][1] - points[j][1], height);
                const double r2 = dx * dx + dy * dy;
                if (r2 >= radius * radius) return;
                const double r = std::sqrt(r2);
                const double force = 1.0 - r / radius;
                if (r < kCoincident * spacing) {
                    const Point u = separatingDirection(std::min(i, j), std::max(i, j), it);
                    const double sign = i < j ? 1.0 : -1.0;
                    fx += sign * force * u[0];
                    fy += sign * force * u[1];
                } else {
                    fx += force * dx / r;
                    fy += force * dy / r;
                }
            });
            double sx = kStep * spacing * fx, sy = kStep * spacing * fy;
            const double len = std::sqrt(sx * sx + sy * sy);
            if (len > maxStep) {
                sx *= maxStep / len;
                sy *= maxStep / len;
            }
            step[i] = {sx, sy};
        }
        for (std::size_t i = 0; i < points.size(); ++i) {
            Point& p = points[i];
            if (keepInCells) {
                const Point& lo = cellMin[i];
                p[0] = std::clamp(p[0] + step[i][0], lo[0], std::nextafter(lo[0] + 1.0, lo[0]));
                p[1] = std::clamp(p[1] + step[i][1], lo[1], std::nextafter(lo[1] + 1.0, lo[1]));
            } else {
                p = {wrapInto(p[0] + step[i][0], width), wrapInto(p[1] + step[i][1], height)};
            }
        }
    }
}

std::vector<std::uint64_t> snapToLattice(const std::vector<Point>& points, const Lattice& lattice,
                                         bool keepInCells) {
    const std::int64_t w = lattice.width(), h = lattice.height(), k = lattice.k;
    std::unordered_set<std::uint64_t> taken; // membership only: order never observed
    taken.reserve(points.size() * 2);
    std::vector<std::uint64_t> keys;
    keys.reserve(points.size());

    for (const Point& p : points) {
        const double sx = p[0] * double(k), sy = p[1] * double(k);
        const std::int64_t gx = std::clamp<std::int64_t>(std::int64_t(std::floor(sx)), 0, w - 1);
        const std::int64_t gy = std::clamp<std::int64_t>(std::int64_t(std::floor(sy)), 0, h - 1);
        // Inside the cell (keepInCells) or anywhere on the torus.
        const std::int64_t x0 = keepInCells ? gx / k * k : 0, x1 = keepInCells ? x0 + k : w;
        const std::int64_t y0 = keepInCells ? gy / k * k : 0, y1 = keepInCells ? y0 + k : h;
        const std::int64_t span = std::max(x1 - x0, y1 - y0);

        std::uint64_t best = lattice.key(gx, gy);
        if (taken.count(best)) {
            // Ring by ring (Chebyshev radius r) for the free point nearest to p; a point in
            // ring r is at least r - 1 lattice steps away, which bounds the search.
            double bestD2 = std::numeric_limits<double>::infinity();
            for (std::int64_t r = 1; r <= span; ++r) {
                if (double(r - 1) * double(r - 1) >= bestD2) break;
                for (std::int64_t oy = -r; oy <= r; ++oy) {
                    for (std::int64_t ox = -r; ox <= r; ox += (oy == -r || oy == r) ? 1 : 2 * r) {
                        std::int64_t cx = gx + ox, cy = gy + oy;
                        if (keepInCells) {
                            if (cx < x0 || cx >= x1 || cy < y0 || cy >= y1) continue;
                        } else {
                            cx = ((cx % w) + w) % w;
                            cy = ((cy % h) + h) % h;
                        }
                        const std::uint64_t key = lattice.key(cx, cy);
                        if (taken.count(key)) continue;
                        const double dx = sx - (double(gx + ox) + 0.5);
                        const double dy = sy - (double(gy + oy) + 0.5);
                        const double d2 = dx * dx + dy * dy;
                        if (d2 < bestD2) {
                            bestD2 = d2;
                            best = key;
                        }
                    }
                }
            }
            if (!std::isfinite(bestD2))
                throw std::logic_error("snapToLattice: no free lattice point (precondition)");
        }
        taken.insert(best);
        keys.push_back(best);
    }
    return keys;
}

} // namespace weave::sp::detail
