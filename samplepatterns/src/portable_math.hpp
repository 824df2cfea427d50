// Trigonometry from +, *, / only, for decisions that must come out the same on every
// platform: libm's sin and cos may differ in the last bit between implementations.
// Private to the library.
#pragma once

#include <cmath>

namespace weave::sp::detail {

// A complex number with the arithmetic written out: std::complex's product goes through
// libgcc's __muldc3, which is slower and compiled with whatever contraction its platform uses.
struct Phasor {
    double re = 0.0, im = 0.0;

    Phasor operator*(const Phasor& o) const {
        return {re * o.re - im * o.im, re * o.im + im * o.re};
    }
    Phasor operator+(const Phasor& o) const { return {re + o.re, im + o.im}; }
    Phasor operator-(const Phasor& o) const { return {re - o.re, im - o.im}; }
    Phasor conj() const { return {re, -im}; }
    double norm() const { return re * re + im * im; }
};

// exp(-2 pi i turns) for any finite `turns`; accurate to a few ulp.
inline Phasor portableUnitPhasor(double turns) {
    turns -= std::floor(turns); // [0, 1): exact for the lattice fractions used here
    // Reduce to an angle in [-pi/4, pi/4] around the nearest quarter turn.
    const double quarter = std::floor(turns * 4.0 + 0.5);
    const double a = (turns - quarter * 0.25) * 6.283185307179586476925286766559;
    const double a2 = a * a;
    double s = 0.0, c = 0.0, term = a, cterm = 1.0;
    for (int n = 0; n < 12; ++n) { // Taylor series; 12 terms reach 1e-17 at pi/4
        s += term;
        c += cterm;
        term *= -a2 / double((2 * n + 2) * (2 * n + 3));
        cterm *= -a2 / double((2 * n + 1) * (2 * n + 2));
    }
    // Rotate by the quarter turns: (c, s) is angle a; we want angle a + quarter * pi/2.
    double cq = c, sq = s;
    switch (int(quarter) & 3) {
    case 1:
        cq = -s, sq = c;
        break;
    case 2:
        cq = -c, sq = -s;
        break;
    case 3:
        cq = s, sq = -c;
        break;
    default:
        break;
    }
    return {cq, -sq}; // exp(-i theta) = cos theta - i sin theta
}

} // namespace weave::sp::detail
