#include "device_page.hpp"

#include <imgui.h>

#include <string>
#include <vector>

#include "weave/vk/device_selection.hpp"

namespace weave::demo {

namespace {

std::string counts(const std::vector<int>& values) {
    std::string text;
    for (int v : values) text += (text.empty() ? "" : ", ") + std::to_string(v);
    return text.empty() ? "none" : text;
}

} // namespace

void drawDevicePage(const vulkan::DeviceCapabilities& d, bool& open) {
    ImGui::SetNextWindowPos({12, 40}, ImGuiCond_Appearing);
    ImGui::Begin("device (d)", &open,
                 ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings);
    ImGui::Text("%s (%s, Vulkan %s)", d.name.c_str(),
                std::string(vulkan::deviceTypeName(d.type)).c_str(),
                vulkan::versionString(d.apiVersion).c_str());
    ImGui::Text("driver %s %s, version %s", d.driverName.c_str(), d.driverInfo.c_str(),
                vulkan::driverVersionString(d.vendorId, d.driverVersion).c_str());
    ImGui::Separator();
    ImGui::Text("native MSAA sample counts");
    ImGui::Text("  colour  %s", counts(d.colorSampleCounts).c_str());
    ImGui::Text("  depth   %s", counts(d.depthSampleCounts).c_str());
    ImGui::Text("  stencil %s", counts(d.stencilSampleCounts).c_str());
    ImGui::Text("standard sample locations %s, sub-pixel precision %u bits",
                d.standardSampleLocations ? "yes" : "no", d.subPixelPrecisionBits);
    ImGui::Separator();
    if (!d.sampleLocations) {
        ImGui::TextColored({1.0f, 0.7f, 0.3f, 1.0f},
                           "VK_EXT_sample_locations: absent (no programmable sample locations)");
        ImGui::End();
        return;
    }
    const vulkan::SampleLocationsSupport& s = *d.sampleLocations;
    ImGui::Text("VK_EXT_sample_locations: present");
    ImGui::Text("  sub-pixel bits %u, coordinate range [%g, %g], variable locations %s",
                s.subPixelBits, double(s.coordinateRange[0]), double(s.coordinateRange[1]),
                s.variableLocations ? "yes" : "no");
    if (ImGui::BeginTable("grids", 2, ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg)) {
        ImGui::TableSetupColumn("spp");
        ImGui::TableSetupColumn("max grid (tile)");
        ImGui::TableHeadersRow();
        for (std::size_t i = 0; i < s.sampleCounts.size(); ++i) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::Text("%d", s.sampleCounts[i]);
            ImGui::TableNextColumn();
            ImGui::Text("%ux%u", s.gridSizes[i].width, s.gridSizes[i].height);
        }
        ImGui::EndTable();
    }
    ImGui::End();
}

} // namespace weave::demo
