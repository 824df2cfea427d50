// The demo application's class, shared by its source files: demo_app.cpp (set-up, frames,
// HUD, outputs, the main loop) and demo_input.cpp (keys, mouse, scripted keys). Private to
// apps/demo; runDemo() in demo_app.hpp is the only entry point.
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "demo_options.hpp"
#include "frame_stats.hpp"
#include "hud.hpp"
#include "orbit_camera.hpp"
#include "pane.hpp"
#include "swapchain.hpp"
#include "weave/vk/context.hpp"
#include "weave/vk/device_capabilities.hpp"
#include "weave/vk/memory.hpp"
#include "window.hpp"
#include "window_events.hpp"

namespace weave::demo::detail {

using Clock = std::chrono::steady_clock;

inline constexpr int kDividerGrab = 6; // pixels either side of a divider that grab it

class DemoApp {
public:
    explicit DemoApp(const DemoOptions& options);
    ~DemoApp();
    int run();

private:
    // Set-up
    vulkan::ContextOptions contextOptions() const;
    void buildPanes(vk::Extent2D size);
    void createFrameSync();
    void installCallbacks();

    // Per frame
    bool handleResize();
    void update(double dt);
    void drawHud(double frameMs, double cpuMs);
    // Waits for the last submitted frame (counted as a GPU wait); throws VulkanError(what).
    void waitFrameDone(const char* what);
    bool drawFrame(bool screenshot);
    void recordFrame(const vk::raii::CommandBuffer& cmd, uint32_t index, bool screenshot);
    // The magnifier: a source square of every pane (under the mouse, inside the window)
    // and one inset per pane in a row along the top right, all in window pixels.
    struct Magnifier {
        int source = 0, sourceX = 0, sourceY = 0;
        int inset = 0, insetY = 0;
        std::vector<int> insetX;
    };
    Magnifier magnifierLayout() const;
    void recordMagnifier(const vk::raii::CommandBuffer& cmd, vk::Image target);
    void writeScreenshot(const std::string& path);
    void writePaneExrs(const std::string& prefix);
    std::string nextOutputName(const std::string& suffix);

    // Input
    void onKey(int key, int mods);
    void pressScripted(char c); // --keys
    // --events: applies `event` through GLFW, waits (bounded) for it to take effect, and
    // keeps what happened for --stats; says so on stderr when it did not take effect.
    void applyScripted(const WindowEvent& event);
    void onMouseButton(int button, int action);
    void onCursor(double x, double y);
    void onScroll(double dy);
    void setMessage(std::string text);
    int dividerX(int i) const; // i in [0, panes]; 0 and panes are the window edges
    void applyCamera();
    // The shutter of the frame at the demo clock: [sceneTime_, sceneTime_ + shutter length].
    scene::Shutter frameShutter() const;

    DemoOptions options_; // a copy: the default panes follow the loaded scene
    TableCatalogue catalogue_;
    scene::Scene baseScene_; // as loaded for sceneWidth_ x sceneHeight_
    int sceneWidth_ = 0, sceneHeight_ = 0;
    Window window_;
    std::optional<vulkan::Context> ctx_;
    std::shared_ptr<const vulkan::ValidationLog> log_;
    vk::raii::SurfaceKHR surface_ = nullptr;
    std::unique_ptr<Swapchain> swapchain_;
    std::unique_ptr<Hud> hud_;
    std::vector<std::unique_ptr<Pane>> panes_;
    std::optional<OrbitCamera> orbit_; // perspective scenes only
    vk::raii::CommandPool commandPool_ = nullptr;
    vk::raii::CommandBuffer commandBuffer_ = nullptr;
    vk::raii::Fence frameDone_ = nullptr;
    vk::raii::Semaphore acquired_ = nullptr;
    std::vector<vk::raii::Semaphore> rendered_; // one per swapchain image
    std::optional<vulkan::Buffer> readback_;

    // State
    std::vector<double> dividers_; // fractions of the width between panes, increasing
    int selected_ = 0;
    bool animating_ = false; // the camera orbit swings (o; --animate)
    // Scene time (moving scenes: the wheel, an animated glTF): every frame renders the shutter
    // [sceneTime_, sceneTime_ + shutterLength_]; the clock runs unless paused_ (space), in
    // wall-clock seconds = scene time units, or by kScriptedStep per frame under --frames.
    bool sceneMoves_ = false;
    double sceneTime_ = 0.0;
    double shownTime_ = 0.0; // the shutter open of the frame last rendered (HUD, --stats)
    double shutterLength_ = 0.0;
    bool paused_ = false;
    bool timeDirty_ = false;
    bool cameraDirty_ = false;
    bool showHelp_ = false;
    bool showHud_ = true;
    bool showDevice_ = false;               // the device page (d)
    vulkan::DeviceCapabilities deviceCaps_; // queried once at start-up
    bool magnifier_ = false;
    int magnifierZoom_ = 6;
    double cursorX_ = 0, cursorY_ = 0;
    int draggingDivider_ = -1;
    bool orbiting_ = false;
    std::string message_;
    Clock::time_point messageTime_;
    int outputCounter_ = 0;
    std::string pendingScreenshot_; // the p key: written after the next frame
    FrameStats stats_;
    // The current frame's presentation and HUD time (FrameStats), added up as it runs.
    Span framePresent_, frameHud_;
    int minimisedFrames_ = 0; // --frames counted while minimised, not rendered
    struct AppliedEvent {
        std::string text; // as written in --events
        EventOutcome outcome;
    };
    std::vector<AppliedEvent> appliedEvents_;
    std::vector<std::vector<double>> paneMs_, paneGpuMs_;
};

} // namespace weave::demo::detail
