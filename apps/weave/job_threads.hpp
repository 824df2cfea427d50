// How many threads a job of `weave compare --job` may give lavapipe (LP_NUM_THREADS), from
// what the engine that runs it grants, so that jobs sharing a host do not oversubscribe it.
#pragma once

#include <optional>
#include <string>

namespace weave::cli {

struct ThreadGrant {
    std::optional<int> threads; // none: LP_NUM_THREADS stays unset (lavapipe takes every core)
    std::string from;           // what decided it, for the job's log
};

// In order: SLURM_CPUS_PER_TASK; inside another Slurm job (SLURM_JOB_ID) the CPUs of the
// process's affinity mask; LP_NUM_THREADS when the caller set it; under GNU parallel
// (PARALLEL_JOBSLOT) the cores of the host shared by parallel's job slots, read from the -j /
// --jobs / -P of the parallel process PARALLEL_PID on this host (N, N%, +N, -N; parallel's
// default of one slot per core, so 1 thread, when it cannot be read, e.g. on a remote
// --sshlogin host); else none.
ThreadGrant grantedThreads();

// The grant applied: LP_NUM_THREADS set to it (before any Vulkan instance exists).
void applyThreadGrant(const ThreadGrant& grant);

} // namespace weave::cli
