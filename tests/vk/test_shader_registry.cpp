#include <algorithm>

#include <catch2/catch.hpp>

#include "weave/shaders/registry.hpp"

using Catch::Matchers::Contains;

TEST_CASE("Embedded shaders are found by their path under shaders/") {
    // The build compiled shaders/test/fill.comp and embedded it; SPIR-V starts with the
    // magic number 0x07230203 (SPIR-V spec, section 3.1).
    const auto spirv = weave::shaders::get("test/fill.comp");
    REQUIRE(spirv.size() > 5);
    CHECK(spirv[0] == 0x07230203u);
    const auto names = weave::shaders::names();
    CHECK(std::ranges::find(names, "test/fill.comp") != names.end());
}

TEST_CASE("An unknown shader name is a clear error naming the known ones") {
    // Only what a linked weave_add_shaders target registered exists.
    CHECK_FALSE(weave::shaders::find("test/missing.comp").has_value());
    CHECK_THROWS_AS(weave::shaders::get("test/missing.comp"), weave::shaders::ShaderNotFound);
    CHECK_THROWS_WITH(weave::shaders::get("test/missing.comp"),
                      Contains("'test/missing.comp'") && Contains("test/fill.comp"));
}
