// The CPU reference of the temporal resolve (weave/temporal/history.hpp): each mode against
// double-precision sums computed here, the stiff cases of DESIGN.md section 10 and the
// stability of the compensated sums over 10,000 frames.
#include <cmath>
#include <deque>
#include <limits>

#include <catch2/catch.hpp>

#include "temporal_test_util.hpp"
#include "weave/temporal/history.hpp"

using namespace weave;
using namespace weave::temporal;
using temporal::testing::noiseFrame;

namespace {

TemporalOptions meanOf(int window) {
    return {TemporalMode::Mean, window, 0.1f};
}
TemporalOptions emaOf(float alpha) {
    return {TemporalMode::Ema, 16, alpha};
}

io::Image flat(int w, int h, float v) {
    return io::Image(w, h, {v, v, v, 1.0f});
}

} // namespace

TEST_CASE("temporal modes parse, print and validate", "[temporal]") {
    CHECK(parseTemporalMode("ema") == TemporalMode::Ema);
    CHECK(toString(TemporalMode::Mean) == "mean");
    CHECK_THROWS_WITH(parseTemporalMode("taa"), Catch::Contains("expected none, mean, ema"));
    CHECK_THROWS_WITH(validate(meanOf(0)), Catch::Contains("window 0"));
    CHECK_THROWS_WITH(validate(meanOf(257)), Catch::Contains("window 257"));
    CHECK_THROWS_WITH(validate(emaOf(0.0f)), Catch::Contains("alpha"));
    CHECK_THROWS_WITH(validate(emaOf(std::numeric_limits<float>::quiet_NaN())),
                      Catch::Contains("alpha"));
    CHECK(meanOf(8).label() == "mean8");
    CHECK(emaOf(0.25f).label() == "ema0.25");
}

TEST_CASE("none passes the frame through, a non-finite pixel as 0, counted", "[temporal]") {
    TemporalHistory h({TemporalMode::None});
    io::Image f = flat(3, 2, 0.5f);
    f.at(1, 1).g = std::numeric_limits<float>::quiet_NaN();
    const io::Image& out = h.accumulate(f);
    CHECK(out.at(0, 0).r == 0.5f);
    CHECK(out.at(1, 1).r == 0.0f);
    CHECK(h.rejectedPixels() == 1);
}

TEST_CASE("mean is the mean of the last N frames, ema the bias-free exponential history",
          "[temporal]") {
    // Against double-precision sums of the same frames: fp32 with compensation agrees to a few
    // roundings of the result.
    const int w = 5, hgt = 4, window = 4;
    TemporalHistory mean(meanOf(window));
    TemporalHistory ema(emaOf(0.25f));
    std::deque<io::Image> last;
    std::vector<double> emaRef(std::size_t(w * hgt), 0.0);
    for (int f = 0; f < 13; ++f) {
        const io::Image frame = noiseFrame(w, hgt, std::uint64_t(f));
        last.push_back(frame);
        if (int(last.size()) > window) last.pop_front();
        const io::Image& m = mean.accumulate(frame);
        const io::Image& e = ema.accumulate(frame);
        // ema's weight: 1/n for the first 1/alpha = 4 frames, then alpha.
        const double weight = std::max(0.25, 1.0 / double(f + 1));
        for (int p = 0; p < w * hgt; ++p) {
            double sum = 0;
            for (const io::Image& l : last) sum += double(l.data()[p].r);
            CHECK(m.data()[p].r == Approx(sum / double(last.size())).epsilon(1e-6));
            emaRef[std::size_t(p)] += weight * (double(frame.data()[p].r) - emaRef[std::size_t(p)]);
            CHECK(e.data()[p].r == Approx(emaRef[std::size_t(p)]).epsilon(1e-6));
        }
    }
    CHECK(mean.frames() == 13);
    CHECK(mean.rejectedPixels() == 0);
}

TEST_CASE("NaN and Inf pixels never enter the history and are counted", "[temporal]") {
    // Window 3 over values 1, NaN, 3, +Inf, 5: the mean of the finite ones in each window.
    TemporalHistory mean(meanOf(3));
    TemporalHistory ema(emaOf(0.5f));
    const float nan = std::numeric_limits<float>::quiet_NaN(),
                inf = std::numeric_limits<float>::infinity();
    const float values[] = {1.0f, nan, 3.0f, inf, 5.0f};
    const float expectMean[] = {1.0f, 1.0f, 2.0f, 3.0f, 4.0f}; // {1}, {1}, {1,3}, {3}, {3,5}
    // ema with w = max(0.5, 1/n), n counting accepted frames: 1, 1, 2 (w 1/2), 2, 3 (w 1/2)
    const float expectEma[] = {1.0f, 1.0f, 2.0f, 2.0f, 3.5f};
    for (int f = 0; f < 5; ++f) {
        const io::Image frame = flat(2, 2, values[f]);
        CHECK(mean.accumulate(frame).at(1, 1).r == Approx(expectMean[f]));
        CHECK(ema.accumulate(frame).at(1, 1).r == Approx(expectEma[f]));
    }
    CHECK(mean.rejectedPixels() == 2 * 4);
    CHECK(ema.rejectedPixels() == 2 * 4);
    // A pixel that never had a finite value is 0, never NaN.
    TemporalHistory empty(meanOf(2));
    CHECK(empty.accumulate(flat(1, 1, nan)).at(0, 0).r == 0.0f);
}

