#include "weave/compare/jobs.hpp"

#include <algorithm>
#include <cstdio>

namespace weave::compare {

namespace {

// The request of scene `index`, validated (as runStudy does).
SweepRequest sceneRequest(const SweepRequest& base, const std::vector<std::string>& scenes,
                          int index) {
    if (scenes.empty() && index == 0) {
        validate(base);
        return base;
    }
    if (index < 0 || std::size_t(index) >= scenes.size())
        throw CompareError("the study has no scene " + std::to_string(index));
    SweepRequest r = base;
    r.scene = scenes[std::size_t(index)];
    try {
        validate(r);
    } catch (const CompareError& e) {
        throw CompareError("--scenes: " + r.scene + ": " + e.what());
    } catch (const std::exception& e) {
        throw CompareError("--scenes: '" + r.scene + "' fails to load: " + e.what());
    }
    return r;
}

std::vector<SweepRequest> sceneRequests(const SweepRequest& base,
                                        const std::vector<std::string>& scenes) {
    std::vector<SweepRequest> requests;
    for (std::size_t i = 0; i < std::max<std::size_t>(1, scenes.size()); ++i)
        requests.push_back(sceneRequest(base, scenes, int(i)));
    return requests;
}

std::string jobId(SweepUnit::Kind kind, int number) {
    char digits[16];
    std::snprintf(digits, sizeof digits, "%04d", number);
    return (kind == SweepUnit::Kind::Reference ? "ref-" : "render-") + std::string(digits);
}

// The jobs of `requests`, scenes firstScene, firstScene + 1, ..., numbered after
// `referencesBefore` and `rendersBefore` jobs of earlier scenes.
std::vector<Job> jobsOf(const std::vector<SweepRequest>& requests, int firstScene = 0,
                        int referencesBefore = 0, int rendersBefore = 0) {
    std::vector<Job> references, renders;
    for (std::size_t s = 0; s < requests.size(); ++s) {
        SweepScope scope;
        scope.part = SweepScope::Part::List;
        (void)runSweep(requests[s], {}, {}, {}, nullptr, &scope);
        const std::size_t firstReference = references.size();
        for (const SweepUnit& unit : scope.units) {
            const bool reference = unit.kind == SweepUnit::Kind::Reference;
            std::vector<Job>& list = reference ? references : renders;
            const int number =
                int(list.size()) + 1 + (reference ? referencesBefore : rendersBefore);
            Job job{jobId(unit.kind, number), firstScene + int(s), unit, ""};
            if (!reference)
                job.needs = references.at(firstReference + std::size_t(unit.reference)).id;
            list.push_back(std::move(job));
        }
    }
    references.insert(references.end(), renders.begin(), renders.end());
    return references;
}

} // namespace

std::vector<Job> listJobs(const SweepRequest& base, const std::vector<std::string>& scenes) {
    return jobsOf(sceneRequests(base, scenes));
}

std::vector<Job> listSceneJobs(const SweepRequest& base, const std::vector<std::string>& scenes,
                               int scene, int referencesBefore, int rendersBefore) {
    return jobsOf({sceneRequest(base, scenes, scene)}, scene, referencesBefore, rendersBefore);
}

JobOutcome runJob(const SweepRequest& base, const std::vector<std::string>& scenes, const Job& job,
                  const std::filesystem::path& outDir, const SweepProgress& progress,
                  const ReferenceLog& log) {
    const SweepRequest request = sceneRequest(base, scenes, job.scene); // its scene only
    SweepScope scope;
    scope.part = job.unit.kind == SweepUnit::Kind::Reference ? SweepScope::Part::OneReference
                                                             : SweepScope::Part::OneRender;
    scope.index = job.unit.index;
    SweepResult result;
    try {
        result = runSweep(request, outDir, progress, log, nullptr, &scope);
    } catch (const CompareError& e) {
        throw CompareError("job " + job.id + " (" + job.unit.what + "): " + e.what() +
                           (job.needs.empty() ? "" : "; job " + job.needs + " makes it"));
    }
    if (!scope.found)
        throw CompareError("job " + job.id + ": the sweep has no such unit (" + job.unit.what +
                           ")");
    return {scope.wasPresent, result.validationMessages, scope.result};
}

std::vector<SweepResult> collectJobs(const SweepRequest& base,
                                     const std::vector<std::string>& scenes,
                                     const std::filesystem::path& outDir,
                                     std::vector<MissingJob>& missing, const ReferenceLog& log) {
    const std::vector<SweepRequest> requests = sceneRequests(base, scenes);
    const std::vector<Job> jobs = jobsOf(requests);
    std::vector<SweepResult> results;
    missing.clear();
    for (std::size_t s = 0; s < requests.size(); ++s) {
        SweepScope scope;
        scope.part = SweepScope::Part::Collect;
        results.push_back(runSweep(requests[s], outDir, {}, log, nullptr, &scope));
        for (const SweepUnit& unit : scope.units)
            for (const Job& job : jobs)
                if (job.scene == int(s) && job.unit.kind == unit.kind &&
                    job.unit.index == unit.index)
                    missing.push_back({job, unit.why});
    }
    // A render whose reference has no result: say which job that is.
    for (MissingJob& m : missing)
        if (!m.job.needs.empty() &&
            std::any_of(missing.begin(), missing.end(),
                        [&](const MissingJob& r) { return r.job.id == m.job.needs; }))
            m.why = "it waits on " + m.job.needs + ", which has no result";
    std::stable_sort(missing.begin(), missing.end(), [&](const MissingJob& a, const MissingJob& b) {
        const auto position = [&](const MissingJob& m) {
            return std::find_if(jobs.begin(), jobs.end(),
                                [&](const Job& j) { return j.id == m.job.id; });
        };
        return position(a) < position(b);
    });
    return results;
}

std::string shellQuote(const std::string& text) {
    std::string out = "'";
    for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

} // namespace weave::compare
