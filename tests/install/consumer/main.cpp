// A user's program against an installed weave: loads a shipped table with
// weave::samplepatterns, renders a built-in scene headless through weave::engine under the
// validation layer, and checks the image. Exits non-zero, with the reason on stderr, when any
// step fails.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "weave/render/renderer.hpp"
#include "weave/samplepatterns/table_io.hpp"
#include "weave/vk/context.hpp"

using namespace weave;

namespace {

int fail(const std::string& why) {
    std::fprintf(stderr, "weave_consumer: %s\n", why.c_str());
    return 1;
}

} // namespace

int main() try {
    // The installed tables, not the source tree's (consumer_test.sh sets WEAVE_TABLES_DIR).
    namespace fs = std::filesystem;
    if (!fs::equivalent(sp::shippedTablesDir(), CONSUMER_TABLES_DIR))
        return fail("shipped tables come from " + sp::shippedTablesDir() + ", not the package's " +
                    CONSUMER_TABLES_DIR);
    if (!fs::exists(CONSUMER_WEAVE_PROGRAM))
        return fail(std::string("no installed program ") + CONSUMER_WEAVE_PROGRAM);

    const sp::InterleavedTable table = sp::loadTable("il-4x4-4");
    if (table.tileWidth != 4 || table.tileHeight != 4 || table.sampleCount() != 64)
        return fail("il-4x4-4 is not 4x4 with 64 samples");

    vulkan::tuneAllocatorForLlvmpipe(); // as a program on lavapipe should (context.hpp)
    vulkan::ContextOptions options = vulkan::withEnvironment({});
    options.validation = true;
    std::optional<vulkan::Context> ctx(std::in_place, options);
    const std::shared_ptr<const vulkan::ValidationLog> log = ctx->sharedValidationLog();

    render::RenderRequest request;
    request.scene = "zoneplate";
    request.settings.width = 64;
    request.settings.height = 48;
    request.table = render::TableRequest::of(table, "il-4x4-4");
    const render::RenderReport report = render::renderScene(request, *ctx);
    ctx.reset(); // what destroying the device logs counts too

    if (log->count() != 0) return fail("validation messages:\n" + log->summary());
    const io::Image& image = report.frame.image;
    if (image.width() != 64 || image.height() != 48)
        return fail("the image is " + std::to_string(image.width()) + "x" +
                    std::to_string(image.height()) + ", not 64x48");
    // The zone plate is rings of black and white: a mean near 0.5 and both extremes present.
    double sum = 0;
    float lo = 1e30f, hi = -1e30f;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const float l = io::luminance(image.at(x, y));
            sum += double(l);
            lo = l < lo ? l : lo;
            hi = l > hi ? l : hi;
        }
    const double mean = sum / double(image.pixelCount());
    if (!(mean > 0.1 && mean < 0.9) || !(hi - lo > 0.5))
        return fail("the image looks empty: mean " + std::to_string(mean) + ", range " +
                    std::to_string(lo) + " to " + std::to_string(hi));
    std::printf("weave_consumer: %s, %s, %dx%d, mean luminance %.3f, 0 validation messages\n",
                report.device.c_str(), report.plan.pattern.c_str(), image.width(), image.height(),
                mean);
    return 0;
} catch (const std::exception& e) {
    return fail(e.what());
}