TEST_CASE("1e30 samples stay finite and leave no trace when they leave the window", "[temporal]") {
    // 1e30 then 0.5s: a plain float sum would lose the 0.5s under 1e30 and return 0 once
    // 1e30 leaves the window; the compensated sum returns the 0.5s exactly.
    TemporalHistory mean(meanOf(4));
    CHECK(mean.accumulate(flat(1, 1, 1e30f)).at(0, 0).r == Approx(1e30f).epsilon(1e-6));
    for (int f = 1; f < 4; ++f) {
        const float v = mean.accumulate(flat(1, 1, 0.5f)).at(0, 0).r;
        CHECK(std::isfinite(v));
        CHECK(v == Approx((1e30 + 0.5 * f) / (f + 1)).epsilon(1e-6));
    }
    CHECK(mean.accumulate(flat(1, 1, 0.5f)).at(0, 0).r == 0.5f);
    // Values beyond the clamp (1e36) are clamped, so N of them cannot overflow.
    TemporalHistory big(meanOf(8));
    TemporalHistory bigEma(emaOf(0.1f));
    for (int f = 0; f < 20; ++f) {
        const float v = f % 2 ? 3e38f : -3e38f;
        CHECK(std::isfinite(big.accumulate(flat(1, 1, v)).at(0, 0).r));
        CHECK(std::isfinite(bigEma.accumulate(flat(1, 1, v)).at(0, 0).r));
    }
    CHECK(big.output().at(0, 0).r ==
          0.0f); // 4 of each sign in the window: the clamped values cancel
}

TEST_CASE("10,000 frames: the compensated sums do not drift", "[temporal][stiff]") {
    // Values 1000 + [0, 1): large offset, small signal, the worst case for a running sum that
    // adds the new frame and subtracts the oldest. Against the double-precision mean of the
    // window at every frame; a plain float running sum is computed beside it to show the
    // drift the compensation removes.
    const int window = 16;
    TemporalHistory mean(meanOf(window));
    TemporalHistory ema(emaOf(0.05f));
    std::deque<float> last;
    float naive = 0;
    double emaRef = 0, worstMean = 0, worstEma = 0, worstNaive = 0;
    for (int f = 0; f < 10000; ++f) {
        const io::Image frame = noiseFrame(1, 1, std::uint64_t(f), 1000.0f, 1.0f);
        const float x = frame.at(0, 0).r;
        last.push_back(x);
        naive += x;
        if (int(last.size()) > window) {
            naive -= last.front();
            last.pop_front();
        }
        double sum = 0;
        for (float l : last) sum += double(l);
        const double exact = sum / double(last.size());
        worstMean = std::max(worstMean,
                             std::abs(double(mean.accumulate(frame).at(0, 0).r) - exact) / exact);
        worstNaive =
            std::max(worstNaive, std::abs(double(naive / float(last.size())) - exact) / exact);
        emaRef += std::max(0.05, 1.0 / double(f + 1)) * (double(x) - emaRef);
        worstEma = std::max(worstEma,
                            std::abs(double(ema.accumulate(frame).at(0, 0).r) - emaRef) / emaRef);
    }
    INFO("worst relative error: mean " << worstMean << ", ema " << worstEma << ", plain float sum "
                                       << worstNaive);
    CHECK(worstMean < 2e-7); // about one fp32 rounding (6e-8) of the result, at every frame
    CHECK(worstEma < 2e-7);
    CHECK(worstNaive > 10 * worstMean); // the test can see drift: the plain sum has it
}

TEST_CASE("a size change or reset() starts a new history", "[temporal]") {
    for (const TemporalOptions& options : {meanOf(4), emaOf(0.1f)}) {
        TemporalHistory h(options);
        h.accumulate(flat(4, 4, 1.0f));
        h.accumulate(flat(4, 4, 1.0f));
        CHECK(h.frames() == 2);
        const io::Image& resized = h.accumulate(flat(8, 4, 3.0f));
        CHECK(resized.width() == 8);
        CHECK(resized.at(7, 3).r == 3.0f); // nothing of the 4x4 history
        CHECK(h.frames() == 1);
        CHECK(h.resets() == 1);
        h.reset();
        CHECK(h.accumulate(flat(8, 4, 5.0f)).at(0, 0).r == 5.0f);
        CHECK(h.resets() == 2);
    }
}
