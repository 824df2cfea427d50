#pragma once

#include <stdexcept>

namespace weave::resolve {

// Thrown for bad input to the resolve library (an unknown filter name, a gather table that
// would pass the memory cap, a sample buffer that does not match its table), with a message
// that says what was wrong and what is allowed. Programming errors are not reported this way.
class ResolveError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace weave::resolve
