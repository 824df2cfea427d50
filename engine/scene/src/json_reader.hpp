// Strict reading of JSON input (private to weave_scene): every value is reached through a
// JsonField that knows its file and path, so each error is one line such as
// "scene.json: objects[2].material.color: expected 3 numbers".
#pragma once

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace weave::scene::detail {

using Json = nlohmann::json;

// Parses `text`; throws SceneError "file: ..." for malformed JSON (with line and column), numbers
// that overflow a double (1e400, located by line) and duplicate keys (with their path).
Json parseJsonText(const std::string& text, const std::string& file);

// A double in at most 6 significant digits ("1e+300", "0.25") for messages.
std::string formatNumber(double value);

class JsonField {
public:
    JsonField(const Json& value, std::string file, std::string path)
        : value_(&value), file_(std::move(file)), path_(std::move(path)) {}

    const Json& json() const { return *value_; }
    const std::string& path() const { return path_; }
    const std::string& file() const { return file_; }
    [[noreturn]] void fail(const std::string& message) const;
    // Fails naming the child `key` (present or not): "file: path.key: message".
    [[noreturn]] void failKey(const char* key, const std::string& message) const;

    // Objects. allowOnly fails on the first key not listed, naming it and the allowed ones.
    void requireObject() const;
    void allowOnly(std::initializer_list<const char*> keys) const;
    bool has(const char* key) const;
    JsonField at(const char* key) const; // fails "missing" when absent
    std::optional<JsonField> find(const char* key) const;

    // Arrays.
    std::size_t arraySize() const; // fails unless an array
    JsonField operator[](std::size_t index) const;

    // Values; each fails with the expected shape when the value has another.
    double number() const; // finite
    double positive() const;
    double nonNegative() const;
    int integer(int min, int max) const;
    std::uint32_t index() const; // a non-negative integer below 2^32
    std::string string() const;
    std::vector<double> numbers(std::size_t count) const; // exactly `count` finite numbers
    glm::dvec2 vec2() const;
    glm::dvec3 vec3() const;
    glm::vec3 colour() const; // 3 numbers >= 0 (linear RGB, may exceed 1)

private:
    JsonField child(const Json& value, const std::string& suffix) const;

    const Json* value_;
    std::string file_;
    std::string path_;
};

} // namespace weave::scene::detail
