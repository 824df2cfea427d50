#include <cmath>
#include <numbers>
#include <string>

#include <catch2/catch.hpp>

#include "weave/resolve/filter.hpp"

using namespace weave::resolve;

namespace {
constexpr double kPi = std::numbers::pi;
Filter make(FilterKind kind) {
    return Filter{kind, false};
}
} // namespace

TEST_CASE("parseFilter accepts every name and its -hdr variant, and round-trips", "[filter]") {
    for (const auto& name : filterNames()) {
        // name() is defined to print exactly what parseFilter accepts.
        CHECK(parseFilter(name).name() == name);
        CHECK_FALSE(parseFilter(name).hdrRobust);
        CHECK(parseFilter(name + "-hdr").hdrRobust);
        CHECK(parseFilter(name + "-hdr").name() == name + "-hdr");
    }
    CHECK(parseFilter("mitchell").kind == FilterKind::Mitchell);
    CHECK(filterNames().size() == 5);
}

TEST_CASE("parseFilter rejects unknown names with the list of valid ones", "[filter]") {
    for (const std::string bad : {"", "Box", "sinc", "-hdr", "box-hdr-hdr", "lanczos"}) {
        try {
            (void)parseFilter(bad);
            FAIL("accepted '" << bad << "'");
        } catch (const ResolveError& e) {
            const std::string msg = e.what();
            // The message names the culprit and every valid name, so a user can fix the call.
            CHECK(msg.find("'" + bad + "'") != std::string::npos);
            CHECK(msg.find("box, tent, gaussian, mitchell, lanczos3") != std::string::npos);
            CHECK(msg.find("-hdr") != std::string::npos);
        }
    }
}

TEST_CASE("box is the pixel's own samples, half-open", "[filter]") {
    const Filter box = make(FilterKind::Box);
    // [-0.5, 0.5) around the centre is [x, x+1): the left edge belongs, the right does not.
    CHECK(box.profile(-0.5) == 1.0);
    CHECK(box.profile(0.4999999) == 1.0);
    CHECK(box.profile(0.5) == 0.0);
    CHECK(box.profile(-0.5000001) == 0.0);
    // Membership by pixel is exact: a sample at x = 1.0 is pixel 1's (1 pixel away, frac 0).
    CHECK(box.axisWeight(0, 0.0) == 1.0);
    CHECK(box.axisWeight(0, std::nextafter(1.0, 0.0)) == 1.0);
    CHECK(box.axisWeight(1, 0.0) == 0.0);
    CHECK(box.axisWeight(-1, std::nextafter(1.0, 0.0)) == 0.0);
    CHECK(box.weight(0, 0.3, 0, 0.9) == 1.0);
    CHECK(box.weight(0, 0.3, 1, 0.0) == 0.0);
    CHECK(box.radius() == 0.5);
}

TEST_CASE("tent is 1 - |d| on radius 1", "[filter]") {
    const Filter tent = make(FilterKind::Tent);
    CHECK(tent.profile(0.0) == 1.0);                 // peak
    CHECK(tent.profile(0.25) == 0.75);               // 1 - 0.25
    CHECK(tent.profile(-0.5) == 0.5);                // symmetric
    CHECK(tent.profile(1.0) == 0.0);                 // zero at the radius
    CHECK(tent.axisWeight(0, 0.25) == Approx(0.75)); // d = 0 + 0.25 - 0.5 = -0.25
}

TEST_CASE("gaussian: sigma 0.5 truncated at 1.5 with the tail subtracted", "[filter]") {
    const Filter g = make(FilterKind::Gaussian);
    const double tail = std::exp(-4.5); // exp(-1.5^2 / (2 * 0.25))
    CHECK(g.radius() == 1.5);
    CHECK(g.profile(0.0) == Approx(1.0)); // (1 - tail) / (1 - tail)
    CHECK(g.profile(0.5) == Approx((std::exp(-0.5) - tail) / (1.0 - tail)));
    CHECK(g.profile(1.0) == Approx((std::exp(-2.0) - tail) / (1.0 - tail)));
    CHECK(g.profile(1.5) == 0.0);                      // reaches 0 at the radius
    CHECK(g.profile(std::nextafter(1.5, 0.0)) >= 0.0); // and never goes below
    CHECK(g.profile(std::nextafter(1.5, 0.0)) < 1e-12);
}

