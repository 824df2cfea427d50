// What the sweep of stills (sweep_rows.cpp) and the sweep over frames (temporal_sweep.cpp)
// share: which backends take a table, the render request of a configuration and a row's
// identity. Private to weave_compare.
#pragma once

#include <string>

#include "weave/compare/sweep.hpp"

namespace weave::compare {

// mask, grids and multipass take a table; ssaa and msaa sample their own fixed pattern.
bool takesTable(render::BackendKind kind);

// The sweep's scene at its size, `spp` and `filter` through `backend`, on the sweep's context
// options. The caller adds the table and what else its render needs (planes, seed, repeat).
render::RenderRequest sweepRenderRequest(const SweepRequest& request, render::BackendKind backend,
                                         int spp, const resolve::Filter& filter);

// A row of `scheme` through `backend` at `spp` and `filter` on the sweep's scene and size,
// with the tile and sub-pixel bits of `table` when it has a table; nothing measured yet.
SweepRow sweepRow(const SweepRequest& request, const std::string& scheme,
                  render::BackendKind backend, int spp, const resolve::Filter& filter,
                  const render::TableRequest& table);

} // namespace weave::compare
