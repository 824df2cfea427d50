// The plan of a sweep (sweep.hpp), made before anything renders: per filter its
// configurations (or sequences over frames) and the patterns that need a reference of their
// own, and the progress steps of the whole. Private to weave_compare.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "weave/compare/sweep.hpp"
#include "weave/compare/temporal_sweep.hpp"

namespace weave::compare {

// One configuration of the sweep: a scheme (or the fixed pattern of ssaa / msaa) through
// one backend at one spp and filter (and, for volumes, planes and framebuffer).
struct Configuration {
    std::string scheme;
    render::BackendKind backend;
    int spp;
    resolve::Filter filter;
    // None (ssaa, msaa), a table (resolved once, render::requestTable), or random.
    render::TableRequest table;
    int seeds;      // renders: 1, or SweepRequest::seeds for random
    int planes = 0; // volumes only
    std::optional<render::FramebufferFormat> framebuffer;
    std::string skipReason; // not rendered at all: why (random on moving and volume scenes)

    // "" for none, "random", else the table's name (Reference::pattern of a volume's).
    std::string tableName() const { return table.hasTable() ? table.table->name : table.source; }
    // "" without a framebuffer (every scene but a volume), else its name.
    std::string framebufferName() const;
};

// Per filter: its configurations and the patterns that need a reference of their own.
struct FilterWork {
    resolve::Filter filter;
    std::vector<Configuration> configurations;
    // One default request (one reference for every row), or the xys tables of a volume
    // scene (a reference each).
    std::vector<render::TableRequest> patterns;
    // Over frames (temporal_sweep.hpp): the sequences instead of the configurations.
    std::vector<TemporalSequence> sequences;

    // The pattern (index in `patterns`) whose reference scores the rows of table `tableName`.
    std::size_t patternFor(const std::string& tableName) const;
    // The configurations that render (those without a skip reason): the filter's render units.
    int renderCount() const;
};

struct SweepPlan {
    std::vector<FilterWork> work; // in request order of the filters
    // Progress steps: every render (each seed), every frame of a sequence, and referenceSteps
    // for each reference.
    int total = 0;
    // A reference's steps: its passes for a flat, lens or lit scene, else 1.
    int referenceSteps = 1;
};

// `request` with its scene's defaults (withSceneDefaults), on a scene of `kind`.
SweepPlan planSweep(const SweepRequest& request, SceneKind kind);

// "interleaved/mask 4 spp box on fence" (and planes and framebuffer for a volume).
std::string describe(const SweepRequest& request, const Configuration& c);

} // namespace weave::compare
