// Each sub-command registers itself on the CLI11 app and the action to run when parsed.
#pragma once

#include <functional>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

namespace weave::cli {

// (sub-command, action): main() runs the action of the sub-command that was parsed.
using Actions = std::vector<std::pair<CLI::App*, std::function<void()>>>;

void addPatternCommand(CLI::App& app, Actions& actions);
void addPatternOptimizeCommand(CLI::App& pattern, Actions& actions); // pattern optimize
void addRenderCommands(CLI::App& app, Actions& actions);             // render, plan
void addBenchCommand(CLI::App& app, Actions& actions);
void addCompareCommand(CLI::App& app, Actions& actions);
void addDevicesCommand(CLI::App& app, Actions& actions);

} // namespace weave::cli
