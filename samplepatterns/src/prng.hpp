// The generators' only source of randomness: a fixed, self-written PRNG, so that a table is
// the same bytes on every run, compiler and standard library (std:: distributions are
// implementation-defined). Private to the library.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace weave::sp::detail {

// splitmix64 (Steele, Lea, Flood 2014): tiny, full period 2^64, passes BigCrush; more
// than enough for placing sample points.
class Rng {
public:
    explicit Rng(std::uint64_t seed) : state_(seed) {}

    // An independent stream for one purpose ("positions", "t", ...) of one seed, so that
    // adding a dimension never changes the positions drawn for the same seed.
    static Rng stream(std::uint64_t seed, std::uint64_t purpose) {
        Rng mix(seed ^ (purpose * 0xd1b54a32d192ed03ull));
        mix.next();
        return Rng(mix.next());
    }

    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }

    // Uniform in [0,1) with 53 random bits; never returns 1.
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

    // Uniform integer in [0, n), n >= 1, without modulo bias.
    std::uint64_t below(std::uint64_t n) {
        const std::uint64_t threshold = (0 - n) % n;
        for (;;) {
            const std::uint64_t r = next();
            if (r >= threshold) return r % n;
        }
    }

    // Fisher-Yates shuffle with this generator (std::shuffle's use of the engine is
    // implementation-defined).
    template <class T>
    void shuffle(std::vector<T>& v) {
        for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[below(i)]);
    }

private:
    std::uint64_t state_;
};

// A stateless hash of up to three integers, for decisions that must not depend on the
// order in which they are taken (the direction that separates two coincident points).
inline std::uint64_t hashMix(std::uint64_t a, std::uint64_t b, std::uint64_t c = 0) {
    Rng r(a * 0x9e3779b97f4a7c15ull ^ b * 0xc2b2ae3d27d4eb4full ^ c * 0x165667b19e3779f9ull);
    return r.next();
}

} // namespace weave::sp::detail
