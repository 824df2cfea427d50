#include "sweep_common.hpp"

namespace weave::compare {

using render::BackendKind;

bool takesTable(BackendKind kind) {
    return kind == BackendKind::Mask || kind == BackendKind::Grids ||
           kind == BackendKind::Multipass;
}

render::RenderRequest sweepRenderRequest(const SweepRequest& request, BackendKind backend, int spp,
                                         const resolve::Filter& filter) {
    render::RenderRequest r;
    r.scene = request.scene;
    r.settings.width = request.width;
    r.settings.height = request.height;
    r.settings.spp = spp;
    r.settings.filter = filter;
    r.backendName = render::toString(backend);
    r.context = request.context;
    return r;
}

SweepRow sweepRow(const SweepRequest& request, const std::string& scheme, BackendKind backend,
                  int spp, const resolve::Filter& filter, const render::TableRequest& table) {
    SweepRow row;
    row.scene = sceneLabel(request.scene);
    row.scheme = scheme;
    row.backend = render::toString(backend);
    row.filter = filter.name();
    row.spp = spp;
    row.width = request.width;
    row.height = request.height;
    if (table.hasTable()) {
        row.tileWidth = table.table->tileWidth;
        row.tileHeight = table.table->tileHeight;
        row.subPixelBits = table.table->subPixelBits;
    }
    return row;
}

} // namespace weave::compare
