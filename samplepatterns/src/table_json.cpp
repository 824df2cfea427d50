#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "weave/samplepatterns/table_io.hpp"

namespace weave::sp {

namespace {

using Json = nlohmann::json;

[[noreturn]] void fail(const std::string& where, const std::string& field,
                       const std::string& what) {
    throw TableError(where + ": " + field + ": " + what);
}

void rejectUnknownKeys(const Json& object, std::initializer_list<const char*> allowed,
                       const std::string& where, const std::string& field) {
    for (const auto& item : object.items()) {
        const bool known = std::any_of(allowed.begin(), allowed.end(),
                                       [&](const char* key) { return item.key() == key; });
        if (!known) {
            std::string list;
            for (const char* key : allowed) list += std::string(list.empty() ? "" : ", ") + key;
            fail(where, field.empty() ? item.key() : field + "." + item.key(),
                 "unknown key (expected one of " + list + ")");
        }
    }
}

const Json& member(const Json& object, const char* key, const std::string& where,
                   const std::string& field) {
    const auto it = object.find(key);
    if (it == object.end()) fail(where, field.empty() ? key : field + "." + key, "missing");
    return *it;
}

double number(const Json& value, const std::string& where, const std::string& field) {
    if (!value.is_number()) fail(where, field, "expected a number, got " + value.dump());
    const double v = value.get<double>();
    if (!std::isfinite(v)) fail(where, field, "is not finite");
    return v;
}

int integer(const Json& value, const std::string& where, const std::string& field) {
    if (!value.is_number_integer()) fail(where, field, "expected an integer, got " + value.dump());
    const auto v = value.get<long long>();
    if (v < -(1LL << 30) || v > (1LL << 30)) fail(where, field, "integer out of range");
    return static_cast<int>(v);
}

std::array<double, 2> pair(const Json& value, const std::string& where, const std::string& field) {
    if (!value.is_array() || value.size() != 2)
        fail(where, field, "expected an array of 2 numbers, got " + value.dump());
    return {number(value[0], where, field + "[0]"), number(value[1], where, field + "[1]")};
}

DimSet parseDims(const Json& value, const std::string& where) {
    if (!value.is_array() || value.size() < 2 || value[0] != "x" || value[1] != "y")
        fail(where, "dims", "expected [\"x\", \"y\", ...], got " + value.dump());
    DimSet dims;
    for (std::size_t i = 2; i < value.size(); ++i) {
        const std::string field = "dims[" + std::to_string(i) + "]";
        if (!value[i].is_string()) fail(where, field, "expected a dimension name");
        const auto name = value[i].get<std::string>();
        bool* flag = name == "t"       ? &dims.t
                     : name == "lens"  ? &dims.lens
                     : name == "light" ? &dims.light
                     : name == "slice" ? &dims.slice
                                       : nullptr;
        if (flag == nullptr)
            fail(where, field, "unknown dimension '" + name + "' (expected t, lens, light, slice)");
        if (*flag) fail(where, field, "dimension '" + name + "' listed twice");
        *flag = true;
    }
    return dims;
}

Sample parseSample(const Json& value, const DimSet& dims, const std::string& where,
                   std::size_t index) {
    const std::string field = "samples[" + std::to_string(index) + "]";
    if (!value.is_object()) fail(where, field, "expected an object");
    // A key for a dimension the table does not list is as wrong as an unknown key.
    std::vector<const char*> allowed{"pos"};
    if (dims.t) allowed.push_back("t");
    if (dims.lens) allowed.push_back("lens");
    if (dims.light) allowed.push_back("light");
    if (dims.slice) allowed.push_back("slice");
    for (const auto& item : value.items()) {
        if (std::none_of(allowed.begin(), allowed.end(),
                         [&](const char* key) { return item.key() == key; }))
            fail(where, field + "." + item.key(),
                 "not a dimension of this table (dims are " + dims.shortName() + ")");
    }
    Sample s;
    s.pos = pair(member(value, "pos", where, field), where, field + ".pos");
    if (dims.t) s.t = number(member(value, "t", where, field), where, field + ".t");
    if (dims.lens) s.lens = pair(member(value, "lens", where, field), where, field + ".lens");
    if (dims.light) s.light = pair(member(value, "light", where, field), where, field + ".light");
    if (dims.slice) s.slice = number(member(value, "slice", where, field), where, field + ".slice");
    return s;
}

std::string numberText(double v) {
    return Json(v).dump();
}

std::string pairText(const std::array<double, 2>& p) {
    return "[" + numberText(p[0]) + ", " + numberText(p[1]) + "]";
}

} // namespace

InterleavedTable tableFromJson(const Json& document, const std::string& where) {
    if (!document.is_object()) fail(where, "(document)", "expected a JSON object");
    rejectUnknownKeys(
        document,
        {"format", "version", "name", "tile", "subPixelBits", "dims", "samples", "generator"},
        where, "");
    const Json& format = member(document, "format", where, "");
    if (format != "weave-table")
        fail(where, "format", "expected \"weave-table\", got " + format.dump());
    const int version = integer(member(document, "version", where, ""), where, "version");
    if (version != 1) fail(where, "version", "unsupported version " + std::to_string(version));

    InterleavedTable table;
    const Json& name = member(document, "name", where, "");
    if (!name.is_string()) fail(where, "name", "expected a string");
    table.name = name.get<std::string>();
    const Json& tile = member(document, "tile", where, "");
    if (!tile.is_array() || tile.size() != 2) fail(where, "tile", "expected [Tw, Th]");
    table.tileWidth = integer(tile[0], where, "tile[0]");
    table.tileHeight = integer(tile[1], where, "tile[1]");
    table.subPixelBits =
        integer(member(document, "subPixelBits", where, ""), where, "subPixelBits");
    table.dims = parseDims(member(document, "dims", where, ""), where);

    const Json& samples = member(document, "samples", where, "");
    if (!samples.is_array()) fail(where, "samples", "expected an array");
    table.samples.reserve(samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i)
        table.samples.push_back(parseSample(samples[i], table.dims, where, i));

    if (const auto it = document.find("generator"); it != document.end()) {
        const Json& gen = *it;
        if (!gen.is_object()) fail(where, "generator", "expected an object");
        rejectUnknownKeys(gen, {"method", "seed", "parameters"}, where, "generator");
        const Json& method = member(gen, "method", where, "generator");
        if (!method.is_string()) fail(where, "generator.method", "expected a string");
        table.generator.method = method.get<std::string>();
        const Json& seed = member(gen, "seed", where, "generator");
        if (!seed.is_number_unsigned() && !(seed.is_number_integer() && seed.get<long long>() >= 0))
            fail(where, "generator.seed", "expected a non-negative integer");
        table.generator.seed = seed.get<std::uint64_t>();
        if (const auto p = gen.find("parameters"); p != gen.end()) {
            if (!p->is_object()) fail(where, "generator.parameters", "expected an object");
            table.generator.parameters = *p;
        }
    }
    validate(table, where);
    return table;
}

std::string serializeTable(const InterleavedTable& table) {
    std::ostringstream out;
    out << "{\n";
    out << "  \"format\": \"weave-table\",\n";
    out << "  \"version\": 1,\n";
    out << "  \"name\": " << Json(table.name).dump() << ",\n";
    out << "  \"tile\": [" << table.tileWidth << ", " << table.tileHeight << "],\n";
    out << "  \"subPixelBits\": " << table.subPixelBits << ",\n";
    out << "  \"dims\": " << Json(table.dims.names()).dump() << ",\n";
    out << "  \"generator\": {\"method\": " << Json(table.generator.method).dump()
        << ", \"seed\": " << table.generator.seed
        << ", \"parameters\": " << table.generator.parameters.dump() << "},\n";
    out << "  \"samples\": [";
    for (std::size_t i = 0; i < table.samples.size(); ++i) {
        const Sample& s = table.samples[i];
        out << (i == 0 ? "\n" : ",\n") << "    {\"pos\": " << pairText(s.pos);
        if (table.dims.t) out << ", \"t\": " << numberText(s.t);
        if (table.dims.lens) out << ", \"lens\": " << pairText(s.lens);
        if (table.dims.light) out << ", \"light\": " << pairText(s.light);
        if (table.dims.slice) out << ", \"slice\": " << numberText(s.slice);
        out << "}";
    }
    out << "\n  ]\n}\n";
    return out.str();
}

InterleavedTable tableFromJsonText(const std::string& text, const std::string& where) {
    Json document;
    try {
        document = Json::parse(text);
    } catch (const Json::exception& e) { // parse errors, and numbers like 1e400 that overflow
        throw TableError(where + ": malformed JSON: " + e.what());
    }
    return tableFromJson(document, where);
}

InterleavedTable readTableFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw TableError(path + ": cannot open the table file");
    std::ostringstream text;
    text << in.rdbuf();
    if (!in && !in.eof()) throw TableError(path + ": cannot read the table file");
    return tableFromJsonText(text.str(), path);
}

