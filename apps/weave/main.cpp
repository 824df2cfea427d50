// weave: the command-line program (cli_app.cpp holds the command line itself).
#include <iostream>

#include "cli_app.hpp"

int main(int argc, char** argv) { return weave::cli::runCommandLine(argc, argv, std::cerr); }
