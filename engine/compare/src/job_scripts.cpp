// The scripts of jobs.hpp: the job lists and the Slurm submission.
#include <unistd.h>

#include <fstream>

#include "weave/compare/jobs.hpp"

namespace weave::compare {

namespace {

void writeFile(const std::filesystem::path& file, const std::string& text) {
    std::filesystem::path temporary = file;
    temporary += ".partial-" + std::to_string(::getpid());
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out << text;
        if (!out) throw CompareError("--emit-jobs: cannot write " + temporary.string());
    }
    std::filesystem::rename(temporary, file);
}

// Run with bash it submits the two phases; as an array task it runs line
// WEAVE_JOB_OFFSET + SLURM_ARRAY_TASK_ID of the list given as its argument.
std::string slurmScript(const std::filesystem::path& dir, const std::string& program,
                        const std::string& collect) {
    const std::string d = shellQuote(dir.string());
    return "#!/bin/bash\n# " + program + R"SH( --emit-jobs: the jobs on Slurm.
#   bash slurm.sbatch [sbatch options...]      e.g. --partition=cpu --cpus-per-task=4
# submits references.txt as one array and renders.txt as a second array that starts once every
# reference task has succeeded (--dependency=afterok). An array holds at most $WEAVE_ARRAY_MAX
# tasks (default 1000, below Slurm's default MaxArraySize of 1001); a longer list is several
# arrays, and the renders wait for all of the references' arrays. Each task runs one line of
# its list; a job whose result is present and valid returns at once, so submitting again
# resumes. When they are done: )SH" +
           collect + R"SH(
#SBATCH --job-name=weave
#SBATCH --cpus-per-task=2
#SBATCH --output=)SH" +
           (dir / "logs" / "slurm-%A_%a.out").string() + R"SH(
set -euo pipefail
dir=)SH" + d +
           R"SH(
if [[ -n "${SLURM_ARRAY_TASK_ID:-}" ]]; then
    list=$1
    line=$(( ${WEAVE_JOB_OFFSET:-0} + SLURM_ARRAY_TASK_ID ))
    command=$(sed -n "${line}p" "$list")
    if [[ -z "$command" ]]; then echo "slurm.sbatch: $list has no line $line" >&2; exit 1; fi
    exec bash -c "$command"
fi
max=${WEAVE_ARRAY_MAX:-1000}
options=("$@")
# submit LIST [DEPENDENCY]: its arrays; prints their ids joined by ':'.
submit() {
    local list=$1 dependency=${2:-} lines offset count id ids=""
    lines=$(wc -l < "$list")
    for ((offset = 0; offset < lines; offset += max)); do
        count=$(( lines - offset < max ? lines - offset : max ))
        id=$(sbatch --parsable --array=1-$count --export=ALL,WEAVE_JOB_OFFSET=$offset \
             ${dependency:+--dependency=$dependency} "${options[@]}" "$dir/slurm.sbatch" "$list")
        ids+=${ids:+:}${id%%;*}
    done
    echo "$ids"
}
references=$(submit "$dir/references.txt")
renders=""
if [[ -s "$dir/renders.txt" ]]; then renders=$(submit "$dir/renders.txt" "afterok:$references"); fi
echo ")SH" +
           program +
           R"SH(: submitted the references as job $references and the renders as job $renders (after the references)"
)SH";
}

} // namespace

void writeJobScripts(const std::filesystem::path& dir, const std::vector<Job>& jobs,
                     const std::function<std::string(const Job&)>& command) {
    std::vector<std::string> references, renders;
    for (const Job& job : jobs)
        (job.unit.kind == SweepUnit::Kind::Reference ? references : renders)
            .push_back(command(job));
    writeJobScripts(dir, references, renders, "weave compare", "weave compare --collect DIR.");
}

void writeJobScripts(const std::filesystem::path& dir, const std::vector<std::string>& references,
                     const std::vector<std::string>& renders, const std::string& program,
                     const std::string& collect) {
    std::string referenceList, renderList;
    for (const std::string& line : references) referenceList += line + "\n";
    for (const std::string& line : renders) renderList += line + "\n";
    std::filesystem::create_directories(dir / "logs");
    writeFile(dir / "references.txt", referenceList);
    writeFile(dir / "renders.txt", renderList);
    writeFile(dir / "jobs.txt", referenceList + renderList);
    writeFile(dir / "slurm.sbatch", slurmScript(dir, program, collect));
}

} // namespace weave::compare
