// weave compare's scale-out modes (README, "Scale-out"; engine: weave/compare/jobs.hpp):
//   --emit-jobs DIR  the sweep as jobs in DIR (jobs.json, jobs.txt, references.txt,
//                    renders.txt, slurm.sbatch); DIR is the study's output folder
//   --job DIR ID     one job: parses the arguments --emit-jobs recorded (in the folder it was
//                    run from), picks LP_NUM_THREADS from what the engine grants, logs to
//                    DIR/logs/ID.log, renders exactly that unit into DIR unless it is present
//   --collect DIR    the report of the in-process run from DIR's results; refuses, naming
//                    each missing or failed job with its command and log
// --job and --collect parse the recorded arguments again through runCommandLine with the
// hidden --jobs-part (job:ID or collect), so every job sees the request the user gave.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "weave/compare/jobs.hpp"

namespace weave::cli {

// The options given to `weave compare`, as arguments, without --out and the scale-out ones.
std::vector<std::string> givenArguments(const CLI::App& cmd);

void emitJobs(const compare::SweepRequest& request, const std::vector<std::string>& scenes,
              const std::filesystem::path& dir, const std::vector<std::string>& arguments);

// --job DIR ID and --collect DIR (the outer calls).
void runJobOf(const std::string& dir, const std::string& id);
void collectFrom(const std::string& dir);

// --jobs-part job:ID (inside runJobOf): the job itself.
void runJobPart(const compare::SweepRequest& request, const std::vector<std::string>& scenes,
                const std::filesystem::path& dir, const std::string& id);
// --jobs-part collect: every scene's results; throws naming the missing jobs (their commands
// and log tails printed to stderr first).
std::vector<compare::SweepResult> collectPart(const compare::SweepRequest& request,
                                              const std::vector<std::string>& scenes,
                                              const std::filesystem::path& dir);

} // namespace weave::cli
