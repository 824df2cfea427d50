#include "weave/compare/metrics.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>

namespace weave::compare {

namespace {

void checkSameSize(const io::Image& test, const io::Image& reference) {
    if (test.empty() || reference.empty() || test.width() != reference.width() ||
        test.height() != reference.height())
        throw std::invalid_argument("compare: image of " + std::to_string(test.width()) + "x" +
                                    std::to_string(test.height()) + " against a reference of " +
                                    std::to_string(reference.width()) + "x" +
                                    std::to_string(reference.height()));
}

std::vector<double> gaussianKernel(double sigma, int radius) {
    std::vector<double> k(std::size_t(2 * radius + 1));
    for (int i = -radius; i <= radius; ++i)
        k[std::size_t(i + radius)] = std::exp(-0.5 * i * i / (sigma * sigma));
    return k;
}

// One separable pass of a kernel along x (stride 1) or y over a plane of doubles, the
// kernel cut off at the borders and renormalised over what remains.
std::vector<double> convolveAxis(const std::vector<double>& in, int width, int height,
                                 const std::vector<double>& kernel, bool alongX) {
    const int radius = int(kernel.size() / 2);
    std::vector<double> out(in.size());
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            double sum = 0, weights = 0;
            for (int i = -radius; i <= radius; ++i) {
                const int sx = alongX ? x + i : x;
                const int sy = alongX ? y : y + i;
                if (sx < 0 || sy < 0 || sx >= width || sy >= height) continue;
                const double w = kernel[std::size_t(i + radius)];
                sum += w * in[std::size_t(sy) * std::size_t(width) + std::size_t(sx)];
                weights += w;
            }
            out[std::size_t(y) * std::size_t(width) + std::size_t(x)] = sum / weights;
        }
    }
    return out;
}

std::vector<double> blurPlane(const std::vector<double>& plane, int width, int height, double sigma,
                              int radius) {
    const std::vector<double> kernel = gaussianKernel(sigma, radius);
    return convolveAxis(convolveAxis(plane, width, height, kernel, true), width, height, kernel,
                        false);
}

std::vector<double> luminancePlane(const io::Image& image) {
    std::vector<double> plane(image.pixelCount());
    for (std::size_t i = 0; i < plane.size(); ++i)
        plane[i] = double(io::luminance(image.data()[i]));
    return plane;
}

using FftwBuffer = std::unique_ptr<fftw_complex, decltype(&fftw_free)>;

} // namespace

double rmse(const io::Image& test, const io::Image& reference) {
    checkSameSize(test, reference);
    double sum = 0;
    for (std::size_t i = 0; i < test.pixelCount(); ++i) {
        const io::Rgba a = test.data()[i], b = reference.data()[i];
        const double dr = double(a.r) - double(b.r), dg = double(a.g) - double(b.g),
                     db = double(a.b) - double(b.b);
        sum += dr * dr + dg * dg + db * db;
    }
    return std::sqrt(sum / (3.0 * double(test.pixelCount())));
}

double psnr(double rmseValue) {
    if (rmseValue == 0) return std::numeric_limits<double>::infinity();
    return 20.0 * std::log10(kPsnrPeak / rmseValue);
}

double ssim(const io::Image& test, const io::Image& reference) {
    checkSameSize(test, reference);
    const int w = test.width(), h = test.height();
    const std::vector<double> x = luminancePlane(test), y = luminancePlane(reference);
    std::vector<double> xx(x.size()), yy(x.size()), xy(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        xx[i] = x[i] * x[i];
        yy[i] = y[i] * y[i];
        xy[i] = x[i] * y[i];
    }
    const auto blur = [&](const std::vector<double>& p) {
        return blurPlane(p, w, h, kSsimSigma, kSsimRadius);
    };
    const std::vector<double> mx = blur(x), my = blur(y), mxx = blur(xx), myy = blur(yy),
                              mxy = blur(xy);
    constexpr double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03; // (K L)^2 with L = 1
    double sum = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double vx = mxx[i] - mx[i] * mx[i], vy = myy[i] - my[i] * my[i];
        const double cov = mxy[i] - mx[i] * my[i];
        sum += ((2 * mx[i] * my[i] + c1) * (2 * cov + c2)) /
               ((mx[i] * mx[i] + my[i] * my[i] + c1) * (vx + vy + c2));
    }
    return sum / double(x.size());
}

