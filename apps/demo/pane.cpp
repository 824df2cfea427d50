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

// Throws RenderError when the device cannot blit or copy a format the
// pane's encode needs (Vulkan requires all of them; a driver that lacks one says so here).
void requireFormat(const vulkan::Context& ctx, vk::Format format, vk::FormatFeatureFlags needed,
                   const char* use) {
    const vk::FormatFeatureFlags have =
        ctx.physicalDevice().getFormatProperties(format).optimalTilingFeatures;
    if ((have & needed) != needed)
        throw render::RenderError(ctx.info().name + " cannot use " + vk::to_string(format) +
                                  " for " + use + " (has " + vk::to_string(have) + ")");
}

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
    return {spec.table, spec.backend, resolve::parseFilter(options.filter), 4,
            temporal::TemporalMode::None};
}

temporal::TemporalOptions paneTemporalOptions(temporal::TemporalMode mode) {
    temporal::TemporalOptions options;
    options.mode = mode;
    return options;
}

Pane::Pane(const vulkan::Context& ctx, const DemoOptions& options, PaneScheme scheme,
           const scene::Scene& scene, int width, int height, int index)
    : ctx_(ctx), options_(options), width_(width), height_(height), index_(index),
      scheme_(std::move(scheme)), lastTable_(scheme_.table.empty() ? "il-4x4-4" : scheme_.table) {
    using F = vk::FormatFeatureFlagBits;
    requireFormat(ctx_, vk::Format::eR32G32B32A32Sfloat, F::eBlitSrc, "the encode's blit source");
    requireFormat(ctx_, vk::Format::eR8G8B8A8Srgb, F::eBlitDst | F::eTransferSrc,
                  "the encode's blit destination");
    requireFormat(ctx_, vk::Format::eR8G8B8A8Unorm, F::eBlitSrc | F::eTransferDst,
                  "the pane texture");
    using Usage = vk::ImageUsageFlagBits;
    const vk::Extent2D extent{u32(width_), u32(height_)};
    encoded_ = vulkan::createImage(ctx_,
                                   {.format = vk::Format::eR8G8B8A8Srgb,
                                    .extent = extent,
                                    .usage = Usage::eTransferDst | Usage::eTransferSrc},
                                   "pane " + std::to_string(index_) + " encoded");
    texture_ = vulkan::createImage(ctx_,
                                   {.format = vk::Format::eR8G8B8A8Unorm,
                                    .extent = extent,
                                    .usage = Usage::eTransferDst | Usage::eTransferSrc},
                                   "pane " + std::to_string(index_) + " texture");
    session_ = makeSession(scheme_, scene);
    makeTemporal();
}

void Pane::makeTemporal() {
    temporal_.reset();
    if (scheme_.temporal != temporal::TemporalMode::None)
        temporal_.emplace(ctx_, paneTemporalOptions(scheme_.temporal));
}

void Pane::cycleTemporal(int dir) {
    constexpr std::array<temporal::TemporalMode, 3> modes = {
        temporal::TemporalMode::None, temporal::TemporalMode::Mean, temporal::TemporalMode::Ema};
    const int at =
        static_cast<int>(std::find(modes.begin(), modes.end(), scheme_.temporal) - modes.begin());
    scheme_.temporal = modes[static_cast<std::size_t>((at + dir + 3) % 3)];
    makeTemporal(); // the pane's last frame has finished: nothing in flight uses the old one
}

void Pane::setCamera(const scene::Camera& camera) {
    session_->setCamera(camera);
    if (temporal_) temporal_->reset();
}

void Pane::setShutter(const scene::Shutter& shutter) {
    session_->setShutter(shutter);
    if (temporal_) temporal_->reset();
}

std::string Pane::temporalLabel() const {
    return paneTemporalOptions(scheme_.temporal).label();
}

io::Image Pane::downloadImage() const {
    return temporal_ ? temporal_->downloadOutput() : session_->downloadOutput();
}

std::unique_ptr<render::RenderSession> Pane::makeSession(const PaneScheme& scheme,
                                                         const scene::Scene& scene) {
    render::RenderRequest request = paneRequest(options_, {scheme.table, scheme.backend});
    request.settings.width = width_;
    request.settings.height = height_;
    request.settings.filter = scheme.filter;
    request.settings.spp = scheme.spp;
    auto session = std::make_unique<render::RenderSession>(ctx_, request, scene);
    session->setOutput(false,
                       [this](const vk::raii::CommandBuffer& cmd, const vulkan::Image& output,
                              vk::ImageLayout layout) { recordOutput(cmd, output, layout); });
    return session;
}

void Pane::render() {
    const auto start = std::chrono::steady_clock::now();
    frame_ = session_->renderFrame();
    renderMs_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    hasFrame_ = true;
}

