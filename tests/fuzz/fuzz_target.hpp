// What every fuzz target shares. A target is one libFuzzer entry point,
// LLVMFuzzerTestOneInput, over one of weave's inputs; it catches only the error type that the
// code under test documents for bad input, so any other exception, a crash, a hang or a
// sanitizer report is a finding. Built with WEAVE_FUZZ=ON (clang) it links libFuzzer;
// otherwise with replay_main.cpp, which ctest runs over the committed corpus and
// regressions (tests/fuzz/corpus/<target>, tests/fuzz/regressions/<target>).
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace weave::fuzz {

inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

// An invariant of the code under test does not hold: a bug, reported as a crash.
[[noreturn]] inline void invariantBroken(const std::string& what) {
    std::fprintf(stderr, "fuzz: invariant broken: %s\n", what.c_str());
    std::abort();
}

// A folder of this process's own under the system temp folder, for inputs that the code under
// test reads from a file (glTF, raw volumes); created on first use, removed at exit.
struct ScratchDirectory {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("weave-fuzz-" + std::to_string(::getpid()));
    ScratchDirectory() { std::filesystem::create_directories(path); }
    ~ScratchDirectory() {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
    ScratchDirectory(const ScratchDirectory&) = delete;
    ScratchDirectory& operator=(const ScratchDirectory&) = delete;
};

inline const std::filesystem::path& scratchDirectory() {
    static const ScratchDirectory dir;
    return dir.path;
}

inline std::filesystem::path writeScratchFile(const std::string& name, std::string_view bytes) {
    const std::filesystem::path path = scratchDirectory() / name;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) invariantBroken("cannot write the scratch file " + path.string());
    return path;
}

} // namespace weave::fuzz
