#include "job_threads.hpp"

#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <vector>

namespace weave::cli {

namespace {

std::optional<int> positive(const char* text) {
    if (!text || !*text) return std::nullopt;
    char* end = nullptr;
    const long value = std::strtol(text, &end, 10);
    if (*end != '\0' || value < 1 || value > 4096) return std::nullopt;
    return int(value);
}

int affinityCores() {
    cpu_set_t set;
    if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
    const long online = sysconf(_SC_NPROCESSORS_ONLN);
    return online > 0 ? int(online) : 1;
}

// parallel's -j value as slots on a host of `cores` (its documented forms); nullopt if absent.
std::optional<int> slotsOf(const std::string& value, int cores) {
    if (value.empty()) return std::nullopt;
    char* end = nullptr;
    if (value.back() == '%') {
        const long percent = std::strtol(value.c_str(), &end, 10);
        if (end != value.c_str() + value.size() - 1) return std::nullopt;
        return std::max(1L, cores * percent / 100);
    }
    const long n = std::strtol(value.c_str(), &end, 10);
    if (*end != '\0') return std::nullopt;
    if (value[0] == '+' || value[0] == '-') return std::max(1L, cores + n);
    return n == 0 ? cores : std::max(1L, n); // -j0: as many as possible; count them as cores
}

// The job slots of the GNU parallel process that runs this job, when it is on this host.
std::optional<int> parallelSlots(int cores) {
    const char* pid = std::getenv("PARALLEL_PID");
    if (!pid) return std::nullopt;
    std::ifstream in(std::string("/proc/") + pid + "/cmdline", std::ios::binary);
    if (!in) return std::nullopt;
    const std::string raw{std::istreambuf_iterator<char>(in), {}};
    std::vector<std::string> args;
    for (std::size_t at = 0; at < raw.size();) {
        const std::size_t end = raw.find('\0', at);
        args.push_back(raw.substr(at, end - at));
        at = end == std::string::npos ? raw.size() : end + 1;
    }
    if (std::none_of(args.begin(), args.end(),
                     [](const std::string& a) { return a.find("parallel") != std::string::npos; }))
        return std::nullopt; // the pid is not parallel here (a job on a remote host)
    std::optional<int> slots;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        const std::string next = i + 1 < args.size() ? args[i + 1] : "";
        for (const std::string flag : {"-j", "-P"})
            if (a == flag)
                slots = slotsOf(next, cores);
            else if (a.rfind(flag, 0) == 0)
                slots = slotsOf(a.substr(2), cores);
        for (const std::string flag : {"--jobs", "--max-procs"})
            if (a == flag)
                slots = slotsOf(next, cores);
            else if (a.rfind(flag + "=", 0) == 0)
                slots = slotsOf(a.substr(flag.size() + 1), cores);
    }
    return slots.value_or(cores); // parallel's default: one slot per core
}

} // namespace

ThreadGrant grantedThreads() {
    if (const std::optional<int> n = positive(std::getenv("SLURM_CPUS_PER_TASK")))
        return {n, "SLURM_CPUS_PER_TASK"};
    if (std::getenv("SLURM_JOB_ID"))
        return {affinityCores(),
                "Slurm job without --cpus-per-task: the CPUs of its affinity mask"};
    if (const char* set = std::getenv("LP_NUM_THREADS"); set && *set) {
        if (const std::optional<int> n = positive(set))
            return {n, "LP_NUM_THREADS, set by the caller"};
    }
    if (std::getenv("PARALLEL_JOBSLOT")) {
        const int cores = affinityCores();
        const std::optional<int> slots = parallelSlots(cores);
        const int s = slots.value_or(cores);
        // slots is empty only when PARALLEL_PID is not parallel on this host.
        return {std::max(1, cores / s),
                "GNU parallel: " + std::to_string(cores) + " cores / " + std::to_string(s) +
                    " job slots" + (slots ? "" : " (its -j not readable here: one per core)")};
    }
    return {std::nullopt, "no grant: lavapipe takes every core"};
}

void applyThreadGrant(const ThreadGrant& grant) {
    if (grant.threads) ::setenv("LP_NUM_THREADS", std::to_string(*grant.threads).c_str(), 1);
}

} // namespace weave::cli
