// The metrics of weave compare against values computed by hand (metrics.hpp).
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <catch2/catch.hpp>

#include "weave/compare/metrics.hpp"

using namespace weave;
using namespace weave::compare;

namespace {

io::Image grey(int w, int h, float value) {
    return io::Image(w, h, {value, value, value, 1});
}

// A grey image whose value is f(x, y).
template <class F>
io::Image pattern(int w, int h, F f) {
    io::Image image(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float v = float(f(x, y));
            image.at(x, y) = {v, v, v, 1};
        }
    return image;
}

} // namespace

TEST_CASE("identical images have no error", "[metrics]") {
    const io::Image a = pattern(32, 24, [](int x, int y) { return 0.01 * x + 0.02 * y; });
    const ImageMetrics m = measure(a, a);
    CHECK(m.rmse == 0);
    CHECK(std::isinf(m.psnr));
    CHECK(m.ssim == Approx(1.0).epsilon(1e-12));
    CHECK(m.lowpassRmse == 0);
    CHECK(m.spectrumPeakRatio == 0); // no error power anywhere
}

TEST_CASE("a constant offset c gives RMSE c, PSNR -20 log10 c and the same low-pass RMSE",
          "[metrics]") {
    const io::Image test = grey(40, 30, 0.6f), reference = grey(40, 30, 0.5f);
    const double c = double(0.6f) - double(0.5f);
    CHECK(rmse(test, reference) == Approx(c).epsilon(1e-9));
    CHECK(psnr(rmse(test, reference)) == Approx(-20 * std::log10(c)).epsilon(1e-9));
    // The renormalised blur keeps a constant image constant.
    CHECK(lowpassRmse(test, reference) == Approx(c).epsilon(1e-6));
    // Both images flat: variances and covariance 0, so SSIM is the luminance term alone,
    // (2 x y + C1) / (x^2 + y^2 + C1) with C1 = 1e-4.
    const double x = 0.6f, y = 0.5f;
    CHECK(ssim(test, reference) ==
          Approx((2 * x * y + 1e-4) / (x * x + y * y + 1e-4)).epsilon(1e-9));
}

TEST_CASE("RMSE counts the R, G and B channels, not alpha", "[metrics]") {
    io::Image test(4, 4, {0.3f, 0, 0, 0}), reference(4, 4, {0, 0, 0, 1});
    // Only R differs, by 0.3: mean square over three channels is 0.09 / 3.
    CHECK(rmse(test, reference) ==
          Approx(std::sqrt(double(0.3f) * double(0.3f) / 3)).epsilon(1e-9));
}

TEST_CASE("SSIM falls for structure the reference does not have", "[metrics]") {
    const io::Image reference = grey(32, 32, 0.5f);
    const io::Image noisy = pattern(32, 32, [](int x, int y) { return (x + y) % 2 ? 0.6 : 0.4; });
    // Same mean, variance 0.01 against 0: SSIM ~ C2 / (0.01 + C2) = 0.0826 inside the image.
    CHECK(ssim(noisy, reference) == Approx(9e-4 / (0.01 + 9e-4)).epsilon(0.05));
    CHECK(ssim(reference, reference) == Approx(1.0));
}

TEST_CASE("low-pass RMSE removes pixel-scale noise and keeps low-frequency error", "[metrics]") {
    const int n = 64;
    const io::Image reference = grey(n, n, 0.5f);
    // A checkerboard error of +-0.1 sits at the Nyquist frequency, where a Gaussian of sigma
    // 1.5 px passes exp(-2 pi^2 1.5^2 0.5^2) = 1.5e-5; only the cut-off borders keep some.
    const io::Image checker = pattern(n, n, [](int x, int y) { return (x + y) % 2 ? 0.6 : 0.4; });
    CHECK(rmse(checker, reference) == Approx(0.1).epsilon(1e-6));
    CHECK(lowpassRmse(checker, reference) < 0.01);
    // A sinusoidal error of period 64 px passes with exp(-2 pi^2 1.5^2 / 64^2) = 0.989.
    const double amplitude = 0.1;
    const io::Image slow = pattern(
        n, n, [&](int x, int) { return 0.5 + amplitude * std::cos(2 * std::numbers::pi * x / n); });
    const double expected =
        amplitude / std::sqrt(2.0) *
        std::exp(-2 * std::numbers::pi * std::numbers::pi * 1.5 * 1.5 / (n * n));
    CHECK(rmse(slow, reference) == Approx(amplitude / std::sqrt(2.0)).epsilon(1e-4));
    CHECK(lowpassRmse(slow, reference) == Approx(expected).epsilon(0.01));
}

