// weave-demo's HUD panel (Dear ImGui): per pane the GPU time per pass, the modelled cost,
// spp, the table and its tile; the frame's scene time and shutter; messages and the key help.
#include <imgui.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "demo_app_impl.hpp"
#include "device_page.hpp"
#include "hud.hpp"
#include "pane.hpp"

namespace weave::demo::detail {

namespace {

constexpr double kMessageSeconds = 5.0;

const char* const kHelp = "h          this help\n"
                          "1-4        select the pane the keys below change\n"
                          "t / T      next / previous table\n"
                          "s / S      more / fewer samples per pixel\n"
                          "f / F      next / previous filter\n"
                          "b / B      next / previous backend\n"
                          "a / A      temporal mode none -> mean16 -> ema0.1 (history resets\n"
                          "           on a camera move, a scene time step, a resize)\n"
                          "space      pause / resume everything that moves (scene time, orbit)\n"
                          "o          camera orbit swing on / off (perspective scenes)\n"
                          "drag       orbit the camera; drag a divider to move it\n"
                          "wheel      zoom the camera\n"
                          "r          reset the camera\n"
                          "m          magnifier on / off (follows the mouse)\n"
                          "z / Z      magnifier zoom in / out\n"
                          "p          screenshot of the window (PNG)\n"
                          "e          each pane as EXR\n"
                          "d          device page: native MSAA counts, sample locations\n"
                          "tab        HUD on / off\n"
                          "q / esc    quit";

} // namespace

void DemoApp::drawHud(double frameMs, double cpuMs) {
    hud_->beginFrame();
    ImDrawList* fg = ImGui::GetForegroundDrawList();
    const float height = static_cast<float>(swapchain_->extent().height);
    // Dividers and pane labels are always shown: they say what each strip is.
    for (int i = 0; i < static_cast<int>(panes_.size()); ++i) {
        const float x0 = static_cast<float>(dividerX(i));
        if (i > 0) fg->AddLine({x0, 0}, {x0, height}, IM_COL32(255, 255, 255, 200), 2.0f);
        const std::string text = std::to_string(i + 1) + " " + panes_[i]->label();
        const ImVec2 size = ImGui::CalcTextSize(text.c_str());
        fg->AddRectFilled({x0 + 2, 2}, {x0 + 8 + size.x, 6 + size.y}, IM_COL32(0, 0, 0, 160));
        fg->AddText({x0 + 5, 4},
                    i == selected_ ? IM_COL32(255, 220, 64, 255) : IM_COL32(255, 255, 255, 255),
                    text.c_str());
    }
    if (showHud_) {
        ImGui::SetNextWindowPos({6, height - 6}, ImGuiCond_Always, {0, 1});
        ImGui::SetNextWindowBgAlpha(0.7f);
        ImGui::Begin("weave-demo", nullptr,
                     ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                         ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                         ImGuiWindowFlags_NoNav);
        ImGui::Text("%s | %ux%u | frame %.1f ms (CPU %.2f) | camera %s | h: help",
                    ctx_->info().name.c_str(), swapchain_->extent().width,
                    swapchain_->extent().height, frameMs, cpuMs,
                    !orbit_                  ? "fixed (pixel)"
                    : animating_ && !paused_ ? "swinging"
                                             : "still");
        if (sceneMoves_)
            ImGui::Text("time %.3f, shutter [%.3f, %.3f]%s | space: %s", shownTime_, shownTime_,
                        shownTime_ + shutterLength_, paused_ ? " (paused)" : "",
                        paused_ ? "resume" : "pause");
        // Only while the selected pane resolves over frames: the HUD keeps its height
        // otherwise (the screenshot tests read the panes above it).
        if (const Pane& pane = *panes_[static_cast<std::size_t>(selected_)];
            pane.scheme().temporal != temporal::TemporalMode::None) {
            ImGui::Text("pane %d temporal %s, %llu frames accumulated | a: next mode",
                        selected_ + 1, pane.temporalLabel().c_str(),
                        static_cast<unsigned long long>(pane.temporalFrames()));
        }
        if (ImGui::BeginTable("panes", 11,
                              ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg)) {
            for (const char* h : {"#", "pattern", "tile", "backend", "filter", "spp", "raster ms",
                                  "resolve ms", "pane ms", "shaded / tested", "temporal"})
                ImGui::TableSetupColumn(h);
            ImGui::TableHeadersRow();
            for (std::size_t i = 0; i < panes_.size(); ++i) {
                const Pane& pane = *panes_[i];
                const render::FramePlan& plan = pane.session().plan();
                const auto& table = pane.session().settings().table;
                const render::FrameResult& frame = pane.lastFrame();
                ImGui::TableNextRow();
                ImGui::TableNextColumn();
                ImGui::Text("%zu%s", i + 1, int(i) == selected_ ? "*" : "");
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(plan.pattern.empty() ? "(own)" : plan.pattern.c_str());
                ImGui::TableNextColumn();
                if (table)
                    ImGui::Text("%dx%d", table->tileWidth, table->tileHeight);
                else if (pane.session().settings().random)
                    ImGui::TextUnformatted("per pixel");
                else
                    ImGui::TextUnformatted(plan.backend == render::BackendKind::Msaa ? "standard"
                                                                                     : "regular");
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(render::toString(plan.backend).c_str());
                ImGui::TableNextColumn();
                ImGui::TextUnformatted(plan.filter.name().c_str());
                ImGui::TableNextColumn();
                ImGui::Text("%d", plan.spp);
                ImGui::TableNextColumn();
                ImGui::Text("%.2f", frame.timings.rasterMs);
                ImGui::TableNextColumn();
                ImGui::Text("%.2f", frame.timings.resolveMs);
                ImGui::TableNextColumn();
                ImGui::Text("%.1f", pane.lastRenderMs());
                ImGui::TableNextColumn();
                ImGui::Text("%.2fM / %.2fM", double(frame.cost.samplesShaded) * 1e-6,
                            double(frame.cost.candidatesTested) * 1e-6);
                ImGui::TableNextColumn();
                if (pane.temporalFrames() > 0)
                    ImGui::Text("%s x%llu", pane.temporalLabel().c_str(),
                                static_cast<unsigned long long>(pane.temporalFrames()));
                else
                    ImGui::TextUnformatted(pane.temporalLabel().c_str());
            }
            ImGui::EndTable();
        }
        if (!message_.empty() &&
            std::chrono::duration<double>(Clock::now() - messageTime_).count() < kMessageSeconds)
            ImGui::TextColored({1.0f, 0.7f, 0.3f, 1.0f}, "%s", message_.c_str());
        ImGui::End();
    }
    if (showHelp_) {
        ImGui::SetNextWindowPos(
            {static_cast<float>(swapchain_->extent().width) * 0.5f, height * 0.4f},
            ImGuiCond_Always, {0.5f, 0.5f});
        ImGui::Begin("keys", &showHelp_,
                     ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings);
        ImGui::TextUnformatted(kHelp);
        ImGui::End();
    }
    if (showDevice_) drawDevicePage(deviceCaps_, showDevice_);
    if (magnifier_) {
        const Magnifier m = magnifierLayout();
        auto f = [](int v) { return static_cast<float>(v); };
        fg->AddRect({f(m.sourceX), f(m.sourceY)},
                    {f(m.sourceX + m.source), f(m.sourceY + m.source)},
                    IM_COL32(255, 220, 64, 255));
        for (std::size_t i = 0; i < m.insetX.size(); ++i) {
            fg->AddRect({f(m.insetX[i]) - 1, f(m.insetY) - 1},
                        {f(m.insetX[i] + m.inset) + 1, f(m.insetY + m.inset) + 1},
                        IM_COL32(255, 220, 64, 255));
            fg->AddText({f(m.insetX[i]) + 3, f(m.insetY + m.inset) + 2},
                        IM_COL32(255, 255, 255, 255), std::to_string(i + 1).c_str());
        }
    }
}

} // namespace weave::demo::detail
