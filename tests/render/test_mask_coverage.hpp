// Exact pixel coverage of flat triangles (DESIGN.md section 6's analytic reference for flat
// 2D scenes): the area of the triangles inside each pixel square, by polygon clipping.
#pragma once

#include <cmath>
#include <vector>

#include <glm/glm.hpp>

#include "test_mask_util.hpp"

namespace weave::render::testing {

using Polygon = std::vector<glm::dvec2>;

// Sutherland-Hodgman against the half-plane dot(p, n) <= d.
inline Polygon clip(const Polygon& poly, glm::dvec2 n, double d) {
    Polygon out;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const glm::dvec2 a = poly[i], b = poly[(i + 1) % poly.size()];
        const double da = glm::dot(a, n) - d, db = glm::dot(b, n) - d;
        if (da <= 0) out.push_back(a);
        if ((da < 0) != (db < 0) && da != db) out.push_back(a + (b - a) * (da / (da - db)));
    }
    return out;
}

inline double area(const Polygon& poly) {
    double twice = 0;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const glm::dvec2 a = poly[i], b = poly[(i + 1) % poly.size()];
        twice += a.x * b.y - b.x * a.y;
    }
    return std::abs(twice) / 2;
}

inline double coveredArea(const std::vector<FlatTriangle>& triangles, int x, int y) {
    double sum = 0;
    for (const FlatTriangle& t : triangles) {
        Polygon p = {t.a, t.b, t.c};
        p = clip(p, {-1, 0}, -x);
        p = clip(p, {1, 0}, x + 1);
        p = clip(p, {0, -1}, -y);
        p = clip(p, {0, 1}, y + 1);
        if (p.size() >= 3) sum += area(p);
    }
    return sum;
}

} // namespace weave::render::testing
