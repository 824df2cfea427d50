// The skip mechanism itself (skip.hpp): tests/skip/CMakeLists.txt runs this executable and
// checks its exit status, 77 (ctest's SKIP_RETURN_CODE) only when every test case it ran was
// skipped and none failed.
#include <catch2/catch.hpp>

#include "skip.hpp"

TEST_CASE("a test case that skips", "[skips]") {
    WEAVE_SKIP("the probe's reason");
}

TEST_CASE("a test case that runs", "[runs]") {
    CHECK(1 + 1 == 2);
}

TEST_CASE("a test case that fails, then skips", "[fails]") {
    CHECK(1 + 1 == 3);
    WEAVE_SKIP("too late: it failed");
}
