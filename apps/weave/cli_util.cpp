#include "cli_util.hpp"

#include <algorithm>
#include <charconv>
#include <deque>
#include <filesystem>
#include <fstream>

namespace weave::cli {

namespace {

bool parseInt(const std::string& text, int& value) {
    const char* end = text.data() + text.size();
    const auto result = std::from_chars(text.data(), end, value);
    return result.ec == std::errc() && result.ptr == end;
}

} // namespace

Size2 parseSize(const std::string& flag, const std::string& text, int maxValue) {
    const auto x = text.find('x');
    Size2 size;
    if (x == std::string::npos || !parseInt(text.substr(0, x), size.width) ||
        !parseInt(text.substr(x + 1), size.height))
        throw UsageError(flag + ": '" + text + "' is not of the form WxH (e.g. 4x4)");
    if (size.width < 1 || size.height < 1 || size.width > maxValue || size.height > maxValue)
        throw UsageError(flag + ": '" + text + "' must have both sides between 1 and " +
                         std::to_string(maxValue));
    return size;
}

void prepareOutputFile(const std::string& flag, const std::string& path) {
    if (path.empty()) throw UsageError(flag + ": an output file is required");
    const std::filesystem::path p(path);
    std::error_code ec;
    if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path(), ec);
    if (ec)
        throw UsageError(flag + ": cannot create the folder '" + p.parent_path().string() +
                         "': " + ec.message());
    if (std::filesystem::is_directory(p, ec))
        throw UsageError(flag + ": '" + path + "' is a folder, not a file");
}

std::string lastLines(const std::filesystem::path& file, std::size_t count) {
    std::ifstream in(file);
    std::deque<std::string> lines;
    for (std::string line; std::getline(in, line);) {
        lines.push_back(line);
        if (lines.size() > count) lines.pop_front();
    }
    std::string out;
    for (const std::string& line : lines) out += "    | " + line + "\n";
    return out;
}

// The reference must be about ten times more accurate than the best image it judges. Its
// error falls at least as 1 / sqrt(spp) (stratified samples converge faster at edges), so
// 128 x the largest spp of the sweep, at least 256 spp, in an even number of passes.
int autoReferenceSpp(const std::vector<int>& spp, int passSpp) {
    const int largest = spp.empty() ? 1 : *std::max_element(spp.begin(), spp.end());
    const long need = std::max(256L, 128L * largest);
    long passes = (need + passSpp - 1) / passSpp;
    passes += passes % 2;
    return static_cast<int>(passes * passSpp);
}

} // namespace weave::cli
