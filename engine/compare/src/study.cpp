#include "weave/compare/study.hpp"

#include <optional>

#include "weave/vk/context.hpp"

namespace weave::compare {

std::vector<SweepResult> runStudy(const SweepRequest& base, const std::vector<std::string>& scenes,
                                  const std::filesystem::path& outDir,
                                  const StudyProgress& progress, const ReferenceLog& log) {
    if (scenes.empty()) throw CompareError("--scenes: at least one scene is required");
    std::vector<SweepRequest> requests;
    for (const std::string& scene : scenes) {
        SweepRequest r = base;
        r.scene = scene;
        try {
            validate(r);
        } catch (const CompareError& e) {
            throw CompareError("--scenes: " + scene + ": " + e.what());
        } catch (const std::exception& e) {
            throw CompareError("--scenes: '" + scene + "' fails to load: " + e.what());
        }
        requests.push_back(std::move(r));
    }
    // One Vulkan context for every scene (made when something needs rendering); what it logs
    // when it is destroyed is counted with the last scene.
    std::optional<vulkan::Context> ctx;
    std::vector<SweepResult> results;
    const double share = 1.0 / double(requests.size());
    for (std::size_t i = 0; i < requests.size(); ++i) {
        const std::string prefix = "[" + sceneLabel(requests[i].scene) + " " +
                                   std::to_string(i + 1) + "/" + std::to_string(requests.size()) +
                                   "] ";
        results.push_back(runSweep(
            requests[i], outDir,
            [&](int done, int total, const std::string& what) {
                if (progress)
                    progress((double(i) + (total > 0 ? double(done) / total : 1.0)) * share,
                             prefix + what);
            },
            log,
            [&]() -> const vulkan::Context* {
                if (!ctx) ctx.emplace(vulkan::withEnvironment(base.context));
                return &*ctx;
            }()));
    }
    if (ctx) {
        const std::shared_ptr<const vulkan::ValidationLog> messages = ctx->sharedValidationLog();
        std::size_t counted = 0;
        for (const SweepResult& r : results) counted += r.validationMessages;
        ctx.reset();
        if (messages->count() > counted)
            results.back().validationMessages += messages->count() - counted;
    }
    return results;
}

} // namespace weave::compare
