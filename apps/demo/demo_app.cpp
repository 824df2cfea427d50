#include "demo_app.hpp"

#include "demo_app_impl.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hud.hpp"
#include "orbit_camera.hpp"
#include "pane.hpp"
#include "swapchain.hpp"
#include "weave/io/image_io.hpp"
#include "weave/scene/scene_loader.hpp"
#include "weave/vk/barriers.hpp"
#include "weave/vk/context.hpp"
#include "weave/vk/memory.hpp"
#include "window.hpp"

namespace weave::demo {

namespace {

// Scene time per frame under --frames (instead of the wall clock), so that scripted
// screenshots of moving scenes do not depend on the machine's speed.
constexpr double kScriptedStep = 1.0 / 30.0;

} // namespace

namespace detail {

DemoApp::DemoApp(const DemoOptions& options)
    : options_(options), catalogue_(TableCatalogue::load()),
      baseScene_(scene::loadScene(options.scene, options.width, options.height)),
      sceneWidth_(options.width), sceneHeight_(options.height),
      window_(options.width, options.height, "weave-demo: " + options.scene) {
    ctx_.emplace(vulkan::withEnvironment(contextOptions()));
    log_ = ctx_->sharedValidationLog();
    deviceCaps_ = vulkan::queryDeviceCapabilities(ctx_->physicalDevice());
    surface_ = window_.createSurface(ctx_->instance());
    swapchain_ = std::make_unique<Swapchain>(*ctx_, surface_, window_.framebufferSize());
    animating_ = options.animate;
    sceneMoves_ = baseScene_.features().hasMotion;
    sceneTime_ = baseScene_.shutter.open;
    shutterLength_ = baseScene_.shutter.close - baseScene_.shutter.open;
    if (baseScene_.camera.type == scene::CameraType::perspective) orbit_.emplace(baseScene_.camera);
    if (options_.panesFromDefault) options_.panes = defaultPanesFor(baseScene_.features());
    const int n = static_cast<int>(options_.panes.size());
    for (int i = 1; i < n; ++i) dividers_.push_back(double(i) / n);
    buildPanes(swapchain_->extent());
    createFrameSync();
    installCallbacks(); // before the HUD, which chains its own after ours
    hud_ = std::make_unique<Hud>(*ctx_, window_.handle(), *swapchain_);
}

DemoApp::~DemoApp() {
    if (ctx_) ctx_->waitIdle();
}

vulkan::ContextOptions DemoApp::contextOptions() const {
    vulkan::ContextOptions o;
    o.device = options_.device;
    o.validation = options_.validate;
    o.applicationName = "weave-demo";
    o.instanceExtensions = Window::requiredInstanceExtensions();
    o.deviceExtensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
    o.presentSupport = &Window::presentSupport;
    return o;
}

void DemoApp::buildPanes(vk::Extent2D size) {
    const int w = static_cast<int>(size.width), h = static_cast<int>(size.height);
    std::vector<PaneScheme> schemes;
    if (panes_.empty()) {
        for (const PaneSpec& spec : options_.panes) schemes.push_back(paneScheme(options_, spec));
    } else {
        for (const auto& pane : panes_) schemes.push_back(pane->scheme());
    }
    // Built-in scenes are made for a size and file scenes frame their camera for its aspect.
    if (w != sceneWidth_ || h != sceneHeight_) {
        baseScene_ = scene::loadScene(options_.scene, w, h);
        sceneWidth_ = w;
        sceneHeight_ = h;
    }
    scene::Scene current = baseScene_;
    if (orbit_) current.camera = orbit_->camera();
    current.shutter = frameShutter();
    ctx_->waitIdle();
    panes_.clear();
    for (std::size_t i = 0; i < schemes.size(); ++i)
        panes_.push_back(std::make_unique<Pane>(*ctx_, options_, schemes[i], current, w, h,
                                                static_cast<int>(i)));
    paneMs_.assign(panes_.size(), {});
    paneGpuMs_.assign(panes_.size(), {});
    cameraDirty_ = false;
    timeDirty_ = false;
}

scene::Shutter DemoApp::frameShutter() const {
    return {sceneTime_, sceneTime_ + shutterLength_};
}

void DemoApp::createFrameSync() {
    const vk::raii::Device& device = ctx_->device();
    commandPool_ = vk::raii::CommandPool(
        device, vk::CommandPoolCreateInfo(vk::CommandPoolCreateFlagBits::eResetCommandBuffer,
                                          ctx_->queueFamily()));
    commandBuffer_ = std::move(vk::raii::CommandBuffers(
        device,
        vk::CommandBufferAllocateInfo(*commandPool_, vk::CommandBufferLevel::ePrimary, 1))[0]);
    ctx_->name(commandBuffer_, "demo frame");
    frameDone_ = vk::raii::Fence(device, vk::FenceCreateInfo(vk::FenceCreateFlagBits::eSignaled));
    acquired_ = vk::raii::Semaphore(device, vk::SemaphoreCreateInfo());
    ctx_->name(acquired_, "image acquired");
    rendered_.clear();
    for (uint32_t i = 0; i < swapchain_->imageCount(); ++i) {
        rendered_.emplace_back(device, vk::SemaphoreCreateInfo());
        ctx_->name(rendered_.back(), "image " + std::to_string(i) + " rendered");
    }
}

void DemoApp::installCallbacks() {
    GLFWwindow* w = window_.handle();
    glfwSetWindowUserPointer(w, this);
    glfwSetKeyCallback(w, [](GLFWwindow* win, int key, int, int action, int mods) {
        if (action != GLFW_RELEASE && !Hud::wantsKeyboard())
            static_cast<DemoApp*>(glfwGetWindowUserPointer(win))->onKey(key, mods);
    });
    glfwSetMouseButtonCallback(w, [](GLFWwindow* win, int button, int action, int) {
        static_cast<DemoApp*>(glfwGetWindowUserPointer(win))->onMouseButton(button, action);
    });
    glfwSetCursorPosCallback(w, [](GLFWwindow* win, double x, double y) {
        static_cast<DemoApp*>(glfwGetWindowUserPointer(win))->onCursor(x, y);
    });
    glfwSetScrollCallback(w, [](GLFWwindow* win, double, double dy) {
        if (!Hud::wantsMouse()) static_cast<DemoApp*>(glfwGetWindowUserPointer(win))->onScroll(dy);
    });
}

int DemoApp::dividerX(int i) const {
    const int width = static_cast<int>(swapchain_->extent().width);
    if (i <= 0) return 0;
    if (i >= static_cast<int>(panes_.size())) return width;
    return static_cast<int>(std::lround(dividers_[i - 1] * width));
}

void DemoApp::setMessage(std::string text) {
    message_ = std::move(text);
    messageTime_ = Clock::now();
    std::fprintf(stderr, "weave-demo: %s\n", message_.c_str());
}

std::string DemoApp::nextOutputName(const std::string& suffix) {
    std::filesystem::path p;
    do {
        p = std::filesystem::path(options_.outputDir) /
            ("weave-demo-" + std::to_string(outputCounter_++) + suffix);
    } while (std::filesystem::exists(p) || std::filesystem::exists(p.string() + "_0.exr"));
    return p.string();
}

bool DemoApp::handleResize() {
    if (window_.minimised()) return false; // nothing to draw into, or nobody to see it
    const vk::Extent2D size = window_.framebufferSize();
    const vk::Extent2D current = swapchain_->extent();
    if (swapchain_->needsRecreate() || size != current) {
        swapchain_->recreate(size);
        hud_->swapchainRecreated(*swapchain_);
        if (rendered_.size() != swapchain_->imageCount()) createFrameSync();
        readback_.reset();
    }
    const render::FramePlan& plan = panes_.front()->session().plan();
    const vk::Extent2D extent = swapchain_->extent();
    if (static_cast<uint32_t>(plan.width) != extent.width ||
        static_cast<uint32_t>(plan.height) != extent.height)
        buildPanes(extent);
    return true;
}

void DemoApp::applyCamera() {
    if (!orbit_) return;
    const scene::Camera camera = orbit_->camera();
    for (auto& pane : panes_) pane->setCamera(camera);
}

void DemoApp::update(double dt) {
    const double step = options_.frames > 0 ? kScriptedStep : dt;
    if (animating_ && orbit_ && !paused_) {
        orbit_->advance(step);
        cameraDirty_ = true;
    }
    if (cameraDirty_) {
        applyCamera();
        cameraDirty_ = false;
    }
    if (timeDirty_) {
        // Each session rewrites its posed vertices and per-layer poses for the new moment
        // (RenderSession::setShutter); pipelines and tables stay.
        for (auto& pane : panes_) pane->setShutter(frameShutter());
        timeDirty_ = false;
    }
    for (std::size_t i = 0; i < panes_.size(); ++i) {
        panes_[i]->render();
        paneMs_[i].push_back(panes_[i]->lastRenderMs());
        paneGpuMs_[i].push_back(panes_[i]->lastFrame().timings.totalMs);
    }
    // The clock moves after the frame, so the first frame shows the scene's own shutter.
    shownTime_ = sceneTime_;
    if (sceneMoves_ && !paused_) {
        sceneTime_ += step;
        timeDirty_ = true;
    }
}

void DemoApp::waitFrameDone(const char* what) {
    const auto start = Clock::now();
    if (ctx_->device().waitForFences(*frameDone_, VK_TRUE, UINT64_MAX) != vk::Result::eSuccess)
        throw vulkan::VulkanError(what);
    ctx_->addGpuWait(Clock::now() - start);
}

bool DemoApp::drawFrame(bool screenshot) {
    const vk::raii::Device& device = ctx_->device();
    waitFrameDone("the previous frame did not finish");
    const std::optional<uint32_t> index =
        timed(framePresent_, [&] { return swapchain_->acquire(*acquired_); });
    if (!index) return false; // out of date: recreated at the top of the next iteration
    device.resetFences(*frameDone_);
    if (screenshot && !readback_) {
        const vk::Extent2D e = swapchain_->extent();
        readback_ = vulkan::createBuffer(*ctx_, vk::DeviceSize(e.width) * e.height * 4,
                                         vk::BufferUsageFlagBits::eTransferDst,
                                         vulkan::MemoryUse::Readback, "screenshot readback");
    }
    commandBuffer_.reset();
    recordFrame(commandBuffer_, *index, screenshot);
    const vk::SemaphoreSubmitInfo wait(*acquired_, 0, vk::PipelineStageFlagBits2::eAllCommands);
    const vk::CommandBufferSubmitInfo command(*commandBuffer_);
    const vk::SemaphoreSubmitInfo signal(*rendered_[*index], 0,
                                         vk::PipelineStageFlagBits2::eAllCommands);
    ctx_->queue().submit2(vk::SubmitInfo2({}, wait, command, signal), *frameDone_);
    timed(framePresent_, [&] { swapchain_->present(*index, *rendered_[*index]); });
    return true;
}

void DemoApp::writeScreenshot(const std::string& path) {
    waitFrameDone("the screenshot frame did not finish");
    const vk::Extent2D e = swapchain_->extent();
    const bool bgra = swapchain_->format() == vk::Format::eB8G8R8A8Unorm;
    const auto* src = reinterpret_cast<const std::uint8_t*>(readback_->mapped);
    std::vector<std::uint8_t> rgb(std::size_t(e.width) * e.height * 3);
    for (std::size_t i = 0; i < std::size_t(e.width) * e.height; ++i) {
        rgb[3 * i + 0] = src[4 * i + (bgra ? 2 : 0)];
        rgb[3 * i + 1] = src[4 * i + 1];
        rgb[3 * i + 2] = src[4 * i + (bgra ? 0 : 2)];
    }
    io::writePng8(rgb, static_cast<int>(e.width), static_cast<int>(e.height), 3, path);
    setMessage("wrote " + path);
}

void DemoApp::writePaneExrs(const std::string& prefix) {
    std::string written;
    for (std::size_t i = 0; i < panes_.size(); ++i) {
        if (!panes_[i]->hasFrame()) continue;
        const std::string path = prefix + "_" + std::to_string(i) + ".exr";
        io::writeExr(panes_[i]->downloadImage(), path);
        written += (written.empty() ? "" : ", ") + path;
    }
    setMessage("wrote " + written);
}

int DemoApp::run() {
    int frame = 0;
    int keyFrame = -1; // the frame whose --keys key was pressed (a frame can run twice)
    std::vector<bool> applied(options_.events.size(), false);
    // --events up to this frame, those before the frame's size check or those after it.
    auto applyEvents = [&](bool late) {
        for (std::size_t i = 0; i < options_.events.size(); ++i) {
            const WindowEvent& event = options_.events[i];
            if (applied[i] || event.frame > frame || event.late != late) continue;
            applyScripted(event);
            applied[i] = true;
        }
    };
    bool lastMinimised = false;
    auto last = Clock::now();
    double frameMs = 0, cpuMs = 0; // the previous frame's, shown by the HUD
    while (!window_.shouldClose() && (options_.frames == 0 || frame < options_.frames)) {
        applyEvents(false);
        glfwPollEvents();
        if (!handleResize()) {
            if (options_.frames > 0) {
                // Scripted: the frame passes unrendered, paced like one, so that the run goes
                // on to its scripted restore and ends.
                glfwWaitEventsTimeout(kScriptedStep);
                ++minimisedFrames_;
                lastMinimised = ++frame == options_.frames;
            } else {
                glfwWaitEvents(); // sleep until something happens
            }
            last = Clock::now();
            continue;
        }
        applyEvents(true);
        const auto now = Clock::now();
        const Span frameStart = spanNow();
        const std::chrono::nanoseconds waitedBefore = ctx_->gpuWaitTime();
        framePresent_ = frameHud_ = {};
        const double dt = std::chrono::duration<double>(now - last).count();
        last = now;
        if (frame < static_cast<int>(options_.keys.size()) && keyFrame != frame) {
            pressScripted(options_.keys[frame]);
            keyFrame = frame;
        }
        update(dt);
        timed(frameHud_, [&] { drawHud(frameMs, cpuMs); });
        const bool lastFrame = options_.frames > 0 && frame + 1 == options_.frames;
        const bool byKey = !pendingScreenshot_.empty();
        const std::string shot = byKey ? pendingScreenshot_ : lastFrame ? options_.screenshot : "";
        if (!drawFrame(!shot.empty())) {
            ImGui::EndFrame();
            continue;
        }
        if (!shot.empty()) {
            writeScreenshot(shot);
            pendingScreenshot_.clear();
            if (byKey && lastFrame && !options_.screenshot.empty())
                continue; // --screenshot: the next
        }
        stats_.add({.whole = spanNow() - frameStart,
                    .present = framePresent_,
                    .hud = frameHud_,
                    .gpuWait = ctx_->gpuWaitTime() - waitedBefore});
        frameMs = stats_.lastWallMs();
        cpuMs = stats_.lastCpuMs();
        ++frame;
    }
    ctx_->waitIdle();
    if (lastMinimised && !options_.screenshot.empty())
        setMessage("the window was minimised at the last frame: no screenshot " +
                   options_.screenshot + " (a scripted restore had no effect?)");
    if (!options_.paneExr.empty()) writePaneExrs(options_.paneExr);
    if (options_.stats) {
        nlohmann::json j;
        j["device"] = ctx_->info().name;
        j["driver"] = ctx_->info().driverInfo;
        j["width"] = swapchain_->extent().width;
        j["height"] = swapchain_->extent().height;
        j["frames"] = stats_.frames();
        stats_.writeJson(j);
        j["animating"] = animating_;
        j["scene_moves"] = sceneMoves_;
        j["paused"] = paused_;
        j["scene_time"] = shownTime_; // the shutter open of the last frame
        j["minimised_frames"] = minimisedFrames_;
        j["device_page"] = showDevice_;
        const Swapchain::Counts& counts = swapchain_->counts();
        j["swapchain"] = {{"recreated", counts.recreated},
                          {"out_of_date", counts.outOfDate},
                          {"suboptimal", counts.suboptimal}};
        j["events"] = nlohmann::json::array();
        for (const AppliedEvent& e : appliedEvents_)
            j["events"].push_back({{"event", e.text},
                                   {"took_effect", e.outcome.tookEffect},
                                   {"waited_ms", e.outcome.waitedMs}});
        for (std::size_t i = 0; i < panes_.size(); ++i) {
            const render::FramePlan& plan = panes_[i]->session().plan();
            j["panes"].push_back({{"pattern", plan.pattern},
                                  {"backend", render::toString(plan.backend)},
                                  {"filter", plan.filter.name()},
                                  {"spp", plan.spp},
                                  {"temporal", panes_[i]->temporalLabel()},
                                  {"temporal_frames", panes_[i]->temporalFrames()},
                                  {"temporal_resets", panes_[i]->temporalResets()},
                                  {"pane_ms_median", median(paneMs_[i])},
                                  {"gpu_total_ms_median", median(paneGpuMs_[i])}});
        }
        std::cout << j.dump(2) << "\n";
    }
    // Everything that holds Vulkan objects goes before the Context, whose log then also has
    // what the layer said while the device and instance were destroyed.
    hud_.reset();
    panes_.clear();
    readback_.reset();
    rendered_.clear();
    acquired_ = nullptr;
    frameDone_ = nullptr;
    commandBuffer_ = nullptr;
    commandPool_ = nullptr;
    swapchain_.reset();
    surface_ = nullptr;
    ctx_.reset();
    if (log_->count() > 0) {
        std::fprintf(stderr, "weave-demo: %zu validation message(s):\n%s\n", log_->count(),
                     log_->summary().c_str());
        return 1;
    }
    return lastMinimised && !options_.screenshot.empty() ? 1 : 0;
}

} // namespace detail

int runDemo(const DemoOptions& options) {
    detail::DemoApp app(options);
    return app.run();
}

} // namespace weave::demo
