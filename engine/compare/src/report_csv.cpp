// results.csv (report.hpp).
#include "report_format.hpp"
#include "weave/compare/report.hpp"

namespace weave::compare {

const std::vector<std::string>& timingColumns() {
    static const std::vector<std::string> columns{"raster_ms", "resolve_ms", "total_ms", "wall_ms"};
    return columns;
}

namespace {

void writeHeader(std::ostream& out) {
    out << "scene,scheme,pattern,backend,filter,spp,width,height,raster_ms,resolve_ms,total_ms,"
           "wall_ms,rmse,psnr,ssim,lowpass_rmse,spectrum_peak_ratio,rmse_std,lowpass_rmse_std,"
           "seeds,modelled_samples_shaded,hw_primitives,hw_coverage_tests,hw_samples_shaded,"
           "hw_resolve_bytes,hw_table_bits,tile,subpixel_bits,nan_samples,image,planes,"
           "framebuffer,frames,temporal,temporal_parameter,variation,hw_accumulated_coverage_tests,"
           "hw_accumulated_bytes,hw_accumulated_table_bits,temporal_rejected_pixels\n";
}

void writeRows(const SweepResult& result, std::ostream& out) {
    for (const SweepRow& r : result.rows) {
        const render::HardwareCost& hw = r.hardwareCost; // hw_samples_shaded empty: not counted
        out << csvField(r.scene) << "," << r.scheme << "," << csvField(r.pattern) << ","
            << r.backend << "," << r.filter << "," << r.spp << "," << r.width << "," << r.height
            << "," << timing(r.rasterMs) << "," << timing(r.resolveMs) << "," << timing(r.totalMs)
            << "," << timing(r.wallMs) << "," << number(r.metrics.rmse) << ","
            << number(r.metrics.psnr) << "," << number(r.metrics.ssim) << ","
            << number(r.metrics.lowpassRmse) << "," << number(r.metrics.spectrumPeakRatio) << ","
            << number(r.rmseStd) << "," << number(r.lowpassRmseStd) << "," << r.seeds << ","
            << r.modelledSamplesShaded << "," << hw.primitives << "," << hw.coverageTests << ","
            << (hw.samplesShaded ? std::to_string(*hw.samplesShaded) : "") << ","
            << hw.resolveBytes() << "," << hw.tableBits << ","
            << (r.tileWidth > 0 ? std::to_string(r.tileWidth) + "x" + std::to_string(r.tileHeight)
                                : "")
            << "," << (r.subPixelBits > 0 ? std::to_string(r.subPixelBits) : "") << ","
            << r.nanSamples << "," << csvField(r.image) << "," << r.planes << "," << r.framebuffer
            << "," << r.frames << "," << r.temporal << "," << r.temporalParameter << ","
            << r.variation << "," << (r.overFrames ? r.accumulatedCoverageTests : hw.coverageTests)
            << "," << (r.overFrames ? r.accumulatedBytes : hw.resolveBytes()) << ","
            << (r.overFrames ? r.accumulatedTableBits : hw.tableBits) << ","
            << r.temporalRejectedPixels << "\n";
    }
}

} // namespace

void writeResultsCsv(const std::vector<const SweepResult*>& results, std::ostream& out) {
    writeHeader(out);
    for (const SweepResult* result : results) writeRows(*result, out);
}

void writeResultsCsv(const SweepResult& result, std::ostream& out) {
    writeHeader(out);
    writeRows(result, out);
}

} // namespace weave::compare