void Pane::recordOutput(const vk::raii::CommandBuffer& cmd, const vulkan::Image& output,
                        vk::ImageLayout layout) {
    if (!temporal_) {
        recordEncode(cmd, output, layout);
        return;
    }
    // The pass reads the output after its last write and leaves the accumulated image in
    // GENERAL, its writes visible to the encode's blit (GpuTemporal::record's contract).
    temporal_->record(cmd, output, layout);
    recordEncode(cmd, *temporal_->output(), vk::ImageLayout::eGeneral);
}

void Pane::recordEncode(const vk::raii::CommandBuffer& cmd, const vulkan::Image& output,
                        vk::ImageLayout layout) const {
    using Stage = vk::PipelineStageFlagBits2;
    using Access = vk::AccessFlagBits2;
    using Layout = vk::ImageLayout;
    // The output as recordImageDownload reads it: after every write, back in its layout after.
    vulkan::imageBarrier(cmd, output,
                         {.srcStage = Stage::eAllCommands,
                          .srcAccess = Access::eMemoryWrite,
                          .oldLayout = layout,
                          .dstStage = Stage::eBlit,
                          .dstAccess = Access::eTransferRead,
                          .newLayout = Layout::eTransferSrcOptimal});
    // encoded_ was last read by this pane's previous frame's copy: wait for it, then discard.
    vulkan::imageBarrier(cmd, encoded_,
                         {.srcStage = Stage::eCopy,
                          .srcAccess = {},
                          .oldLayout = Layout::eUndefined,
                          .dstStage = Stage::eBlit,
                          .dstAccess = Access::eTransferWrite,
                          .newLayout = Layout::eTransferDstOptimal});
    const vk::ImageSubresourceLayers layer(vk::ImageAspectFlagBits::eColor, 0, 0, 1);
    const vk::Offset3D end{static_cast<int32_t>(output.extent.width),
                           static_cast<int32_t>(output.extent.height), 1};
    // Same size, nearest: one texel each, float -> sRGB by the destination's format.
    const vk::ImageBlit whole(layer, {{{0, 0, 0}, end}}, layer, {{{0, 0, 0}, end}});
    cmd.blitImage(*output.image, Layout::eTransferSrcOptimal, *encoded_.image,
                  Layout::eTransferDstOptimal, whole, vk::Filter::eNearest);
    vulkan::imageBarrier(cmd, output,
                         {.srcStage = Stage::eBlit,
                          .srcAccess = {}, // a read: later work need only wait
                          .oldLayout = Layout::eTransferSrcOptimal,
                          .dstStage = Stage::eAllCommands,
                          .dstAccess = Access::eMemoryRead | Access::eMemoryWrite,
                          .newLayout = layout});
    vulkan::imageBarrier(cmd, encoded_,
                         {.srcStage = Stage::eBlit,
                          .srcAccess = Access::eTransferWrite,
                          .oldLayout = Layout::eTransferDstOptimal,
                          .dstStage = Stage::eCopy,
                          .dstAccess = Access::eTransferRead,
                          .newLayout = Layout::eTransferSrcOptimal});
    // The texture was last read by the window's previous frame (its strip and magnifier
    // blits, earlier on this queue): wait for them, then discard and refill.
    vulkan::imageBarrier(cmd, texture_,
                         {.srcStage = Stage::eBlit,
                          .srcAccess = {},
                          .oldLayout = Layout::eUndefined,
                          .dstStage = Stage::eCopy,
                          .dstAccess = Access::eTransferWrite,
                          .newLayout = Layout::eTransferDstOptimal});
    // The sRGB bytes as they are into the UNORM texture (both 32-bit texels: compatible).
    cmd.copyImage(*encoded_.image, Layout::eTransferSrcOptimal, *texture_.image,
                  Layout::eTransferDstOptimal,
                  vk::ImageCopy(layer, {0, 0, 0}, layer, {0, 0, 0},
                                {encoded_.extent.width, encoded_.extent.height, 1}));
    vulkan::imageBarrier(cmd, texture_,
                         {.srcStage = Stage::eCopy,
                          .srcAccess = Access::eTransferWrite,
                          .oldLayout = Layout::eTransferDstOptimal,
                          .dstStage = Stage::eBlit,
                          .dstAccess = Access::eTransferRead,
                          .newLayout = Layout::eTransferSrcOptimal});
}

std::optional<std::string> Pane::trySwitch(PaneScheme next) {
    try {
        std::unique_ptr<render::RenderSession> session = makeSession(next, session_->scene());
        session_ = std::move(session);
        scheme_ = std::move(next);
        if (!scheme_.table.empty()) lastTable_ = scheme_.table;
        if (temporal_) temporal_->reset(); // another scheme: its frames do not mix with these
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