TEST_CASE("mitchell B = C = 1/3 reproduces the published kernel values", "[filter]") {
    const Filter m = make(FilterKind::Mitchell);
    CHECK(m.radius() == 2.0);
    CHECK(m.profile(0.0) == Approx(8.0 / 9.0));  // (6 - 2B) / 6
    CHECK(m.profile(1.0) == Approx(1.0 / 18.0)); // B / 6, both pieces agree there
    CHECK(m.profile(std::nextafter(1.0, 0.0)) == Approx(1.0 / 18.0));
    CHECK(m.profile(1.5) == Approx(-5.0 / 144.0)); // the negative lobe, outer cubic at 1.5
    CHECK(m.profile(-1.5) == m.profile(1.5));
    CHECK(m.profile(2.0) == Approx(0.0).margin(1e-15));
    CHECK(m.profile(2.5) == 0.0);
    // Mitchell-Netravali kernels are a partition of unity: the integer shifts sum to 1.
    for (double x : {0.0, 0.1, 0.3, 0.5, 0.77}) {
        double sum = 0.0;
        for (int n = -3; n <= 3; ++n) sum += m.profile(x + n);
        CHECK(sum == Approx(1.0));
    }
    CHECK(m.hasNegativeLobes());
}

TEST_CASE("lanczos3 is sinc(d) sinc(d/3), zero at the non-zero integers", "[filter]") {
    const Filter l = make(FilterKind::Lanczos3);
    CHECK(l.radius() == 3.0);
    CHECK(l.profile(0.0) == 1.0);
    for (int n : {-3, -2, -1, 1, 2, 3}) CHECK(l.profile(n) == 0.0); // exactly, not 1e-17
    // sinc(1/2) sinc(1/6) = (2/pi)(3/pi); sinc(3/2) sinc(1/2) = -(2/(3 pi))(2/pi).
    CHECK(l.profile(0.5) == Approx(6.0 / (kPi * kPi)));
    CHECK(l.profile(1.5) == Approx(-4.0 / (3.0 * kPi * kPi)));
    CHECK(l.profile(2.5) > 0.0); // the second positive lobe
    CHECK(l.profile(3.5) == 0.0);
    CHECK(l.hasNegativeLobes());
    CHECK_FALSE(make(FilterKind::Tent).hasNegativeLobes());
}

TEST_CASE("every profile is 0 at and beyond its radius, non-zero just inside", "[filter]") {
    for (const auto& name : filterNames()) {
        const Filter f = parseFilter(name);
        const double r = f.radius();
        INFO(name);
        // The support is the open square |d| < r (box: half-open [-0.5, 0.5)).
        CHECK(f.profile(r) == Approx(0.0).margin(1e-15));
        CHECK(f.profile(r + 0.1) == 0.0);
        CHECK(f.profile(-r - 0.1) == 0.0);
        CHECK(f.profile(r - 0.01) != 0.0);
        CHECK(f.profile(-(r - 0.01)) != 0.0);
    }
}

TEST_CASE("luma and the HDR-robust scale", "[filter]") {
    // Rec. 709 weights sum to 1, so white has luma 1 and scale 1 / (1 + 1).
    CHECK(luma({1.0f, 1.0f, 1.0f, 1.0f}) == Approx(1.0f));
    CHECK(hdrWeightScale({1.0f, 1.0f, 1.0f, 0.0f}) == Approx(0.5f));
    CHECK(luma({0.0f, 1.0f, 0.0f, 0.0f}) == Approx(0.7152f)); // alpha has no part in luma
    CHECK(hdrWeightScale({0.0f, 0.0f, 0.0f, 7.0f}) == 1.0f);
    // Negative luma is clamped to 0, so the scale never exceeds 1 nor divides by ~0.
    CHECK(hdrWeightScale({-5.0f, -5.0f, -5.0f, 1.0f}) == 1.0f);
    // 1e30 stays a normal float: 1 / (1 + 1e30) = 1e-30.
    const float s = hdrWeightScale({1e30f, 1e30f, 1e30f, 1.0f});
    CHECK(std::isnormal(s));
    CHECK(s == Approx(1e-30f));
}
