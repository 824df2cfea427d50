// Image error metrics of `weave compare` (DESIGN.md section 6), all on linear values
// (io::Image RGBA32F as rendered, never the sRGB preview). Alpha is ignored: the metrics
// judge colour. Every function takes two images of the same size (`test` against
// `reference`) and throws std::invalid_argument naming both sizes when they differ or are
// empty. Non-finite values propagate (an image with NaN has NaN errors): a broken render is
// never scored as a good one.
//
//   rmse          sqrt(mean over pixels and the R, G, B channels of (test - reference)^2).
//   psnr          20 log10(kPsnrPeak / rmse) in dB with peak 1.0, the white of the built-in
//                 scenes' linear range; +inf when rmse is 0. HDR scenes can exceed the peak,
//                 so PSNR is a convenience, RMSE the measure.
//   ssim          mean SSIM (Wang et al. 2004) of the Rec. 709 luminances: Gaussian window
//                 of sigma 1.5 px truncated at radius 5 (the 11x11 window), C1 = (0.01 L)^2,
//                 C2 = (0.03 L)^2 with L = 1; every pixel is a window centre and near the
//                 borders the window is cut off and renormalised (no padding values).
//                 1 for identical images.
//   lowpassRmse   RMSE after both images are blurred by gaussianBlur (sigma kLowpassSigma):
//                 the fine noise averages out, structured error (moire, aliasing at low
//                 frequencies) survives. The blur is linear, so this is the RMSE of the
//                 blurred error image.
//   errorSpectrum the periodogram of the luminance error e = Y(test) - Y(reference), its
//                 mean removed, multiplied by a separable Hann window (so that the image
//                 borders, which are not periodic, do not leak power along the axes):
//                 P(u, v) = |DFT(w e)(u, v)|^2 / sum(w^2), so that white noise of variance
//                 s^2 has E[P] = s^2 at every frequency. Computed with FFTW (exact, any
//                 size, O(N log N): error images of 1024^2 take milliseconds, a plain DFT
//                 minutes).
//   peakToMedian  the spectrum's largest value over its median, DC excluded. Coherent
//                 aliasing concentrates error power at a few frequencies and gives a large
//                 ratio; white noise gives about ln(N)/ln(2) (the maximum of N exponential
//                 variables over their median), ~16 for 256x256.
#pragma once

#include <vector>

#include "weave/io/image.hpp"

namespace weave::compare {

inline constexpr double kPsnrPeak = 1.0;
inline constexpr double kSsimSigma = 1.5;
inline constexpr int kSsimRadius = 5;
inline constexpr double kLowpassSigma = 1.5;

double rmse(const io::Image& test, const io::Image& reference);
double psnr(double rmse); // from an RMSE, peak kPsnrPeak
double ssim(const io::Image& test, const io::Image& reference);
double lowpassRmse(const io::Image& test, const io::Image& reference);

// Gaussian blur of every channel (alpha too), sigma in pixels (> 0), truncated at
// ceil(3 sigma); near the borders the kernel is cut off and renormalised.
io::Image gaussianBlur(const io::Image& image, double sigma);

// Per-pixel |test - reference| luminance, the map `weave compare` shows and picks its
// insets from.
std::vector<float> luminanceErrorMap(const io::Image& test, const io::Image& reference);

struct ErrorSpectrum {
    int width = 0;  // frequencies u in [0, width), v in [0, height), DFT order: bin 0 is DC,
    int height = 0; // bins above width/2 are negative frequencies
    std::vector<double> power; // row-major, power[v * width + u]
    double at(int u, int v) const {
        return power[std::size_t(v) * std::size_t(width) + std::size_t(u)];
    }
};

ErrorSpectrum errorSpectrum(const io::Image& test, const io::Image& reference);

// max / median of spectrum.power without the DC bin; 0 when that median is 0 and so is the
// maximum (no error at all) or when there is no bin but DC (a 1x1 image), +inf when only
// the median is 0.
double peakToMedian(const ErrorSpectrum& spectrum);

// All of the above for one image against its reference.
struct ImageMetrics {
    double rmse = 0;
    double psnr = 0;
    double ssim = 0;
    double lowpassRmse = 0;
    double spectrumPeakRatio = 0;
};

ImageMetrics measure(const io::Image& test, const io::Image& reference);

} // namespace weave::compare
