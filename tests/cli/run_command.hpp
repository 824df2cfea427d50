// Runs a shell command and captures its exit status and output (stdout and stderr).
#pragma once

#include <string>

namespace weave::test {

struct CommandResult {
    int status = -1; // exit status; -1 when the command could not be run or was killed
    std::string out; // stdout only
    std::string err; // stderr only
};

// `arguments` is appended to the weave binary's path and run through /bin/sh.
CommandResult runWeave(const std::string& arguments);

// A fresh empty folder under the system temp folder, named after `tag`.
std::string freshTempDir(const std::string& tag);

} // namespace weave::test
