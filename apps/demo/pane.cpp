#include "pane.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <tuple>

#include "weave/io/image.hpp"
#include "weave/samplepatterns/table_io.hpp"
#include "weave/vk/barriers.hpp"
#include "weave/vk/context.hpp"

namespace weave::demo {

namespace {

constexpr std::array<render::BackendKind, 5> kBackends = {
    render::BackendKind::Mask, render::BackendKind::Grids, render::BackendKind::Multipass,
    render::BackendKind::Ssaa, render::BackendKind::Msaa};
constexpr std::array<int, 7> kPatternSpps = {1, 2, 4, 8, 16, 32, 64};

bool takesTable(render::BackendKind kind) {
    return kind == render::BackendKind::Mask || kind == render::BackendKind::Grids ||
           kind == render::BackendKind::Multipass;
}

// Linear -> sRGB bytes through a table fine enough that neighbouring entries differ by at
// most one byte even near black, where the curve is steepest.
class SrgbEncoder {
public:
    SrgbEncoder() {
        for (std::size_t i = 0; i < kEntries; ++i)
            table_[i] = static_cast<std::uint8_t>(
                std::lround(255.0f * io::linearToSrgb(float(i) / float(kEntries - 1))));
    }
    std::uint8_t operator()(float linear) const {
        if (!(linear > 0.0f)) return 0; // also NaN
        if (linear >= 1.0f) return 255;
        return table_[static_cast<std::size_t>(linear * float(kEntries - 1) + 0.5f)];
    }

private:
    static constexpr std::size_t kEntries = 1 << 14;
    std::array<std::uint8_t, kEntries> table_{};
};

std::uint32_t u32(int v) {
    return static_cast<std::uint32_t>(v);
}

} // namespace

TableCatalogue TableCatalogue::load() {
    TableCatalogue catalogue;
    for (const std::string& name : sp::shippedTableNames()) {
        const sp::InterleavedTable table = sp::loadTable(name);
        catalogue.tables.push_back(
            {name, name.substr(0, name.find('-')), table.tileWidth, table.tileHeight,
             static_cast<int>(std::lround(table.samplesPerPixel())), table.dims.shortName()});
    }
    // In the order a user steps through them: by family, tile, dims, then samples per pixel
    // (the names alone sort accum-1x1-16 before accum-1x1-2).
    std::sort(catalogue.tables.begin(), catalogue.tables.end(), [](const Entry& a, const Entry& b) {
        return std::tie(a.family, a.tileWidth, a.tileHeight, a.dims, a.spp) <
               std::tie(b.family, b.tileWidth, b.tileHeight, b.dims, b.spp);
    });
    for (const PaneSpec& spec : defaultPanes())
        if (spec.table == "random") catalogue.hasRandom = true;
    return catalogue;
}

PaneScheme paneScheme(const DemoOptions& options, const PaneSpec& spec) {
    return {spec.table, spec.backend, resolve::parseFilter(options.filter), 4};
}

Pane::Pane(const vulkan::Context& ctx, const DemoOptions& options, PaneScheme scheme,
           const scene::Scene& scene, int width, int height, int index)
    : ctx_(ctx), options_(options), width_(width), height_(height), index_(index),
      scheme_(std::move(scheme)), lastTable_(scheme_.table.empty() ? "il-4x4-4" : scheme_.table) {
    session_ = makeSession(scheme_, scene);
    const render::FramePlan& plan = session_->plan();
    staging_ =
        vulkan::createBuffer(ctx_, vk::DeviceSize(plan.width) * vk::DeviceSize(plan.height) * 4,
                             vk::BufferUsageFlagBits::eTransferSrc, vulkan::MemoryUse::Upload,
                             "pane " + std::to_string(index_) + " staging");
    texture_ = vulkan::createImage(
        ctx_,
        {.format = vk::Format::eR8G8B8A8Unorm,
         .extent = {u32(plan.width), u32(plan.height)},
         .usage = vk::ImageUsageFlagBits::eTransferDst | vk::ImageUsageFlagBits::eTransferSrc},
        "pane " + std::to_string(index_) + " texture");
}

std::unique_ptr<render::RenderSession> Pane::makeSession(const PaneScheme& scheme,
                                                         const scene::Scene& scene) const {
    render::RenderRequest request = paneRequest(options_, {scheme.table, scheme.backend});
    request.settings.width = width_;
    request.settings.height = height_;
    request.settings.filter = scheme.filter;
    request.settings.spp = scheme.spp;
    return std::make_unique<render::RenderSession>(ctx_, request, scene);
}

void Pane::render() {
    static const SrgbEncoder encode;
    const auto start = std::chrono::steady_clock::now();
    frame_ = session_->renderFrame();
    std::uint8_t* out = reinterpret_cast<std::uint8_t*>(staging_.mapped);
    const io::Rgba* in = frame_.image.data();
    for (std::size_t i = 0; i < frame_.image.pixelCount(); ++i) {
        out[4 * i + 0] = encode(in[i].r);
        out[4 * i + 1] = encode(in[i].g);
        out[4 * i + 2] = encode(in[i].b);
        out[4 * i + 3] = 255;
    }
    renderMs_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    hasFrame_ = true;
}

void Pane::recordUpload(const vk::raii::CommandBuffer& cmd) {
    // The previous frame's blits read the texture: wait for them, then discard and refill.
    vulkan::imageBarrier(cmd, texture_,
                         {.srcStage = vk::PipelineStageFlagBits2::eBlit,
                          .srcAccess = {},
                          .oldLayout = vk::ImageLayout::eUndefined,
                          .dstStage = vk::PipelineStageFlagBits2::eCopy,
                          .dstAccess = vk::AccessFlagBits2::eTransferWrite,
                          .newLayout = vk::ImageLayout::eTransferDstOptimal});
    const vk::BufferImageCopy region(0, 0, 0, {vk::ImageAspectFlagBits::eColor, 0, 0, 1}, {0, 0, 0},
                                     {texture_.extent.width, texture_.extent.height, 1});
    cmd.copyBufferToImage(*staging_.buffer, *texture_.image, vk::ImageLayout::eTransferDstOptimal,
                          region);
    vulkan::imageBarrier(cmd, texture_,
                         {.srcStage = vk::PipelineStageFlagBits2::eCopy,
                          .srcAccess = vk::AccessFlagBits2::eTransferWrite,
                          .oldLayout = vk::ImageLayout::eTransferDstOptimal,
                          .dstStage = vk::PipelineStageFlagBits2::eBlit,
                          .dstAccess = vk::AccessFlagBits2::eTransferRead,
                          .newLayout = vk::ImageLayout::eTransferSrcOptimal});
}

std::optional<std::string> Pane::trySwitch(PaneScheme next) {
    try {
        std::unique_ptr<render::RenderSession> session = makeSession(next, session_->scene());
        session_ = std::move(session);
        scheme_ = std::move(next);
        if (!scheme_.table.empty()) lastTable_ = scheme_.table;
        hasFrame_ = false;
        return std::nullopt;
    } catch (const std::exception& e) {
        return std::string(e.what());
    }
}

// Each cycle tries the candidates in order from the current one and keeps the first that
// builds, so that one impossible combination (msaa at 8 spp, mask with a time table) does
// not block the key; the reasons of the skipped ones are dropped, the last is returned when
// none builds.
std::optional<std::string> Pane::cycleTable(const TableCatalogue& catalogue, int dir) {
    std::vector<std::string> names;
    for (const TableCatalogue::Entry& entry : catalogue.tables) names.push_back(entry.name);
    if (catalogue.hasRandom) names.push_back("random");
    const std::string current = scheme_.table.empty() ? lastTable_ : scheme_.table;
    const auto it = std::find(names.begin(), names.end(), current);
    const int n = static_cast<int>(names.size());
    int at = it == names.end() ? 0 : static_cast<int>(it - names.begin());
    std::optional<std::string> failure = "no table to switch to";
    for (int tries = 0; tries < n - 1; ++tries) {
        at = ((at + dir) % n + n) % n;
        PaneScheme next = scheme_;
        next.table = names[at];
        if (next.backend == "ssaa" || next.backend == "msaa") next.backend.clear();
        failure = trySwitch(next);
        if (!failure) return std::nullopt;
    }
    return failure;
}

std::optional<std::string> Pane::cycleSpp(const TableCatalogue& catalogue, int dir) {
    const render::FramePlan& plan = session_->plan();
    std::vector<PaneScheme> candidates;
    if (scheme_.table.empty() || scheme_.table == "random") {
        for (int spp : kPatternSpps) {
            PaneScheme next = scheme_;
            next.spp = spp;
            candidates.push_back(next);
        }
    } else {
        const auto self = std::find_if(catalogue.tables.begin(), catalogue.tables.end(),
                                       [&](const auto& e) { return e.name == scheme_.table; });
        if (self == catalogue.tables.end())
            return "spp: " + scheme_.table + " is not a shipped table";
        std::vector<TableCatalogue::Entry> family;
        for (const TableCatalogue::Entry& e : catalogue.tables)
            if (e.family == self->family && e.tileWidth == self->tileWidth &&
                e.tileHeight == self->tileHeight && e.dims == self->dims)
                family.push_back(e);
        std::sort(family.begin(), family.end(),
                  [](const auto& a, const auto& b) { return a.spp < b.spp; });
        for (const TableCatalogue::Entry& e : family) {
            PaneScheme next = scheme_;
            next.table = e.name;
            next.spp = e.spp;
            candidates.push_back(next);
        }
    }
    if (dir < 0) std::reverse(candidates.begin(), candidates.end());
    std::optional<std::string> failure = "spp: no other sample count for " + label();
    for (const PaneScheme& next : candidates) {
        const bool beyond = dir > 0 ? next.spp > plan.spp : next.spp < plan.spp;
        if (!beyond) continue;
        failure = trySwitch(next);
        if (!failure) return std::nullopt;
    }
    return failure;
}

std::optional<std::string> Pane::cycleFilter(int dir) {
    constexpr std::array<resolve::FilterKind, 5> kinds = {
        resolve::FilterKind::Box, resolve::FilterKind::Tent, resolve::FilterKind::Gaussian,
        resolve::FilterKind::Mitchell, resolve::FilterKind::Lanczos3};
    const int n = static_cast<int>(kinds.size());
    int at = static_cast<int>(std::find(kinds.begin(), kinds.end(), scheme_.filter.kind) -
                              kinds.begin());
    std::optional<std::string> failure;
    for (int tries = 0; tries < n - 1; ++tries) {
        at = ((at + dir) % n + n) % n;
        PaneScheme next = scheme_;
        next.filter.kind = kinds[at];
        failure = trySwitch(next);
        if (!failure) return std::nullopt;
    }
    return failure;
}

std::optional<std::string> Pane::cycleBackend(int dir) {
    const int n = static_cast<int>(kBackends.size());
    int at =
        static_cast<int>(std::find(kBackends.begin(), kBackends.end(), session_->plan().backend) -
                         kBackends.begin());
    std::optional<std::string> failure;
    for (int tries = 0; tries < n - 1; ++tries) {
        at = ((at + dir) % n + n) % n;
        PaneScheme next = scheme_;
        next.backend = render::toString(kBackends[at]);
        if (takesTable(kBackends[at])) {
            if (next.table.empty()) next.table = lastTable_;
        } else {
            next.table.clear();
            next.spp = session_->plan().spp;
        }
        failure = trySwitch(next);
        if (!failure) return std::nullopt;
    }
    return failure;
}

std::string Pane::label() const {
    const render::FramePlan& plan = session_->plan();
    return (plan.pattern.empty() ? std::string("-") : plan.pattern) + " " +
           render::toString(plan.backend) + " " + plan.filter.name();
}

} // namespace weave::demo
