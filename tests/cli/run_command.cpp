#include "run_command.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "test_files.hpp"

namespace weave::test {

CommandResult runWeave(const std::string& arguments) {
    static int counter = 0;
    const auto dir = std::filesystem::temp_directory_path();
    const auto tag = std::to_string(::getpid()) + "_" + std::to_string(counter++);
    const auto outPath = dir / ("weave_cli_out_" + tag);
    const auto errPath = dir / ("weave_cli_err_" + tag);
    const std::string command = std::string(WEAVE_BINARY) + " " + arguments + " >" +
                                outPath.string() + " 2>" + errPath.string() + " </dev/null";
    const int raw = std::system(command.c_str());
    CommandResult result;
    result.status = (raw != -1 && WIFEXITED(raw)) ? WEXITSTATUS(raw) : -1;
    result.out = readWholeFile(outPath);
    result.err = readWholeFile(errPath);
    std::filesystem::remove(outPath);
    std::filesystem::remove(errPath);
    return result;
}

std::string freshTempDir(const std::string& tag) {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("weave_cli_" + tag + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

} // namespace weave::test
