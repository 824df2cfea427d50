// Skipping a test that cannot run here (a shared asset absent, a device without a feature):
// WEAVE_SKIP("why") prints the reason and leaves the test case. catch_main.cpp then exits with
// kSkipReturnCode when every test case it ran was skipped (and none failed), and every test
// folder registers that code as ctest's SKIP_RETURN_CODE, so ctest reports the test as
// skipped, never as passed. (Debian 12's Catch2 2.13 has no SKIP of its own.)
#pragma once

#include <sstream>
#include <string>

namespace weave::skips {

inline constexpr int kSkipReturnCode = 77; // the automake convention

// Marks the running test case skipped, with its reason on stderr; call it, then return.
void markSkipped(const std::string& reason);

} // namespace weave::skips

#define WEAVE_SKIP(message)                                                                        \
    do {                                                                                           \
        std::ostringstream weave_skip_reason_;                                                     \
        weave_skip_reason_ << message;                                                             \
        ::weave::skips::markSkipped(weave_skip_reason_.str());                                     \
        return;                                                                                    \
    } while (false)
