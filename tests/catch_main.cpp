// The Catch2 main of every test executable, which turns a run of skipped test cases into
// ctest's SKIP_RETURN_CODE (skip.hpp).
#define CATCH_CONFIG_RUNNER
// No signal handlers: a test that corrupts the heap aborts inside malloc, and Catch's
// handler, which allocates to report, then deadlocked on malloc's lock (seen once in CI: the
// test hung until ctest's TIMEOUT). Without them the process dies at once with glibc's
// message, and ctest names the test.
#define CATCH_CONFIG_NO_POSIX_SIGNALS
#include <cstdio>

#include <catch2/catch.hpp>

#include "skip.hpp"

namespace {

int casesStarted = 0;
int casesSkipped = 0;
bool currentSkipped = false;

struct SkipCounter : Catch::TestEventListenerBase {
    using TestEventListenerBase::TestEventListenerBase;
    void testCaseStarting(Catch::TestCaseInfo const&) override {
        ++casesStarted;
        currentSkipped = false;
    }
};

} // namespace

CATCH_REGISTER_LISTENER(SkipCounter)

void weave::skips::markSkipped(const std::string& reason) {
    std::fprintf(stderr, "SKIPPED: %s\n", reason.c_str());
    if (!currentSkipped) ++casesSkipped;
    currentSkipped = true;
}

int main(int argc, char* argv[]) {
    const int result = Catch::Session().run(argc, argv);
    if (result == 0 && casesStarted > 0 && casesSkipped == casesStarted)
        return weave::skips::kSkipReturnCode;
    return result;
}
