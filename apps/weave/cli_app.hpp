// The weave command line as a function: main() calls it, and so does the CLI fuzz target.
#pragma once

#include <functional>
#include <iosfwd>

#include <CLI/CLI.hpp>

namespace weave::cli {

// Whether the action of a parsed sub-command may run; every action runs when it is empty.
using ActionFilter = std::function<bool(const CLI::App& subcommand)>;

// Parses argv, checks the sub-command and runs the parsed sub-command's action. Returns the
// process exit status: 0, 1 for a user or library error, 2 for a command-line error (each
// printed as one line "weave: ..." on `errors`); --help prints to stdout and returns 0.
int runCommandLine(int argc, const char* const* argv, std::ostream& errors,
                   const ActionFilter& mayRun = {});

} // namespace weave::cli
