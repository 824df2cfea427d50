// A sweep or study cut into independent jobs for engines weave does not own (GNU parallel,
// Slurm), and put together again (README, "Scale-out"). The jobs are the units of
// sweep_scope.hpp over every scene: first the references of every scene, then the renders;
// a render needs its reference's job to have finished. Each job writes one result file
// atomically, keyed by its inputs, in the study's folder, and a job whose result is present and
// valid does nothing. Collecting runs the same sweep with nothing rendered, so its report is
// the in-process run's report by construction (apart from the timing columns).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "weave/compare/sweep.hpp"

namespace weave::compare {

struct Job {
    std::string id;    // "ref-0001", "render-0001": 1-based within its kind, in job order
    int scene = 0;     // index into the study's scenes
    SweepUnit unit;    // its unit of that scene's sweep
    std::string needs; // a render: the id of its reference's job ("" for a reference)
};

// Every job, references first: loads and validates every scene (CompareError naming a scene
// that fails) and renders nothing. `scenes` empty: the request's one scene.
std::vector<Job> listJobs(const SweepRequest& base, const std::vector<std::string>& scenes);

// The jobs of scene `scene` alone (loading no other scene), numbered after the
// `referencesBefore` reference and `rendersBefore` render jobs of the scenes before it: the
// same jobs as listJobs gives for that scene.
std::vector<Job> listSceneJobs(const SweepRequest& base, const std::vector<std::string>& scenes,
                               int scene, int referencesBefore, int rendersBefore);

struct JobOutcome {
    bool wasPresent = false; // its result was there and valid: nothing was rendered
    std::size_t validationMessages = 0;
    std::filesystem::path result; // its result file (a reference's cache file)
};

// Runs one job of listJobs(base, scenes) into outDir (validating and loading its scene only): a
// reference is rendered into the reference cache, a render into outDir/renders (render_cache.hpp),
// unless present and valid. CompareError when a render's reference is not in the cache (naming it
// and its job).
JobOutcome runJob(const SweepRequest& base, const std::vector<std::string>& scenes, const Job& job,
                  const std::filesystem::path& outDir, const SweepProgress& progress = {},
                  const ReferenceLog& log = {});

struct MissingJob {
    Job job;
    std::string why;
};

// Every scene's SweepResult from the results in outDir, rendering nothing. `missing` gets each
// job without a valid result (in job order); the results are complete only when it is empty.
std::vector<SweepResult> collectJobs(const SweepRequest& base,
                                     const std::vector<std::string>& scenes,
                                     const std::filesystem::path& outDir,
                                     std::vector<MissingJob>& missing,
                                     const ReferenceLog& log = {});

// The scripts an engine runs, in `dir` (each line of a list is `command(job)`):
//   references.txt  the reference jobs, one command per line
//   renders.txt     the render jobs, one command per line (after every reference has finished)
//   jobs.txt        references.txt then renders.txt: in order, for an engine that runs a list
//                   in order (bash jobs.txt), or as two phases split at the line count of
//                   references.txt
//   slurm.sbatch    run with bash: submits references.txt as one array and renders.txt as a
//                   second array with --dependency=afterok on the first (arrays of at most
//                   $WEAVE_ARRAY_MAX tasks, default 1000, each chunk its own array); its
//                   arguments go to both sbatch calls. As an array task it runs its line.
// Logs go to dir/logs. Throws CompareError when a file cannot be written.
void writeJobScripts(const std::filesystem::path& dir, const std::vector<Job>& jobs,
                     const std::function<std::string(const Job&)>& command);
// The same files from the two phases' command lines as they are (pattern optimize's
// references and restarts); `program` names the submitter in slurm.sbatch's messages and
// `collect` is the command its comment says to run when they are done.
void writeJobScripts(const std::filesystem::path& dir, const std::vector<std::string>& references,
                     const std::vector<std::string>& renders, const std::string& program,
                     const std::string& collect);

// `text` quoted for a POSIX shell ('...' with ' written as '\'').
std::string shellQuote(const std::string& text);

} // namespace weave::compare
