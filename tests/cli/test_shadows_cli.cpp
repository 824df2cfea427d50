// Soft shadows through the real binary: `weave plan` shows the shadow pass only for a scene
// with an area light, `weave render` picks grids and an xyl table for it, and bad lights or
// backends give one line naming the culprit and a non-zero exit.
#include <fstream>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "run_command.hpp"

using weave::test::freshTempDir;
using weave::test::runWeave;

namespace {

bool hasPass(const nlohmann::json& plan, const std::string& name) {
    for (const auto& p : plan.at("passes"))
        if (p.at("name") == name) return true;
    return false;
}

} // namespace

TEST_CASE(
    "plan shows the layered shadow pass for soft-shadows and none for a scene without light") {
    const auto lit = runWeave("plan --scene soft-shadows --size 64x48 --spp 16");
    INFO(lit.err);
    REQUIRE(lit.status == 0);
    const auto j = nlohmann::json::parse(lit.out);
    CHECK(j.at("backend") == "grids");
    CHECK(j.at("pattern") == "il-4x4-16-xyl");
    CHECK(hasPass(j, "shadow maps"));
    CHECK(j.at("shadows").at("layers") == 256);
    bool maps = false;
    for (const auto& a : j.at("attachments"))
        if (a.at("name") == "shadow maps")
            maps = a.at("format") == "D32_SFLOAT" && a.at("layers") == 256;
    CHECK(maps);

    const auto dark = runWeave("plan --scene fence --size 64x48 --spp 16 --backend grids");
    REQUIRE(dark.status == 0);
    const auto k = nlohmann::json::parse(dark.out);
    CHECK_FALSE(hasPass(k, "shadow maps"));
    CHECK_FALSE(k.contains("shadows"));
}

TEST_CASE("render soft-shadows through grids, and clear errors for what cannot") {
    const std::string dir = freshTempDir("shadows");
    const auto r = runWeave("render --scene soft-shadows --size 48x32 --pattern il-4x4-4-xyl "
                            "--validate --json -o " +
                            dir + "/s.png");
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(nlohmann::json::parse(r.out).at("backend") == "grids");

    struct Bad {
        std::string args;
        const char* fragment;
    };
    const std::string light =
        R"({"type": "area_light", "corner": [0, 0, -5], "edge_u": [1, 0, 0], )";
    const auto write = [&](const std::string& name, const std::string& object) {
        std::ofstream(dir + "/" + name)
            << R"({"camera": {"type": "pixel"}, "objects": [)"
            << R"({"type": "quad", "min": [0, 0], "max": [8, 8], )"
            << R"("material": {"type": "flat", "color": [1, 1, 1]}}, )" << object << "]}";
        return dir + "/" + name;
    };
    const Bad cases[] = {
        {"render --scene soft-shadows --backend mask -o " + dir + "/m.png", "area light"},
        {"render --scene soft-shadows --backend ssaa --spp 16 -o " + dir + "/m.png", "area light"},
        {"render --scene soft-shadows --pattern il-4x4-16 -o " + dir + "/m.png",
         "no light dimension"},
        {"render --scene fence --backend mask --pattern il-4x4-16-xyl -o " + dir + "/m.png",
         "mask serves xy tables only"},
        {"render --scene " + write("parallel.json", light + R"("edge_v": [-2, 0, 0]})") + " -o " +
             dir + "/m.png",
         "objects[1].edge_v: parallel to edge_u"},
        {"render --scene " + write("unknown.json", light + R"("edge_v": [0, 1, 0], "size": 1})") +
             " -o " + dir + "/m.png",
         "objects[1]"},
    };
    for (const Bad& c : cases) {
        const auto b = runWeave(c.args);
        INFO(c.args << "\nstderr: " << b.err);
        CHECK(b.status != 0);
        CHECK(b.err.find(c.fragment) != std::string::npos);
        CHECK(b.err.find('\n') == b.err.size() - 1); // one line
    }
}
