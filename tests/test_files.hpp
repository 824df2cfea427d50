// File helpers shared by the test executables that run the real binaries (tests/cli,
// tests/demo).
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace weave::test {

// The whole file as text; empty when it cannot be read (the callers check what they expect).
inline std::string readWholeFile(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace weave::test
