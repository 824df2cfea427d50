#include "weave/vk/timestamps.hpp"

#include <string>

#include "weave/vk/context.hpp"

namespace weave::vulkan {

TimestampQueries::TimestampQueries(const Context& ctx, uint32_t capacity, std::string_view name)
    : capacity_(capacity), periodNs_(ctx.info().timestampPeriodNs) {
    const uint32_t bits = ctx.info().timestampValidBits;
    if (!ctx.has(Feature::Timestamps))
        throw VulkanError("device " + ctx.info().name + " writes no timestamps on its queue");
    if (capacity == 0) throw VulkanError("timestamp query pool '" + std::string(name) + "' of 0");
    validMask_ = bits >= 64 ? ~uint64_t(0) : (uint64_t(1) << bits) - 1;
    pool_ = vk::raii::QueryPool(ctx.device(),
                                vk::QueryPoolCreateInfo({}, vk::QueryType::eTimestamp, capacity));
    ctx.name(pool_, name);
}

void TimestampQueries::reset(const vk::raii::CommandBuffer& cmd) {
    cmd.resetQueryPool(*pool_, 0, capacity_);
    written_ = 0;
}

uint32_t TimestampQueries::write(const vk::raii::CommandBuffer& cmd,
                                 vk::PipelineStageFlagBits2 stage) {
    if (written_ == capacity_)
        throw VulkanError("all " + std::to_string(capacity_) + " timestamp queries are used");
    cmd.writeTimestamp2(stage, *pool_, written_);
    return written_++;
}

std::vector<double> TimestampQueries::readMilliseconds() const {
    std::vector<double> ms;
    if (written_ == 0) return ms;
    // Only written queries are waited for: waiting on an unwritten one never returns.
    const auto [result, ticks] =
        pool_.getResults<uint64_t>(0, written_, written_ * sizeof(uint64_t), sizeof(uint64_t),
                                   vk::QueryResultFlagBits::e64 | vk::QueryResultFlagBits::eWait);
    (void)result; // eWait: eSuccess, or an exception
    for (uint64_t tick : ticks) {
        const uint64_t elapsed = (tick - ticks.front()) & validMask_;
        ms.push_back(static_cast<double>(elapsed) * periodNs_ * 1e-6);
    }
    return ms;
}

} // namespace weave::vulkan
