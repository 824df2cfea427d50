#include "weave/temporal/temporal.hpp"

#include <cmath>
#include <sstream>

namespace weave::temporal {

std::string toString(TemporalMode mode) {
    switch (mode) {
    case TemporalMode::None:
        return "none";
    case TemporalMode::Mean:
        return "mean";
    case TemporalMode::Ema:
        return "ema";
    }
    return "none";
}

TemporalMode parseTemporalMode(const std::string& name) {
    if (name == "none") return TemporalMode::None;
    if (name == "mean") return TemporalMode::Mean;
    if (name == "ema") return TemporalMode::Ema;
    throw TemporalError("unknown temporal mode '" + name + "' (expected none, mean, ema)");
}

std::string TemporalOptions::label() const {
    std::ostringstream s;
    s << toString(mode);
    if (mode == TemporalMode::Mean) s << window;
    if (mode == TemporalMode::Ema) s << alpha;
    return s.str();
}

void validate(const TemporalOptions& options) {
    if (options.mode == TemporalMode::Mean &&
        (options.window < 1 || options.window > TemporalOptions::kMaxWindow))
        throw TemporalError("temporal window " + std::to_string(options.window) +
                            " must be between 1 and " +
                            std::to_string(TemporalOptions::kMaxWindow));
    if (options.mode == TemporalMode::Ema && !(options.alpha > 0.0f && options.alpha <= 1.0f))
        throw TemporalError("temporal alpha " + std::to_string(options.alpha) +
                            " must be in (0, 1]");
}

} // namespace weave::temporal
