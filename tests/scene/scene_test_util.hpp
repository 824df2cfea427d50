// Helpers shared by the scene tests: temporary files and checks on SceneError messages.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <string>

#include <catch2/catch.hpp>

#include "skip.hpp"
#include "weave/scene/scene.hpp"

namespace weave::scene::test {

// A fresh directory under the system temp dir, removed when the object dies.
class TempDir {
public:
    explicit TempDir(const std::string& tag) {
        static int counter = 0;
        path_ = std::filesystem::temp_directory_path() /
                ("weave-scene-" + tag + "-" + std::to_string(::getpid()) + "-" +
                 std::to_string(counter++));
        std::filesystem::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path write(const std::string& name, const std::string& text) const {
        const auto file = path_ / name;
        std::ofstream(file, std::ios::binary) << text;
        return file;
    }

private:
    std::filesystem::path path_;
};

// Runs `f`, requires a SceneError, and returns its message.
inline std::string sceneErrorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const SceneError& e) {
        return e.what();
    }
    FAIL("expected a SceneError");
    return {};
}

// The message is one line and contains every fragment.
inline void checkMessage(const std::string& message, std::initializer_list<const char*> fragments) {
    INFO("message: " << message);
    CHECK(message.find('\n') == std::string::npos);
    for (const char* fragment : fragments) CHECK(message.find(fragment) != std::string::npos);
}

// The shared asset, or empty when it is absent: the test case is then marked skipped
// (skip.hpp) and returns.
inline std::filesystem::path sharedData(const std::string& relative) {
    const std::filesystem::path path = std::filesystem::path(WEAVE_SHARED_DATA_DIR) / relative;
    if (!std::filesystem::exists(path)) {
        weave::skips::markSkipped("shared asset " + path.string() + " is absent");
        return {};
    }
    return path;
}

} // namespace weave::scene::test
