#include "weave/render/table_spec.hpp"

#include <charconv>
#include <set>
#include <vector>

#include "weave/render/table_request.hpp"
#include "weave/samplepatterns/generator.hpp"

namespace weave::render {

namespace {

std::vector<std::string> split(const std::string& text, char separator) {
    std::vector<std::string> parts;
    std::string::size_type start = 0;
    while (true) {
        const auto end = text.find(separator, start);
        parts.push_back(text.substr(start, end - start));
        if (end == std::string::npos) return parts;
        start = end + 1;
    }
}

// A whole decimal number in [low, high], else a TableError naming `what`.
long long integer(const std::string& spec, const std::string& what, const std::string& text,
                  long long low, long long high) {
    long long value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc{} || end != text.data() + text.size() || value < low ||
        value > high)
        throw sp::TableError("table spec '" + spec + "': " + what + " '" + text +
                             "' must be an integer from " + std::to_string(low) + " to " +
                             std::to_string(high));
    return value;
}

} // namespace

bool looksLikeTableSpec(const std::string& text) {
    return text.find(':') != std::string::npos && text.find('/') == std::string::npos &&
           !text.ends_with(".json");
}

sp::InterleavedTable generateFromSpec(const std::string& spec) {
    const std::vector<std::string> parts = split(spec, ':');
    if (parts.size() < 3)
        throw sp::TableError("table spec '" + spec +
                             "': expected METHOD:WxH:SPP[:OPT=VALUE...], e.g. "
                             "bluenoise:4x4:4:bits=4:seed=1");
    sp::GeneratorOptions options;
    try {
        options.method = sp::parseMethod(parts[0]);
    } catch (const sp::TableError& e) {
        throw sp::TableError("table spec '" + spec + "': " + e.what());
    }
    const std::string& tile = parts[1];
    const auto x = tile.find('x');
    if (x == std::string::npos)
        throw sp::TableError("table spec '" + spec + "': tile '" + tile + "' must be WxH");
    const int maxTile = sp::InterleavedTable::kMaxTileSize;
    options.tileWidth = int(integer(spec, "tile width", tile.substr(0, x), 1, maxTile));
    options.tileHeight = int(integer(spec, "tile height", tile.substr(x + 1), 1, maxTile));
    options.spp = int(integer(spec, "spp", parts[2], 1, 1 << 20));
    options.subPixelBits = sp::kHardwareSubPixelBits;
    options.stratified = true;
    std::set<std::string> seen;
    for (std::size_t i = 3; i < parts.size(); ++i) {
        const auto eq = parts[i].find('=');
        if (eq == std::string::npos)
            throw sp::TableError("table spec '" + spec + "': option '" + parts[i] +
                                 "' must be NAME=VALUE");
        const std::string name = parts[i].substr(0, eq), value = parts[i].substr(eq + 1);
        if (!seen.insert(name).second)
            throw sp::TableError("table spec '" + spec + "': option '" + name + "' is given twice");
        if (name == "bits")
            options.subPixelBits =
                int(integer(spec, "bits", value, kMinRenderSubPixelBits, kMaxRenderSubPixelBits));
        else if (name == "seed")
            options.seed = std::uint64_t(integer(spec, "seed", value, 0, (1LL << 53)));
        else if (name == "stratified")
            options.stratified = integer(spec, "stratified", value, 0, 1) == 1;
        else if (name == "dims") {
            std::string list = value;
            for (char& c : list)
                if (c == '+') c = ',';
            try {
                options.dims = sp::DimSet::parse(list);
            } catch (const sp::TableError& e) {
                throw sp::TableError("table spec '" + spec + "': dims: " + e.what());
            }
        } else
            throw sp::TableError("table spec '" + spec + "': unknown option '" + name +
                                 "' (expected bits, seed, stratified, dims)");
    }
    std::string tableName =
        sp::methodName(options.method) + "-" + std::to_string(options.tileWidth) + "x" +
        std::to_string(options.tileHeight) + "-" + std::to_string(options.spp) + "-b" +
        std::to_string(*options.subPixelBits) + "-s" + std::to_string(options.seed);
    if (!options.stratified) tableName += "-u";
    if (!options.dims.onlyXY()) tableName += "-" + options.dims.shortName();
    options.name = tableName;
    try {
        return sp::generateTable(options);
    } catch (const sp::TableError& e) {
        throw sp::TableError("table spec '" + spec + "': " + e.what());
    }
}

} // namespace weave::render
