// The weave command line: sub-commands over the samplepatterns and engine libraries
// (DESIGN.md section 7).
#include "cli_app.hpp"

#include <exception>
#include <ostream>

#include "cli_util.hpp"
#include "commands.hpp"

namespace {

// CLI11 reports a missing or misspelt sub-command as "A subcommand is required"; say which
// word was not understood and what the choices are instead.
void checkSubcommand(const CLI::App& app, const std::string& path) {
    if (app.get_subcommands().empty() && !app.get_subcommands({}).empty()) {
        std::string names;
        for (const CLI::App* sub : app.get_subcommands({}))
            names += (names.empty() ? "" : ", ") + sub->get_name();
        const auto extras = app.remaining();
        if (!extras.empty())
            throw weave::cli::UsageError(path + "unknown sub-command '" + extras.front() +
                                         "' (expected " + names + ")");
        throw weave::cli::UsageError(path + "a sub-command is required (" + names + ")");
    }
    for (const CLI::App* sub : app.get_subcommands())
        checkSubcommand(*sub, path + sub->get_name() + ": ");
}

void allowExtrasForSubcommandCheck(CLI::App& app) {
    if (!app.get_subcommands({}).empty()) app.allow_extras();
    for (CLI::App* sub : app.get_subcommands({})) allowExtrasForSubcommandCheck(*sub);
}

} // namespace

namespace weave::cli {

int runCommandLine(int argc, const char* const* argv, std::ostream& errors,
                   const ActionFilter& mayRun) {
    CLI::App app{"weave: interleaved sampling (Keller & Heidrich 2001) on Vulkan: sample tables, "
                 "rendering, comparisons"};
    app.set_help_all_flag("--help-all", "Print help for every sub-command");
    weave::cli::Actions actions;
    weave::cli::addPatternCommand(app, actions);
    weave::cli::addRenderCommands(app, actions);
    weave::cli::addBenchCommand(app, actions);
    weave::cli::addCompareCommand(app, actions);
    weave::cli::addDevicesCommand(app, actions);
    allowExtrasForSubcommandCheck(app);
    try {
        app.parse(argc, argv);
        checkSubcommand(app, "");
        for (const auto& action : actions)
            if (action.first->parsed() && (!mayRun || mayRun(*action.first))) action.second();
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e); // --help
        errors << "weave: " << e.what() << " (see --help)\n";
        return 2;
    } catch (const std::exception& e) {
        errors << "weave: " << e.what() << "\n";
        return 1;
    }
    return 0;
}

} // namespace weave::cli
