#include "report_html.hpp"

#include <algorithm>
#include <map>
#include <sstream>
#include <tuple>

#include "insets.hpp"
#include "report_format.hpp"
#include "weave/compare/report.hpp"
#include "weave/io/image_io.hpp"

namespace weave::compare {

namespace {

// What a reference is, in words, for labels.
std::string describeReference(const Reference& ref) {
    if (ref.method == "wheel-exact")
        return "exact time integral, " + std::to_string(ref.spp) + " stratified points per pixel";
    if (ref.method == "volume-rays") return "CPU ray integral at the rays of " + ref.pattern;
    if (ref.method == "jittered-tables")
        return "jittered, " + std::to_string(ref.spp) + " spp in " + std::to_string(ref.passes) +
               " independent tables of " + std::to_string(ref.passSpp);
    return "random, " + std::to_string(ref.spp) + " spp";
}

} // namespace

std::string sceneSectionHtml(const SweepResult& result, const SweepRequest& request,
                             const std::filesystem::path& images, bool errorVsTimePlot,
                             int heading) {
    const auto tag = [](int level, bool end) {
        return std::string(end ? "</h" : "<h") + std::to_string(std::min(level, 6)) + ">";
    };
    const std::string h1 = tag(heading, false), h1End = tag(heading, true);
    const std::string h2 = tag(heading + 1, false), h2End = tag(heading + 1, true);
    const std::string h3 = tag(heading + 2, false), h3End = tag(heading + 2, true);
    // PNG copies, error maps and insets of every image, grouped by (filter, spp, and for
    // volumes framebuffer and planes).
    using GroupKey = std::tuple<std::string, int, std::string, int>;
    std::map<GroupKey, std::vector<const SweepRow*>> groups;
    for (const SweepRow& row : result.rows)
        groups[{row.filter, row.spp, row.framebuffer, row.planes}].push_back(&row);
    const auto referenceOf = [&](const SweepRow& row) -> const Reference& {
        for (const Reference& ref : result.references)
            if (ref.filter == row.filter && (ref.pattern.empty() || ref.pattern == row.pattern))
                return ref;
        throw CompareError("no reference for the " + row.filter + " row " + row.image);
    };
    for (const Reference& ref : result.references)
        io::writePng(ref.image,
                     (images / pngName(referenceImageName(request.scene, ref.filter, ref.pattern)))
                         .string());
    std::ostringstream sections;
    for (const auto& [key, rows] : groups) {
        // The group's references (volumes: one per table), in the order of their rows.
        std::vector<const Reference*> groupReferences;
        for (const SweepRow* row : rows)
            if (std::find(groupReferences.begin(), groupReferences.end(), &referenceOf(*row)) ==
                groupReferences.end())
                groupReferences.push_back(&referenceOf(*row));
        const Reference& ref = *groupReferences.front();
        std::vector<const io::Image*> imagesOfGroup;
        for (const SweepRow* row : rows) imagesOfGroup.push_back(&row->rendered);
        const InsetPlan plan = planInsets(imagesOfGroup, ref.image);
        const auto& [filterName, spp, framebuffer, planes] = key;
        sections << h3 << htmlEscape(filterName) << ", " << spp << " spp"
                 << (planes > 0 ? ", " + std::to_string(planes) + " planes, " + framebuffer : "")
                 << h3End << "\n"
                 << "<p>Insets (x" << plan.zoom << ", nearest neighbour) are the regions of "
                 << plan.size << "x" << plan.size
                 << " px with the largest summed luminance error over this group; error maps "
                    "show |error| with white at "
                 << number(plan.errorScale) << ".</p>\n<table class=\"images\"><tr><th>"
                 << "image</th><th>full</th><th>error</th>";
        for (std::size_t i = 0; i < plan.regions.size(); ++i)
            sections << "<th>inset " << i + 1 << " (" << plan.regions[i].x << ", "
                     << plan.regions[i].y << ")</th>";
        sections << "</tr>\n";
        const auto addRow = [&](const std::string& label, const io::Image& image,
                                const std::string& exrName, const Reference* judgedBy) {
            const std::string base = exrName.substr(0, exrName.size() - 4);
            io::writePng(image, (images / (base + ".png")).string());
            sections << "<tr><td>" << label << "</td><td><img src=\"images/" << base
                     << ".png\"></td><td>";
            if (judgedBy) {
                writeErrorMap(image, judgedBy->image, plan.errorScale,
                              (images / (base + ".error.png")).string());
                sections << "<img src=\"images/" << base << ".error.png\">";
            }
            sections << "</td>";
            for (std::size_t i = 0; i < plan.regions.size(); ++i) {
                const std::string inset = base + ".inset" + std::to_string(i + 1) + ".png";
                writeInset(image, plan.regions[i], plan.size, plan.zoom, (images / inset).string());
                sections << "<td><img src=\"images/" << inset << "\"></td>";
            }
            sections << "</tr>\n";
        };
        for (const Reference* r : groupReferences)
            addRow("reference (" + htmlEscape(describeReference(*r)) + ")", r->image,
                   referenceImageName(request.scene, r->filter, r->pattern), nullptr);
        for (const SweepRow* row : rows) {
            const std::string exrName = row->image.substr(std::string("images/").size());
            const std::string overFrames = row->overFrames
                                               ? ", " + row->variation + ", " + row->temporal +
                                                     row->temporalParameter + ", " +
                                                     std::to_string(row->frames) + " frames"
                                               : "";
            addRow(htmlEscape(row->scheme + " / " + row->backend) + "<br><small>" +
                       htmlEscape(row->pattern + overFrames) + ", RMSE " +
                       number(row->metrics.rmse) + ", low-pass " +
                       number(row->metrics.lowpassRmse) + ", " + timing(row->totalMs) +
                       " ms</small>",
                   row->rendered, exrName, &referenceOf(*row));
        }
        sections << "</table>\n";
    }

    std::ostringstream html;
    html << h1 << htmlEscape(heading == 1 ? "weave compare: " : "")
         << htmlEscape(sceneLabel(request.scene)) << ", " << request.width << "x" << request.height
         << h1End << "\n<p>Device: " << htmlEscape(result.device) << ". Errors against "
         << (result.kind == SceneKind::Moving
                 ? "the exact time integral of the wheels, filtered over stratified points. "
             : result.kind == SceneKind::Volume
                 ? "the CPU ray integral in double precision at each table's own rays, "
                   "resolved with the same filter: what remains is the slicing's error "
                   "(depth aliasing, quantisation). "
             : result.kind == SceneKind::Lens || result.kind == SceneKind::Lit
                 ? "the mean of many independent 1x1 tables of jittered samples (position "
                   "and lens or light point stratified in every pixel, a new seed per "
                   "table) through multipass. "
                 : "a reference of uncorrelated stratified samples (random scheme, mask "
                   "backend). ")
         << "Low-pass RMSE blurs both images "
            "with a Gaussian of sigma 1.5 px first: structured aliasing survives it, fine noise "
            "does not. Times are GPU timestamps (median).</p>\n";
    html << h2 << "References" << h2End
         << "\n<table><tr><th>filter</th><th>method</th><th>spp</th><th>passes</th>"
            "<th>error estimate (RMSE)</th><th>smallest RMSE judged</th><th>low-pass estimate"
            "</th><th>smallest low-pass judged</th><th>converged</th><th>cache</th></tr>\n";
    for (std::size_t i = 0; i < result.references.size(); ++i) {
        const Reference& ref = result.references[i];
        const SweepResult::ReferenceCheck& check = result.referenceChecks[i];
        html << "<tr><td>" << htmlEscape(ref.filter) << "</td><td>"
             << htmlEscape(describeReference(ref)) << "</td><td>" << ref.spp << "</td><td>"
             << ref.passes << "</td><td>" << number(ref.rmseEstimate) << "</td><td>"
             << number(check.smallestRmse) << "</td><td>" << number(ref.lowpassRmseEstimate)
             << "</td><td>" << number(check.smallestLowpassRmse) << "</td><td"
             << (check.converged ? ">yes"
                                 : " class=\"bad\">NO: the reference is not 10x "
                                   "better than what it judges")
             << "</td><td>" << (ref.fromCache ? "loaded" : "rendered") << "</td></tr>\n";
    }
    html << "</table>\n";
    if (errorVsTimePlot)
        html << h2 << "Error against time" << h2End << "\n<img src=\"error_vs_time.png\">\n";
    html << h2 << "Results" << h2End << "\n<table><tr>";
    std::istringstream csvText([&] {
        std::ostringstream s;
        writeResultsCsv(result, s);
        return s.str();
    }());
    std::string line;
    bool header = true;
    while (std::getline(csvText, line)) {
        if (!header) html << "<tr>";
        std::string cell;
        std::istringstream cells(line);
        while (std::getline(cells, cell, ','))
            html << (header ? "<th>" : "<td>") << htmlEscape(cell) << (header ? "</th>" : "</td>");
        html << "</tr>\n";
        header = false;
    }
    html << "</table>\n";
    if (!result.skipped.empty()) {
        html << h2 << "Skipped combinations" << h2End
             << "\n<table><tr><th>scheme</th><th>backend</th>"
                "<th>filter</th><th>spp</th><th>planes</th><th>framebuffer</th><th>reason</th></"
                "tr>\n";
        for (const SkippedCombination& s : result.skipped)
            html << "<tr><td>" << htmlEscape(s.scheme) << "</td><td>" << htmlEscape(s.backend)
                 << "</td><td>" << htmlEscape(s.filter) << "</td><td>" << s.spp << "</td><td>"
                 << (s.planes > 0 ? std::to_string(s.planes) : "") << "</td><td>"
                 << htmlEscape(s.framebuffer) << "</td><td>" << htmlEscape(s.reason)
                 << "</td></tr>\n";
        html << "</table>\n";
    }
    html << h2 << "Images" << h2End << "\n" << sections.str();
    return html.str();
}

std::string summaryHtml(const std::vector<SummaryRow>& summary, bool costPlot) {
    std::ostringstream html;
    html << "<h2>Summary across scenes</h2>\n<p>Per table, backend, spp and filter: the "
            "geometric mean over scenes of its error ratio to the Accumulation Buffer "
            "(accum-1x1-S at the same spp and sub-pixel bits) in the same scene; below 1 it "
            "has less error. The worst scene is the one with the highest low-pass ratio; the "
            "rank orders the tables of each scene by low-pass RMSE (1 = least). Table bits: "
            "what the hardware would store (Tw Th N 2 bits). <i>models</i>: today-1x1 = one "
            "programmable pattern in every pixel (NVIDIA, Intel, Metal), today-2x2 = a "
            "programmable 2x2 grid up to 8 spp (AMD before RDNA, D3D12 Tier 2), standard = the "
            "standard 4x positions, proposal = what today's hardware cannot hold.</p>\n";
    if (costPlot) html << "<img src=\"error_vs_cost.png\">\n";
    html << "<table><tr><th>table</th><th>backend</th><th>filter</th><th>spp</th><th>tile</th>"
            "<th>bits</th><th>models</th><th>scenes</th><th>RMSE ratio</th><th>low-pass ratio"
            "</th><th>spectrum peak ratio</th><th>worst scene (low-pass ratio)</th><th>mean "
            "rank</th><th>table bits</th><th>tests / pixel</th></tr>\n";
    for (const SummaryRow& r : summary)
        html << "<tr><td>" << htmlEscape(r.pattern) << "</td><td>" << r.backend << "</td><td>"
             << htmlEscape(r.filter) << "</td><td>" << r.spp << "</td><td>" << r.tileWidth << "x"
             << r.tileHeight << "</td><td>" << r.subPixelBits << "</td><td>" << r.models
             << "</td><td>" << r.scenes << "</td><td>" << number(r.rmseRatio) << "</td><td>"
             << number(r.lowpassRatio) << "</td><td>" << number(r.peakRatio) << "</td><td>"
             << htmlEscape(r.worstScene) << " (" << number(r.worstLowpassRatio) << ")</td><td>"
             << number(r.meanRank) << "</td><td>" << r.tableBits << "</td><td>"
             << number(r.coverageTestsPerPixel) << "</td></tr>\n";
    html << "</table>\n";
    return html.str();
}

} // namespace weave::compare
