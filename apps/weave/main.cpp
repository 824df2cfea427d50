// weave: the command-line program (cli_app.cpp holds the command line itself).
#include <iostream>

#include "cli_app.hpp"
#include "weave/vk/context.hpp"

int main(int argc, char** argv) {
    weave::vulkan::tuneAllocatorForLlvmpipe(); // process-wide, so the program's choice
    return weave::cli::runCommandLine(argc, argv, std::cerr);
}
