// GPU timestamps around passes, read back in milliseconds.
//
//   TimestampQueries timer(ctx, 4, "frame timer");
//   record: timer.reset(cmd); timer.write(cmd, Stage::eTopOfPipe);   // query 0
//           ... raster ...    timer.write(cmd, Stage::eAllCommands); // query 1
//           ... resolve ...   timer.write(cmd, Stage::eAllCommands); // query 2
//   after the submission has finished: auto ms = timer.readMilliseconds();
//   raster_ms = ms[1] - ms[0], resolve_ms = ms[2] - ms[1]
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "weave/vk/vulkan.hpp"

namespace weave::vulkan {

class Context;

class TimestampQueries {
public:
    // Room for `capacity` timestamps. Throws VulkanError when the device's queue writes no
    // timestamps (check ctx.has(Feature::Timestamps) first to degrade gracefully).
    TimestampQueries(const Context& ctx, uint32_t capacity, std::string_view name);

    // Records the reset of all queries; must come before the first write() it covers,
    // outside a render pass. Starts numbering from 0 again.
    void reset(const vk::raii::CommandBuffer& cmd);
    // Records a timestamp once all earlier commands have passed `stage`; returns its index.
    // Throws VulkanError when all `capacity` queries are used.
    uint32_t write(const vk::raii::CommandBuffer& cmd, vk::PipelineStageFlagBits2 stage);

    // The written timestamps in ms after the first one (so [0] is 0), waiting for them if
    // needed; call only once the submission holding the writes has been submitted. Wrap-
    // around of a counter with fewer than 64 valid bits is undone (once).
    std::vector<double> readMilliseconds() const;

    uint32_t written() const { return written_; }

private:
    vk::raii::QueryPool pool_ = nullptr;
    uint32_t capacity_ = 0;
    uint32_t written_ = 0;
    double periodNs_ = 0;
    uint64_t validMask_ = 0;
};

} // namespace weave::vulkan
