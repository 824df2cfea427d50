#include "json_reader.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>

#include "weave/scene/scene.hpp"

namespace weave::scene::detail {

namespace {

// Tracks where the parser is, to name the path of a duplicate key.
struct ParseFrame {
    bool array = false;
    std::size_t elements = 0; // arrays: elements begun so far
    std::string key;          // objects: the current key
    std::set<std::string> keys;
};

std::string framePath(const std::vector<ParseFrame>& frames) {
    std::string path;
    for (std::size_t i = 1; i < frames.size(); ++i) {
        const ParseFrame& parent = frames[i - 1];
        if (parent.array)
            path += "[" + std::to_string(parent.elements - 1) + "]";
        else
            path += (path.empty() ? "" : ".") + parent.key;
    }
    return path;
}

std::string lineColumnOf(const std::string& text, std::size_t offset) {
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// nlohmann's messages start with "[json.exception.parse_error.101] ": keep what follows.
std::string withoutPrefix(const std::string& message) {
    const auto end = message.find("] ");
    return end == std::string::npos ? message : message.substr(end + 2);
}

const char* typeName(const Json& value) {
    if (value.is_null()) return "null";
    if (value.is_boolean()) return "a boolean";
    if (value.is_number()) return "a number";
    if (value.is_string()) return "a string";
    if (value.is_array()) return "an array";
    return "an object";
}

} // namespace

Json parseJsonText(const std::string& text, const std::string& file) {
    std::vector<ParseFrame> frames;
    auto beginElement = [&] {
        if (!frames.empty() && frames.back().array) ++frames.back().elements;
    };
    auto callback = [&](int, Json::parse_event_t event, Json& parsed) {
        switch (event) {
        case Json::parse_event_t::object_start:
        case Json::parse_event_t::array_start:
            beginElement();
            frames.push_back(ParseFrame{event == Json::parse_event_t::array_start, 0, {}, {}});
            break;
        case Json::parse_event_t::object_end:
        case Json::parse_event_t::array_end:
            if (!frames.empty()) frames.pop_back();
            break;
        case Json::parse_event_t::key: {
            ParseFrame& frame = frames.back();
            frame.key = parsed.get<std::string>();
            if (!frame.keys.insert(frame.key).second) {
                const std::string path = framePath(frames);
                throw SceneError(file + ": " + (path.empty() ? "" : path + ".") + frame.key +
                                 ": duplicate key");
            }
            break;
        }
        case Json::parse_event_t::value:
            beginElement();
            break;
        }
        return true;
    };
    try {
        return Json::parse(text, callback);
    } catch (const Json::parse_error& e) {
        throw SceneError(file + ": malformed JSON: " + withoutPrefix(e.what()));
    } catch (const Json::out_of_range& e) {
        // "number overflow parsing '1e400'": find the literal to say where it is.
        std::string message = withoutPrefix(e.what());
        const auto open = message.find('\''), close = message.rfind('\'');
        if (open != std::string::npos && close > open) {
            const auto at = text.find(message.substr(open + 1, close - open - 1));
            if (at != std::string::npos) message += " at " + lineColumnOf(text, at);
        }
        throw SceneError(file + ": " + message + " (not a finite double)");
    }
}

void JsonField::fail(const std::string& message) const {
    throw SceneError(file_ + ": " + (path_.empty() ? "" : path_ + ": ") + message);
}

void JsonField::failKey(const char* key, const std::string& message) const {
    child(*value_, key).fail(message);
}

std::string formatNumber(double value) {
    std::ostringstream out;
    out << std::setprecision(6) << value;
    return out.str();
}

JsonField JsonField::child(const Json& value, const std::string& suffix) const {
    const bool index = !suffix.empty() && suffix[0] == '[';
    return JsonField(value, file_, path_.empty() || index ? path_ + suffix : path_ + "." + suffix);
}

void JsonField::requireObject() const {
    if (!value_->is_object()) fail(std::string("expected an object, got ") + typeName(*value_));
}

void JsonField::allowOnly(std::initializer_list<const char*> keys) const {
    requireObject();
    for (const auto& [key, value] : value_->items()) {
        bool known = false;
        for (const char* allowed : keys) known = known || key == allowed;
        if (known) continue;
        std::string list;
        for (const char* allowed : keys) list += (list.empty() ? "" : ", ") + std::string(allowed);
        child(value, key).fail("unknown key (allowed here: " + list + ")");
    }
}

bool JsonField::has(const char* key) const {
    requireObject();
    return value_->contains(key);
}

JsonField JsonField::at(const char* key) const {
    requireObject();
    const auto it = value_->find(key);
    if (it == value_->end()) child(*value_, key).fail("missing");
    return child(*it, key);
}

std::optional<JsonField> JsonField::find(const char* key) const {
    requireObject();
    const auto it = value_->find(key);
    if (it == value_->end()) return std::nullopt;
    return child(*it, key);
}

std::size_t JsonField::arraySize() const {
    if (!value_->is_array()) fail(std::string("expected an array, got ") + typeName(*value_));
    return value_->size();
}

JsonField JsonField::operator[](std::size_t index) const {
    arraySize();
    return child((*value_)[index], "[" + std::to_string(index) + "]");
}

double JsonField::number() const {
    if (!value_->is_number()) fail(std::string("expected a number, got ") + typeName(*value_));
    const double v = value_->get<double>();
    if (!std::isfinite(v)) fail("not a finite number");
    return v;
}

double JsonField::positive() const {
    const double v = number();
    if (!(v > 0.0)) fail("must be > 0, got " + value_->dump());
    return v;
}

double JsonField::nonNegative() const {
    const double v = number();
    if (!(v >= 0.0)) fail("must be >= 0, got " + value_->dump());
    return v;
}

int JsonField::integer(int min, int max) const {
    const double v = number();
    if (v != std::floor(v) || v < min || v > max)
        fail("expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
             "], got " + value_->dump());
    return int(v);
}

std::uint32_t JsonField::index() const {
    const double v = number();
    if (v != std::floor(v) || v < 0 || v > double(std::numeric_limits<std::uint32_t>::max()))
        fail("expected a non-negative integer index, got " + value_->dump());
    return std::uint32_t(v);
}

std::string JsonField::string() const {
    if (!value_->is_string()) fail(std::string("expected a string, got ") + typeName(*value_));
    return value_->get<std::string>();
}

std::vector<double> JsonField::numbers(std::size_t count) const {
    if (!value_->is_array() || value_->size() != count)
        fail("expected " + std::to_string(count) + " numbers");
    std::vector<double> values;
    for (std::size_t i = 0; i < count; ++i) values.push_back((*this)[i].number());
    return values;
}

glm::dvec2 JsonField::vec2() const {
    const auto v = numbers(2);
    return {v[0], v[1]};
}

glm::dvec3 JsonField::vec3() const {
    const auto v = numbers(3);
    return {v[0], v[1], v[2]};
}

glm::vec3 JsonField::colour() const {
    const auto v = numbers(3);
    for (std::size_t i = 0; i < 3; ++i)
        if (v[i] < 0.0 || v[i] > double(std::numeric_limits<float>::max()))
            (*this)[i].fail("colour components must be >= 0 (linear) and fit a float");
    return {float(v[0]), float(v[1]), float(v[2])};
}

} // namespace weave::scene::detail
