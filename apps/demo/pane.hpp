// One pane of the demo: a scheme (table, backend, filter, spp) rendered by its own
// RenderSession. Its frames stay on the GPU: the session records the pane's encode into the
// frame's own command buffer (RenderSession::setOutput), a blit of the RGBA32F output into an
// R8G8B8A8_SRGB image (the sRGB encode done by the format) and a copy of those bytes into the
// pane's R8G8B8A8_UNORM texture, from which the window's frame blits the pane's strip and its
// magnifier inset. The host reads a pane only for EXR output (downloadImage).
//
// A pane may resolve over frames (README "Over frames"): with a temporal mode other than
// none, a render::GpuTemporal records behind the session's output in the same command buffer
// and the pane shows (and writes as EXR) the accumulated image. The history holds for a still
// view only: a new camera, a new shutter, a new scheme or size starts it again.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "demo_options.hpp"
#include "weave/render/gpu_temporal.hpp"
#include "weave/render/session.hpp"
#include "weave/vk/memory.hpp"

namespace weave::demo {

// What a pane renders; the keys change one field at a time.
struct PaneScheme {
    std::string table;   // "" for ssaa / msaa
    std::string backend; // "" = the table's default
    resolve::Filter filter;
    int spp = 4; // ssaa / msaa and the random pattern; tables bring their own
    temporal::TemporalMode temporal = temporal::TemporalMode::None; // the a key cycles it
};

// The demo's temporal options for a mode: mean over 16 frames, ema with alpha 0.1 (the
// defaults of temporal::TemporalOptions).
temporal::TemporalOptions paneTemporalOptions(temporal::TemporalMode mode);

// The shipped tables (and the random pattern when the engine has one), to cycle through.
struct TableCatalogue {
    struct Entry {
        std::string name;
        std::string family; // "il", "accum", "msaa4" ...: the name's first word
        int tileWidth = 1, tileHeight = 1, spp = 0;
        std::string dims;
    };
    std::vector<Entry> tables;
    bool hasRandom = false;

    static TableCatalogue load();
};

class Pane {
public:
    // Builds the session for width x height (the scene made for that size); throws what
    // RenderSession throws.
    Pane(const vulkan::Context& ctx, const DemoOptions& options, PaneScheme scheme,
         const scene::Scene& scene, int width, int height, int index);

    // Renders one frame into the texture and keeps its FrameResult (timings, costs; no image).
    void render();
    // The last frame's linear RGBA32F image as shown (the accumulated one under a temporal
    // mode), read back now (EXR output).
    io::Image downloadImage() const;

    // Tries the scheme with one field changed; on failure keeps the current one and returns
    // the reason (shown in the HUD). dir is +1 or -1.
    std::optional<std::string> cycleTable(const TableCatalogue& catalogue, int dir);
    std::optional<std::string> cycleSpp(const TableCatalogue& catalogue, int dir);
    std::optional<std::string> cycleFilter(int dir);
    std::optional<std::string> cycleBackend(int dir);
    // none -> mean -> ema -> none (dir -1: backwards); the new mode starts a new history.
    void cycleTemporal(int dir);
    // A new camera for the session (perspective scenes); the history starts again.
    void setCamera(const scene::Camera& camera);
    // The next frame's shutter (moving scenes: the demo clock); the history starts again.
    void setShutter(const scene::Shutter& shutter);

    // "none", "mean16", "ema0.1".
    std::string temporalLabel() const;
    // Frames in the history since its last reset (0 without a temporal mode or before the
    // first frame), and how many times it has started again since the mode was chosen.
    std::uint64_t temporalFrames() const { return temporal_ ? temporal_->frames() : 0; }
    std::uint64_t temporalResets() const { return temporal_ ? temporal_->resets() : 0; }

    const PaneScheme& scheme() const { return scheme_; }
    const render::RenderSession& session() const { return *session_; }
    const render::FrameResult& lastFrame() const { return frame_; }
    double lastRenderMs() const { return renderMs_; } // wall time of render()
    bool hasFrame() const { return hasFrame_; }
    // sRGB bytes in R8G8B8A8_UNORM, in TRANSFER_SRC_OPTIMAL for the window's blits once the
    // pane has rendered; the next render() waits for those blits before it rewrites it.
    const vulkan::Image& texture() const { return texture_; }
    // "il-4x4-4 mask box" style label.
    std::string label() const;

private:
    std::optional<std::string> trySwitch(PaneScheme next);
    // A session for `scheme` over `scene` (which carries the current camera).
    std::unique_ptr<render::RenderSession> makeSession(const PaneScheme& scheme,
                                                       const scene::Scene& scene);
    // The session's output recorder: `output` (in `layout`) -> encoded_ -> texture_.
    void recordEncode(const vk::raii::CommandBuffer& cmd, const vulkan::Image& output,
                      vk::ImageLayout layout) const;
    // The session's output recorder: through the history first under a temporal mode.
    void recordOutput(const vk::raii::CommandBuffer& cmd, const vulkan::Image& output,
                      vk::ImageLayout layout);
    // temporal_ for scheme_.temporal (none: no pass at all), a new history.
    void makeTemporal();

    const vulkan::Context& ctx_;
    const DemoOptions& options_;
    int width_ = 0, height_ = 0;
    int index_ = 0;
    PaneScheme scheme_;
    std::string lastTable_; // the table to return to when cycling back from ssaa / msaa
    std::unique_ptr<render::RenderSession> session_;
    std::optional<render::GpuTemporal> temporal_; // scheme_.temporal other than none
    render::FrameResult frame_;
    double renderMs_ = 0;
    bool hasFrame_ = false;
    vulkan::Image encoded_; // R8G8B8A8_SRGB: the blit's encode
    vulkan::Image texture_; // R8G8B8A8_UNORM: the same bytes, blitted as they are
};

// The scheme of a --panes spec with the shared filter.
PaneScheme paneScheme(const DemoOptions& options, const PaneSpec& spec);

} // namespace weave::demo
