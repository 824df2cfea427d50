// weave: sub-commands over the samplepatterns and engine libraries (DESIGN.md section 7).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "cli_util.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
    CLI::App app{"weave: interleaved sampling (Keller & Heidrich 2001) on Vulkan: sample tables, "
                 "rendering, comparisons"};
    app.require_subcommand(1);
    app.set_help_all_flag("--help-all", "Print help for every sub-command");
    weave::cli::Actions actions;
    weave::cli::addPatternCommand(app, actions);
    try {
        app.parse(argc, argv);
        for (const auto& action : actions)
            if (action.first->parsed()) action.second();
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "weave: %s\n", e.what());
        return 1;
    }
    return 0;
}
