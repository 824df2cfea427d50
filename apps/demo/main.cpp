// weave-demo: the schemes side by side in a window (apps/demo/demo_app.hpp says how).
// Parse -> validate -> run; every failure is one line and a non-zero exit.
#include <cstdio>
#include <exception>

#include "demo_app.hpp"
#include "demo_options.hpp"
#include "weave/vk/context.hpp"

int main(int argc, char** argv) {
    weave::vulkan::tuneAllocatorForLlvmpipe(); // process-wide, so the program's choice
    weave::demo::DemoOptions options;
    try {
        if (!weave::demo::parseDemoOptions(argc, argv, options)) return 0; // --help
        return weave::demo::runDemo(options);
    } catch (const weave::demo::UsageError& e) {
        std::fprintf(stderr, "weave-demo: %s (see --help)\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "weave-demo: %s\n", e.what());
        return 1;
    }
}
