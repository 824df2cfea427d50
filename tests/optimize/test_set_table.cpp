// RenderSession::setTable (Backend::setTable): a mask session's table replaced in place
// renders what a session made with that table renders, bit for bit; what cannot be swapped
// is refused by name. Under the validation layer.
#include <cstring>

#include <catch2/catch.hpp>

#include "../vk/vk_test_context.hpp"
#include "weave/optimize/moves.hpp"
#include "weave/render/renderer.hpp"
#include "weave/render/session.hpp"
#include "weave/samplepatterns/table_io.hpp"

using weave::vulkan::testing::ValidatedContext;
namespace render = weave::render;
namespace sp = weave::sp;

namespace {

render::RenderRequest request(const std::string& scene, const sp::InterleavedTable& table,
                              const std::string& filter, const std::string& backend = "mask") {
    render::RenderRequest r;
    r.scene = scene;
    r.settings.width = 72;
    r.settings.height = 56;
    r.settings.filter = weave::resolve::parseFilter(filter);
    r.backendName = backend;
    r.table = render::TableRequest::of(table);
    return r;
}

bool sameImage(const weave::io::Image& a, const weave::io::Image& b) {
    return a.width() == b.width() && a.height() == b.height() &&
           std::memcmp(a.data(), b.data(), a.pixelCount() * sizeof(weave::io::Rgba)) == 0;
}

// il-4x4-4 with many of its samples moved within their pixels.
sp::InterleavedTable moved(const sp::InterleavedTable& table, std::uint64_t seed) {
    sp::InterleavedTable t = table;
    weave::optimize::MoveGenerator moves(t, false);
    weave::optimize::Rng rng(seed);
    for (int i = 0; i < 100; ++i) moves.apply(t, moves.propose(rng));
    t.name = table.name + "-moved";
    return t;
}

} // namespace

TEST_CASE_METHOD(ValidatedContext,
                 "setTable: a mask session's swapped table renders as a fresh session with it") {
    const sp::InterleavedTable start = sp::loadTable("il-4x4-4");
    const sp::InterleavedTable next = moved(start, 1);
    // box resolves in the shade pass (only the positions are uploaded); gaussian writes the
    // sample buffer and its gather resolve is rebuilt.
    for (const std::string filter : {"box", "gaussian"}) {
        for (const std::string scene : {"fence", "checker-horizon"}) {
            INFO(scene << ", " << filter);
            render::RenderSession swapped(ctx, request(scene, start, filter));
            const weave::io::Image before = swapped.renderFrame().image;
            swapped.setTable(next);
            CHECK(swapped.settings().table->name == next.name);
            const weave::io::Image after = swapped.renderFrame().image;
            render::RenderSession fresh(ctx, request(scene, next, filter));
            CHECK(sameImage(after, fresh.renderFrame().image));
            CHECK_FALSE(sameImage(before, after)); // the swap changed the image
            swapped.setTable(start);               // and back
            CHECK(sameImage(swapped.renderFrame().image, before));
        }
    }
}

TEST_CASE_METHOD(ValidatedContext, "setTable: another layout or backend is refused by name") {
    const sp::InterleavedTable start = sp::loadTable("il-4x4-4");
    render::RenderSession session(ctx, request("fence", start, "box"));
    const weave::io::Image before = session.renderFrame().image;
    CHECK_THROWS_WITH(session.setTable(sp::loadTable("il-8x8-4")),
                      Catch::Contains("cannot replace table il-4x4-4 by il-8x8-4") &&
                          Catch::Contains("its tile differs"));
    CHECK_THROWS_WITH(session.setTable(sp::loadTable("il-4x4-8")),
                      Catch::Contains("cells' sample counts differ"));
    sp::InterleavedTable coarser = start;
    coarser.subPixelBits = 3;
    CHECK_THROWS_WITH(session.setTable(coarser), Catch::Contains("sub-pixel bits differ"));
    sp::InterleavedTable broken = start;
    broken.samples[1].pos = broken.samples[0].pos; // two samples on one point
    CHECK_THROWS_AS(session.setTable(broken), sp::TableError);
    // Refused swaps left the session as it was.
    CHECK(session.settings().table->name == "il-4x4-4");
    CHECK(sameImage(session.renderFrame().image, before));

    render::RenderSession grids(ctx, request("fence", start, "box", "grids"));
    CHECK_THROWS_WITH(grids.setTable(moved(start, 2)),
                      Catch::Contains("backend grids cannot replace its table"));
}
