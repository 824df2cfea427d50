#include "weave/render/frame.hpp"

#include <array>
#include <utility>

namespace weave::render {

namespace {

constexpr std::array<std::pair<BackendKind, const char*>, 5> kBackendNames = {{
    {BackendKind::Mask, "mask"},
    {BackendKind::Grids, "grids"},
    {BackendKind::Multipass, "multipass"},
    {BackendKind::Ssaa, "ssaa"},
    {BackendKind::Msaa, "msaa"},
}};

} // namespace

std::string toString(BackendKind kind) {
    for (const auto& [k, name] : kBackendNames)
        if (k == kind) return name;
    return "unknown";
}

BackendKind parseBackend(const std::string& name) {
    std::string known;
    for (const auto& [k, n] : kBackendNames) {
        if (name == n) return k;
        known += known.empty() ? n : std::string(", ") + n;
    }
    throw RenderError("unknown backend '" + name + "' (known: " + known + ")");
}

PassTimings threeStampTimings(const std::vector<double>& ms) {
    if (ms.size() != 3)
        throw RenderError("threeStampTimings: " + std::to_string(ms.size()) + " timestamps, not 3");
    return {ms[1] - ms[0], ms[2] - ms[1], ms[2] - ms[0]};
}

nlohmann::json ModelledCost::toJson() const {
    return {{"primitives", primitives},
            {"candidates_tested", candidatesTested},
            {"samples_shaded", samplesShaded},
            {"resolve_bytes_read", resolveBytesRead},
            {"resolve_bytes_written", resolveBytesWritten}};
}

} // namespace weave::render
