#include "weave/volume/marschner_lobb.hpp"

#include <cmath>
#include <numbers>

namespace weave::volume {

double marschnerLobb(double x, double y, double z) {
    constexpr double pi = std::numbers::pi;
    const double r = std::sqrt(x * x + y * y);
    const double rhoR = std::cos(2.0 * pi * kMarschnerLobbFm * std::cos(pi * r / 2.0));
    return (1.0 - std::sin(pi * z / 2.0) + kMarschnerLobbAlpha * (1.0 + rhoR)) /
           (2.0 * (1.0 + kMarschnerLobbAlpha));
}

VoxelGrid sampleMarschnerLobb(int n) {
    if (n < 1 || n > kMaxVolumeSide)
        throw VolumeError("marschner-lobb: resolution " + std::to_string(n) + " must lie in [1, " +
                          std::to_string(kMaxVolumeSide) + "]");
    VoxelGrid grid;
    grid.dims = glm::ivec3(n);
    checkGridDims(grid.dims, "marschner-lobb: resolution " + std::to_string(n));
    grid.values.resize(grid.voxelCount());
    const auto centre = [n](int i) { return -1.0 + (i + 0.5) * 2.0 / n; };
    std::size_t index = 0;
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
                grid.values[index++] = float(marschnerLobb(centre(i), centre(j), centre(k)));
    return grid;
}

} // namespace weave::volume