io::Image gaussianBlur(const io::Image& image, double sigma) {
    if (!(sigma > 0)) throw std::invalid_argument("gaussianBlur: sigma must be > 0");
    const int w = image.width(), h = image.height();
    const int radius = int(std::ceil(3.0 * sigma));
    io::Image out(w, h);
    std::vector<double> plane(image.pixelCount());
    for (float io::Rgba::*channel : {&io::Rgba::r, &io::Rgba::g, &io::Rgba::b, &io::Rgba::a}) {
        for (std::size_t i = 0; i < plane.size(); ++i) plane[i] = double(image.data()[i].*channel);
        const std::vector<double> blurred = blurPlane(plane, w, h, sigma, radius);
        for (std::size_t i = 0; i < plane.size(); ++i) out.data()[i].*channel = float(blurred[i]);
    }
    return out;
}

double lowpassRmse(const io::Image& test, const io::Image& reference) {
    checkSameSize(test, reference);
    return rmse(gaussianBlur(test, kLowpassSigma), gaussianBlur(reference, kLowpassSigma));
}

std::vector<float> luminanceErrorMap(const io::Image& test, const io::Image& reference) {
    checkSameSize(test, reference);
    std::vector<float> map(test.pixelCount());
    for (std::size_t i = 0; i < map.size(); ++i)
        map[i] = std::abs(io::luminance(test.data()[i]) - io::luminance(reference.data()[i]));
    return map;
}

ErrorSpectrum errorSpectrum(const io::Image& test, const io::Image& reference) {
    checkSameSize(test, reference);
    const int w = test.width(), h = test.height();
    const std::size_t n = test.pixelCount();
    std::vector<double> e(n);
    double mean = 0;
    for (std::size_t i = 0; i < n; ++i) {
        e[i] = double(io::luminance(test.data()[i])) - double(io::luminance(reference.data()[i]));
        mean += e[i];
    }
    mean /= double(n);
    // Hann window, periodic form, so that a size of 1 keeps its one value.
    const auto hann = [](int i, int size) {
        return size == 1 ? 1.0 : 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * i / size);
    };
    FftwBuffer buffer(fftw_alloc_complex(n), fftw_free);
    if (!buffer) throw std::bad_alloc();
    double windowEnergy = 0;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
            const double window = hann(x, w) * hann(y, h);
            buffer.get()[i][0] = window * (e[i] - mean);
            buffer.get()[i][1] = 0;
            windowEnergy += window * window;
        }
    }
    // FFTW_ESTIMATE plans without timing trials, so the result does not depend on the load
    // of the machine (same inputs, same numbers).
    const fftw_plan plan =
        fftw_plan_dft_2d(h, w, buffer.get(), buffer.get(), FFTW_FORWARD, FFTW_ESTIMATE);
    fftw_execute(plan);
    fftw_destroy_plan(plan);
    ErrorSpectrum spectrum{w, h, std::vector<double>(n)};
    for (std::size_t i = 0; i < n; ++i) {
        const double re = buffer.get()[i][0], im = buffer.get()[i][1];
        spectrum.power[i] = windowEnergy > 0 ? (re * re + im * im) / windowEnergy : 0;
    }
    return spectrum;
}

double peakToMedian(const ErrorSpectrum& spectrum) {
    if (spectrum.power.size() < 2) return 0.0;
    std::vector<double> values(spectrum.power.begin() + 1, spectrum.power.end()); // no DC
    const double peak = *std::max_element(values.begin(), values.end());
    const auto middle = values.begin() + std::ptrdiff_t(values.size() / 2);
    std::nth_element(values.begin(), middle, values.end());
    const double median = *middle;
    if (median > 0) return peak / median;
    return peak > 0 ? std::numeric_limits<double>::infinity() : 0.0;
}

ImageMetrics measure(const io::Image& test, const io::Image& reference) {
    ImageMetrics m;
    m.rmse = rmse(test, reference);
    m.psnr = psnr(m.rmse);
    m.ssim = ssim(test, reference);
    m.lowpassRmse = lowpassRmse(test, reference);
    m.spectrumPeakRatio = peakToMedian(errorSpectrum(test, reference));
    return m;
}

} // namespace weave::compare
