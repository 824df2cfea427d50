// Helpers of the CPU-only frame plan tests (test_motion_plan.cpp, test_shadows_plan.cpp).
#pragma once

#include <string>

#include <catch2/catch.hpp>

#include "weave/render/frame_plan.hpp"
#include "weave/samplepatterns/table_io.hpp"

namespace weave::render::testing {

// Settings for `backend` with the shipped (or file) table `table` ("" for none) at `spp`.
inline RenderSettings planSettings(BackendKind backend, const std::string& table, int spp = 16,
                                   int width = 64, int height = 64) {
    RenderSettings s;
    s.width = width;
    s.height = height;
    s.backend = backend;
    s.spp = spp;
    if (!table.empty()) s.table = sp::loadTable(table);
    return s;
}

// The message of the RenderError that planning `s` for `f` throws; fails the test if none.
inline std::string planError(const scene::SceneFeatures& f, const RenderSettings& s) {
    try {
        makeFramePlan(f, s);
    } catch (const RenderError& e) {
        return e.what();
    }
    FAIL("expected a RenderError");
    return {};
}

} // namespace weave::render::testing
