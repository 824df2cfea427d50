// weave devices [--json]: what each Vulkan device offers natively (MSAA sample counts,
// VK_EXT_sample_locations), beside what weave emulates. The query is
// vulkan::queryDeviceCapabilities (engine/vk); this file only parses, prints and checks the
// validation log.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "weave/vk/context.hpp"
#include "weave/vk/device_capabilities.hpp"
#include "weave/vk/device_selection.hpp"

namespace weave::cli {

namespace {

struct DevicesFlags {
    bool json = false;
    bool validate = false;
    std::string device;
};

nlohmann::json extentJson(vk::Extent2D e) {
    return nlohmann::json::array({e.width, e.height});
}

nlohmann::json toJson(const vulkan::DeviceCapabilities& d, bool selected) {
    nlohmann::json j = {
        {"name", d.name},
        {"type", std::string(vulkan::deviceTypeName(d.type))},
        {"selected", selected},
        {"vendor_id", d.vendorId},
        {"device_id", d.deviceId},
        {"api_version", vulkan::versionString(d.apiVersion)},
        {"driver",
         {{"name", d.driverName},
          {"info", d.driverInfo},
          {"version", vulkan::driverVersionString(d.vendorId, d.driverVersion)},
          {"version_raw", d.driverVersion}}},
        {"sample_counts",
         {{"color", d.colorSampleCounts},
          {"depth", d.depthSampleCounts},
          {"stencil", d.stencilSampleCounts}}},
        {"standard_sample_locations", d.standardSampleLocations},
        {"sub_pixel_precision_bits", d.subPixelPrecisionBits},
    };
    if (!d.sampleLocations) {
        j["sample_locations"] = {{"present", false}};
        return j;
    }
    const vulkan::SampleLocationsSupport& s = *d.sampleLocations;
    nlohmann::json grids = nlohmann::json::array();
    for (std::size_t i = 0; i < s.sampleCounts.size(); ++i)
        grids.push_back({{"spp", s.sampleCounts[i]}, {"grid", extentJson(s.gridSizes[i])}});
    j["sample_locations"] = {{"present", true},
                             {"sample_counts", s.sampleCounts},
                             {"grid_sizes", grids},
                             {"max_grid_size", extentJson(s.maxGridSize)},
                             {"sub_pixel_bits", s.subPixelBits},
                             {"coordinate_range", {s.coordinateRange[0], s.coordinateRange[1]}},
                             {"variable_locations", s.variableLocations}};
    return j;
}

void runDevices(const DevicesFlags& f) {
    vulkan::ContextOptions options;
    options.device = f.device;
    options.validation = f.validate;
    std::shared_ptr<const vulkan::ValidationLog> log;
    std::string output;
    {
        // The Context's instance enumerates the devices; its choice is the one weave uses.
        const vulkan::Context ctx(vulkan::withEnvironment(options));
        log = ctx.sharedValidationLog();
        const std::vector<vulkan::DeviceCapabilities> all =
            vulkan::queryAllDeviceCapabilities(ctx.instance());
        if (f.json) {
            nlohmann::json j = {{"devices", nlohmann::json::array()}};
            for (std::size_t i = 0; i < all.size(); ++i)
                j["devices"].push_back(toJson(all[i], i == ctx.selection().chosen));
            output = j.dump(2) + "\n";
        } else {
            for (std::size_t i = 0; i < all.size(); ++i)
                output += (i == ctx.selection().chosen ? "* " : "  ") + vulkan::describe(all[i]);
            output += "(* the device weave uses; --device or WEAVE_DEVICE picks another)\n";
        }
    }
    if (log->count() > 0) {
        std::cerr << "weave: " << log->count() << " validation message(s):\n" << log->summary();
        throw std::runtime_error("devices: validation messages (see above)");
    }
    std::cout << output;
}

} // namespace

void addDevicesCommand(CLI::App& app, Actions& actions) {
    auto flags = std::make_shared<DevicesFlags>();
    CLI::App* cmd = app.add_subcommand(
        "devices", "Each Vulkan device's native multisampling: sample counts, "
                   "VK_EXT_sample_locations grid sizes, sub-pixel bits, variable locations");
    cmd->add_flag("--json", flags->json, "One JSON object on stdout");
    cmd->add_option(
        "--device", flags->device,
        "The device weave would use, by name substring (or WEAVE_DEVICE); all are listed");
    cmd->add_flag("--validate", flags->validate,
                  "Khronos validation layer on (or WEAVE_VALIDATE=1)");
    actions.emplace_back(cmd, [flags] { runDevices(*flags); });
}

} // namespace weave::cli
