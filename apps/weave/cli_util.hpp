// Small helpers shared by the sub-commands: option parsing that names the flag at fault.
#pragma once

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace weave::cli {

// A user error: printed as one line "weave: <message>", exit status 1.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct Size2 {
    int width = 0;
    int height = 0;
};

// "WxH" with both in [1, maxValue]; throws UsageError naming `flag` otherwise.
Size2 parseSize(const std::string& flag, const std::string& text, int maxValue);

// Creates the parent folder of `path` if needed; throws UsageError naming `flag` when the
// file cannot be created there.
void prepareOutputFile(const std::string& flag, const std::string& path);

// compare's automatic --reference-spp for images of up to max(spp) samples per pixel, in
// passes of passSpp (pattern optimize uses it too, so that both share cached references).
int autoReferenceSpp(const std::vector<int>& spp, int passSpp);

// The last `count` lines of a text file (a job's log), each indented as "    | line\n".
std::string lastLines(const std::filesystem::path& file, std::size_t count);

} // namespace weave::cli