void writeTableFile(const InterleavedTable& table, const std::string& path) {
    const std::string text = serializeTable(table);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) throw TableError(path + ": cannot write the table file");
    out << text;
    out.close();
    if (!out) throw TableError(path + ": writing the table file failed");
}

std::string shippedTablesDir() {
    if (const char* dir = std::getenv("WEAVE_TABLES_DIR"); dir != nullptr && *dir != '\0')
        return dir;
    return WEAVE_TABLES_DIR;
}

std::vector<std::string> shippedTableNames() {
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(shippedTablesDir(), ec))
        if (entry.path().extension() == ".json") names.push_back(entry.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

InterleavedTable loadTable(const std::string& nameOrPath) {
    const bool looksLikePath =
        nameOrPath.find('/') != std::string::npos || nameOrPath.ends_with(".json");
    if (looksLikePath) return readTableFile(nameOrPath);
    const std::filesystem::path shipped =
        std::filesystem::path(shippedTablesDir()) / (nameOrPath + ".json");
    if (std::filesystem::exists(shipped)) return readTableFile(shipped.string());
    if (std::filesystem::exists(nameOrPath)) return readTableFile(nameOrPath);
    std::string list;
    for (const auto& n : shippedTableNames()) list += (list.empty() ? "" : ", ") + n;
    throw TableError("unknown table '" + nameOrPath + "' (shipped tables: " +
                     (list.empty() ? "none found in " + shippedTablesDir() : list) +
                     "; or give a path to a .json table)");
}

} // namespace weave::sp