TEST_CASE("a sinusoidal error has one spectral peak of the hand-computed power", "[metrics]") {
    const int n = 64, u0 = 8;
    const double a = 0.1;
    const io::Image reference = grey(n, n, 0.5f);
    const io::Image test = pattern(
        n, n, [&](int x, int) { return 0.5 + a * std::cos(2 * std::numbers::pi * u0 * x / n); });
    const ErrorSpectrum s = errorSpectrum(test, reference);
    REQUIRE(s.width == n);
    REQUIRE(s.height == n);
    // Windowed DFT at (u0, 0): (a/2) (sum of the Hann window)^2 = (a/2) (n/2)^2; divided by the
    // window energy (3n/8)^2: P = a^2 n^2 / 9. The Hann window's own spectrum (1/2 at 0, -1/4 at
    // +-1) spreads it to the neighbouring bins with relative amplitude -1/2 (power 1/4), to the
    // diagonal ones with 1/4 (power 1/16), and nowhere else.
    const double peak = a * a * n * n / 9;
    CHECK(s.at(u0, 0) == Approx(peak).epsilon(1e-4));
    CHECK(s.at(n - u0, 0) == Approx(peak).epsilon(1e-4));
    CHECK(s.at(u0 + 1, 0) == Approx(peak / 4).epsilon(1e-3));
    CHECK(s.at(u0, 1) == Approx(peak / 4).epsilon(1e-3));
    CHECK(s.at(u0 + 1, 1) == Approx(peak / 16).epsilon(1e-3));
    CHECK(s.at(u0 + 3, 0) < 1e-9 * peak);
    CHECK(s.at(0, 0) < 1e-9 * peak); // the mean is removed
    double largest = 0;
    for (int v = 0; v < n; ++v)
        for (int u = 0; u < n; ++u)
            if (!((u == u0 || u == n - u0) && v == 0)) largest = std::max(largest, s.at(u, v));
    CHECK(largest == Approx(peak / 4).epsilon(1e-3));
}

TEST_CASE("white-noise error has a flat spectrum of its variance and a small peak ratio",
          "[metrics]") {
    const int n = 128;
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 0.05);
    const io::Image reference = grey(n, n, 0.5f);
    const io::Image test = pattern(n, n, [&](int, int) { return 0.5 + noise(rng); });
    const ErrorSpectrum s = errorSpectrum(test, reference);
    double mean = 0;
    for (double p : s.power) mean += p;
    mean /= double(s.power.size());
    // E[P] = variance at every frequency (the normalisation by the window energy).
    CHECK(mean == Approx(0.05 * 0.05).epsilon(0.05));
    // The maximum of 16384 exponential variables over their median: about ln(16384) / ln 2 =
    // 14 (the Hann window correlates neighbours, which changes little).
    const double ratio = peakToMedian(s);
    CHECK(ratio > 5);
    CHECK(ratio < 40);

    // The same noise plus a coherent sinusoid: one peak far above the noise.
    const io::Image aliased = pattern(n, n, [&](int x, int y) {
        return double(test.at(x, y).r) +
               0.05 * std::cos(2 * std::numbers::pi * (5 * x + 9 * y) / n);
    });
    CHECK(peakToMedian(errorSpectrum(aliased, reference)) > 10 * ratio);
}

TEST_CASE("metrics reject images of different sizes and propagate NaN", "[metrics]") {
    CHECK_THROWS_WITH(rmse(grey(4, 4, 0), grey(4, 5, 0)),
                      Catch::Contains("4x4") && Catch::Contains("4x5"));
    CHECK_THROWS(ssim(grey(4, 4, 0), grey(5, 4, 0)));
    io::Image broken = grey(8, 8, 0.5f);
    broken.at(3, 3).g = std::numeric_limits<float>::quiet_NaN();
    CHECK(std::isnan(rmse(broken, grey(8, 8, 0.5f))));
    CHECK(std::isnan(lowpassRmse(broken, grey(8, 8, 0.5f))));
}

TEST_CASE("1x1 images are measured without crashing", "[metrics]") {
    const io::Image a = grey(1, 1, 0.2f), b = grey(1, 1, 0.3f);
    CHECK(rmse(a, b) == Approx(0.1).epsilon(1e-6));
    CHECK(lowpassRmse(a, b) == Approx(0.1).epsilon(1e-6));
    CHECK(peakToMedian(errorSpectrum(a, b)) == 0); // only DC: no frequency to peak at
}
