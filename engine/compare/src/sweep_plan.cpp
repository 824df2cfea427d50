#include "sweep_plan.hpp"

#include <algorithm>
#include <cmath>

#include "random_scheme.hpp"
#include "sweep_common.hpp"

namespace weave::compare {

namespace {

using render::BackendKind;

std::vector<Configuration> configurations(const SweepRequest& request, SceneKind kind,
                                          const resolve::Filter& filter) {
    std::vector<Configuration> out;
    // The given tables at their own spp, once per volume axis point.
    const auto addTables = [&](int planes, std::optional<render::FramebufferFormat> format) {
        for (const render::TableRequest& table : request.tables)
            for (BackendKind backend : request.backends)
                if (takesTable(backend))
                    out.push_back({"table",
                                   backend,
                                   int(std::lround(table.table->samplesPerPixel())),
                                   filter,
                                   table,
                                   1,
                                   planes,
                                   format,
                                   {}});
    };
    const auto addFor = [&](int spp, int planes, std::optional<render::FramebufferFormat> format) {
        for (Scheme scheme : request.schemes)
            for (BackendKind backend : request.backends) {
                if (!takesTable(backend)) continue;
                const bool random = scheme == Scheme::Random;
                Configuration c{toString(scheme),
                                backend,
                                spp,
                                filter,
                                render::requestTable(tableForScheme(scheme, spp, kind)),
                                random ? request.seeds : 1,
                                planes,
                                format,
                                {}};
                if (random) c.skipReason = randomSkipReason(kind);
                out.push_back(std::move(c));
            }
        for (BackendKind backend : request.backends) {
            if (backend == BackendKind::Ssaa)
                out.push_back({"regular", backend, spp, filter, {}, 1, planes, format, {}});
            if (backend == BackendKind::Msaa)
                out.push_back({"standard", backend, spp, filter, {}, 1, planes, format, {}});
        }
    };
    if (kind == SceneKind::Volume) {
        for (render::FramebufferFormat format : request.framebuffers)
            for (int planes : request.planes) {
                for (int spp : request.spp) addFor(spp, planes, format);
                addTables(planes, format);
            }
    } else {
        for (int spp : request.spp) addFor(spp, 0, std::nullopt);
        addTables(0, std::nullopt);
    }
    return out;
}

} // namespace

std::string Configuration::framebufferName() const {
    return framebuffer ? render::toString(*framebuffer) : "";
}

std::size_t FilterWork::patternFor(const std::string& tableName) const {
    for (std::size_t i = 0; i < patterns.size(); ++i)
        if (!patterns[i].hasTable() || patterns[i].table->name == tableName) return i;
    return 0;
}

int FilterWork::renderCount() const {
    return int(std::count_if(configurations.begin(), configurations.end(),
                             [](const Configuration& c) { return c.skipReason.empty(); }));
}

SweepPlan planSweep(const SweepRequest& request, SceneKind kind) {
    SweepPlan plan;
    const bool passReference =
        kind == SceneKind::Flat || kind == SceneKind::Lens || kind == SceneKind::Lit;
    plan.referenceSteps = passReference ? request.reference.spp / request.reference.passSpp : 1;
    for (const resolve::Filter& filter : request.filters) {
        FilterWork w{filter, configurations(request, kind, filter), {}, {}};
        if (!request.frames.empty()) {
            w.configurations.clear();
            w.sequences = temporalSequences(request, filter);
            for (const TemporalSequence& s : w.sequences)
                if (s.skipReason.empty())
                    plan.total += *std::max_element(request.frames.begin(), request.frames.end());
        }
        if (kind != SceneKind::Volume) w.patterns = {render::TableRequest{}};
        for (const Configuration& c : w.configurations) {
            if (c.skipReason.empty()) plan.total += c.seeds;
            const auto same = [&](const render::TableRequest& p) {
                return p.table->name == c.tableName();
            };
            if (kind == SceneKind::Volume && c.table.hasTable() && c.skipReason.empty() &&
                std::none_of(w.patterns.begin(), w.patterns.end(), same))
                w.patterns.push_back(c.table);
        }
        plan.total += plan.referenceSteps * int(w.patterns.size());
        plan.work.push_back(std::move(w));
    }
    return plan;
}

std::string describe(const SweepRequest& request, const Configuration& c) {
    std::string volume;
    if (c.framebuffer)
        volume = " " + std::to_string(c.planes) + " planes " + render::toString(*c.framebuffer);
    return c.scheme + "/" + render::toString(c.backend) + " " + std::to_string(c.spp) + " spp " +
           c.filter.name() + volume + " on " + sceneLabel(request.scene);
}

} // namespace weave::compare
