// How the report's files spell things (report.hpp): numbers, CSV fields, HTML text, shell
// words, and the temporary names files are written under before they are renamed.
#pragma once

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

namespace weave::compare {

// 6 significant digits: the same inputs print the same text.
inline std::string number(double value) {
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    if (std::isnan(value)) return "nan";
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", value);
    return text;
}

inline std::string timing(double ms) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4f", ms);
    return text;
}

// JSON has no infinity: +inf PSNR (an exact match) is written as null.
inline nlohmann::json jsonNumber(double value) {
    return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

inline std::string csvField(const std::string& text) {
    if (text.find_first_of(",\"\n") == std::string::npos) return text;
    std::string quoted = "\"";
    for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

inline std::string shellQuote(const std::string& text) {
    std::string quoted = "'";
    for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

inline std::string htmlEscape(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '&':
            out += "&amp;";
            break;
        case '"':
            out += "&quot;";
            break;
        default:
            out += c;
        }
    }
    return out;
}

inline std::string pngName(const std::string& exrName) {
    return exrName.substr(0, exrName.size() - 4) + ".png";
}

inline std::filesystem::path partial(const std::filesystem::path& final) {
    return final.parent_path() / (".partial-" + final.filename().string());
}

// Runs a shell command, returns (exit status, stdout + stderr).
std::pair<int, std::string> runCommand(const std::string& command);

} // namespace weave::compare
