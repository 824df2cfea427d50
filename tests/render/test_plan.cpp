// The frame plan (DESIGN.md section 4): what a frame needs, on the CPU, no device.
#include <cmath>
#include <filesystem>
#include <string>

#include <catch2/catch.hpp>

#include "skip.hpp"
#include "weave/render/frame_plan.hpp"
#include "weave/render/renderer.hpp"
#include "weave/samplepatterns/table_io.hpp"
#include "weave/scene/scene_loader.hpp"

using namespace weave;
using namespace weave::render;

namespace {

RenderSettings settingsFor(BackendKind backend, const std::string& table, int w = 64, int h = 48) {
    RenderSettings s;
    s.width = w;
    s.height = h;
    s.backend = backend;
    if (!table.empty()) {
        s.table = sp::loadTable(table);
        s.spp = static_cast<int>(s.table->samplesPerPixel());
    }
    return s;
}

// A flat 2D scene: pixel camera, everything in one plane, one flat material.
scene::SceneFeatures flat2D() {
    scene::SceneFeatures f;
    f.usesFlat = true;
    f.objectCount = 3;
    f.triangleCount = 3;
    return f;
}

bool hasTexturePipeline(const FramePlan& plan) {
    for (const auto& p : plan.pipelines)
        if (p.find("textures") != std::string::npos) return true;
    return false;
}

} // namespace

TEST_CASE("a flat 2D scene with mask has no depth attachment and no texture pipeline", "[plan]") {
    // needsDepth false and no texture material: nothing for depth or textures is planned.
    const FramePlan plan = makeFramePlan(flat2D(), settingsFor(BackendKind::Mask, "il-4x4-4"));
    CHECK_FALSE(plan.needsDepth);
    CHECK(plan.attachment("depth") == nullptr);
    CHECK_FALSE(plan.needsTextures);
    CHECK_FALSE(hasTexturePipeline(plan));
    // il-4x4-4 has 64 samples in a 4x4 tile, 4 in every cell: 4 coverage slots per pixel of
    // the 64x48 screen (8 bytes each), one band; no depth attachment, depth is the slots'.
    const PlanAttachment* coverage = plan.attachment("coverage");
    REQUIRE(coverage != nullptr);
    CHECK(plan.mask.value().coverageSlots == 4);
    CHECK(coverage->bytes() == 64u * 48u * 4u * 8u);
    CHECK(plan.mask.value().lattice == 16); // 1/16 px, which no buffer's size depends on
    CHECK(plan.mask.value().bands.size() == 1);
    CHECK(plan.materials.names() == std::vector<std::string>{"flat"});
    // Box: the shade pass resolves, so no sample buffer exists (the grids are the table's).
    CHECK(plan.mask.value().resolveInShade);
    CHECK(plan.attachment("samples") == nullptr);
    CHECK(plan.layers == 64);
    CHECK(plan.gridWidth == 16);  // ceil(64 / 4)
    CHECK(plan.gridHeight == 12); // ceil(48 / 4)
    // With the sample buffer asked for: one layer per table sample.
    RenderSettings separate = settingsFor(BackendKind::Mask, "il-4x4-4");
    separate.maskResolve = MaskResolve::SampleBuffer;
    const FramePlan separatePlan = makeFramePlan(flat2D(), separate);
    const PlanAttachment* samples = separatePlan.attachment("samples");
    REQUIRE(samples != nullptr);
    CHECK(samples->layers == 64);
    CHECK(samples->width == 16);
    CHECK(samples->height == 12);
}

TEST_CASE("mask resolves in its shade pass exactly where each pixel's gather list is its own mask",
          "[plan]") {
    const auto planFor = [](const std::string& table, const std::string& filter,
                            MaskResolve resolve = MaskResolve::Auto) {
        RenderSettings s = settingsFor(BackendKind::Mask, table);
        s.filter = resolve::parseFilter(filter);
        s.maskResolve = resolve;
        return makeFramePlan(flat2D(), s);
    };
    // The box filter (and its HDR-robust variant) on tables with a sample in every pixel.
    for (const std::string filter : {"box", "box-hdr"}) {
        const FramePlan plan = planFor("il-4x4-4", filter);
        INFO(filter);
        CHECK(plan.mask.value().resolveInShade);
        CHECK(plan.hasPass("shade+resolve band 0"));
        CHECK_FALSE(plan.hasPass("resolve"));
        CHECK(plan.hasPipeline("mask.shade+resolve"));
        CHECK_FALSE(plan.hasPipeline("resolve.gather"));
        CHECK(toJson(plan)["resolve"] == "in-shade");
        CHECK_FALSE(toJson(plan).contains("sample_buffer"));
    }
    // Wider filters gather from neighbours: the sample buffer and the gather pass.
    for (const std::string filter : {"tent", "gaussian", "mitchell", "lanczos3"}) {
        const FramePlan plan = planFor("il-4x4-4", filter);
        INFO(filter);
        CHECK_FALSE(plan.mask.value().resolveInShade);
        CHECK(plan.attachment("samples") != nullptr);
        CHECK(plan.hasPass("shade band 0"));
        CHECK(plan.hasPass("resolve"));
        CHECK(plan.hasPipeline("resolve.gather"));
        CHECK(toJson(plan)["resolve"] == "sample-buffer");
    }
    // Asked for, and the random scheme: always the sample buffer.
    CHECK_FALSE(planFor("il-4x4-4", "box", MaskResolve::SampleBuffer).mask.value().resolveInShade);
    RenderSettings random = settingsFor(BackendKind::Mask, "il-4x4-4");
    random.table.reset();
    random.random = resolve::makeRandomPattern(4, 1);
    CHECK_FALSE(makeFramePlan(flat2D(), random).mask.value().resolveInShade);
    // A table with pixels that hold no sample: their gather lists reach the neighbours.
    sp::InterleavedTable sparse = sp::loadTable("il-4x4-4");
    sparse.tileWidth = 8; // the same 64 samples over an 8x4 tile: columns 4..7 are empty
    sparse.name = "sparse";
    CHECK_FALSE(masksResolveInShade(sparse, resolve::parseFilter("box")));
    CHECK(masksResolveInShade(sp::loadTable("il-4x4-4"), resolve::parseFilter("box")));
}

TEST_CASE("the mask plan sizes the triangle setup table from the triangle count", "[plan]") {
    const vk::Extent2D small = maskSetupExtent(206, 16384);
    CHECK(small.width == 206);
    CHECK(small.height == 9);
    const vk::Extent2D large = maskSetupExtent(94000, 16384);
    CHECK(large.width == 16384);
    CHECK(large.height == 9 * 6); // ceil(94000 / 16384) rows of 9 texels
    CHECK(maskSetupExtent(0, 16384).width == 1);
    CHECK(maskSetupExtent(std::size_t{16384} * 1820, 16384).height == 16380);
    CHECK_THROWS_AS(maskSetupExtent(std::size_t{16384} * 1820 + 1, 16384), RenderError);
    const FramePlan plan = makeFramePlan(flat2D(), settingsFor(BackendKind::Mask, "il-4x4-4"));
    const PlanAttachment* setup = plan.attachment("triangle setup");
    REQUIRE(setup != nullptr);
    CHECK(setup->width == std::max<std::uint32_t>(1, std::uint32_t(flat2D().triangleCount)));
    CHECK(plan.passes.front().name == "triangle setup");
    // The coverage set-up: 14 texels per triangle, one texel buffer.
    const PlanAttachment* coverage = plan.attachment("coverage setup");
    REQUIRE(coverage != nullptr);
    CHECK(coverage->width ==
          14 * std::max<std::uint32_t>(1, std::uint32_t(flat2D().triangleCount)));
    CHECK(coverage->format == vk::Format::eR32G32B32A32Uint);
    PlanLimits tight;
    tight.maxTexelBufferElements = 14 * std::uint32_t(flat2D().triangleCount) - 1;
    CHECK_THROWS_WITH(makeFramePlan(flat2D(), settingsFor(BackendKind::Mask, "il-4x4-4"), tight),
                      Catch::Contains("maxTexelBufferElements"));
}

TEST_CASE("the plan follows the scene's own features: triangles and zoneplate", "[plan]") {
    for (const std::string name : {"triangles", "zoneplate"}) {
        const scene::Scene scene = scene::loadScene(name, 64, 48);
        const scene::SceneFeatures f = scene.features();
        const FramePlan plan = makeFramePlan(f, settingsFor(BackendKind::Grids, "il-4x4-4"));
        INFO(name);
        // The depth attachment exists exactly when the scene needs depth.
        CHECK(plan.needsDepth == f.needsDepth);
        CHECK((plan.attachment("depth") != nullptr) == f.needsDepth);
        CHECK_FALSE(hasTexturePipeline(plan)); // neither scene has a texture
        // mask tests depth in its coverage keys: the plan says whether, and has no attachment.
        const FramePlan mask = makeFramePlan(f, settingsFor(BackendKind::Mask, "il-4x4-4"));
        CHECK(mask.needsDepth == f.needsDepth);
        CHECK(mask.attachment("depth") == nullptr);
        CHECK_FALSE(hasTexturePipeline(mask));
    }
    // The zone plate is one quad in one plane: no depth.
    CHECK_FALSE(scene::loadScene("zoneplate", 64, 48).features().needsDepth);
}

TEST_CASE("a textured glTF scene has depth and the texture pipeline", "[plan]") {
    const std::filesystem::path file = std::filesystem::path(WEAVE_SHARED_DATA_DIR) /
                                       "gltf/FlightHelmet_bevy512/FlightHelmet.gltf";
    if (!std::filesystem::exists(file)) {
        WEAVE_SKIP("no " << file);
    }
    const scene::SceneFeatures f = scene::loadScene(file.string(), 64, 64).features();
    REQUIRE(f.hasTextures); // the helmet has base colour images
    for (BackendKind b : {BackendKind::Mask, BackendKind::Grids}) {
        const FramePlan plan = makeFramePlan(f, settingsFor(b, "il-4x4-4", 64, 64));
        CHECK(plan.needsDepth); // a 3D mesh under a perspective camera
        // grids tests depth in an attachment, mask in its coverage keys.
        CHECK((plan.attachment("depth") != nullptr) == (b == BackendKind::Grids));
        CHECK(plan.needsTextures);
        CHECK(hasTexturePipeline(plan));
    }
}

TEST_CASE("fence with grids has a layered depth attachment, checker-horizon needs none", "[plan]") {
    const scene::SceneFeatures fence = scene::loadScene("fence", 64, 48).features();
    const FramePlan plan = makeFramePlan(fence, settingsFor(BackendKind::Grids, "il-2x2-4"));
    // Posts and wires in front of a perspective plane: depth needed; one depth layer per grid
    // (16 samples in the 2x2 tile).
    REQUIRE(plan.attachment("depth") != nullptr);
    CHECK(plan.attachment("depth")->layers == 16);
    CHECK(plan.attachment("depth")->format == vk::Format::eD32Sfloat);
    CHECK(plan.hasPass("grids"));
    CHECK(plan.hasPass("resolve"));
    // checker-horizon is one plane: submission order is the depth order, no depth buffer.
    const scene::SceneFeatures horizon = scene::loadScene("checker-horizon", 64, 48).features();
    const FramePlan flat = makeFramePlan(horizon, settingsFor(BackendKind::Grids, "il-2x2-4"));
    CHECK_FALSE(flat.needsDepth);
    CHECK(flat.attachment("depth") == nullptr);
    CHECK(flat.materials.checker);
    // grids drops triangles from the layers whose samples they miss; multipass draws all.
    CHECK(plan.cullSampleMisses);
    CHECK(toJson(plan)["cull_sample_misses"] == true);
    const FramePlan multipass =
        makeFramePlan(fence, settingsFor(BackendKind::Multipass, "il-2x2-4"));
    CHECK_FALSE(multipass.cullSampleMisses);
    CHECK_FALSE(toJson(multipass).contains("cull_sample_misses"));
}

TEST_CASE("mask with an xyt table is a clear error naming the way out", "[plan]") {
    const RenderSettings s = settingsFor(BackendKind::Mask, "il-4x4-4-xyt");
    try {
        (void)makeFramePlan(flat2D(), s);
        FAIL("no error");
    } catch (const RenderError& e) {
        const std::string m = e.what();
        CHECK(m == "backend mask serves xy tables only; table il-4x4-4-xyt has dims xyt: "
                   "use --backend grids");
    }
    // The default backend for that table is grids (DESIGN.md section 2).
    RenderRequest request;
    request.scene = "triangles";
    request.table = render::requestTable("il-4x4-4-xyt");
    CHECK(resolveSettings(request).backend == BackendKind::Grids);
    request.table = render::requestTable("il-4x4-4");
    CHECK(resolveSettings(request).backend == BackendKind::Mask);
}

TEST_CASE("mask coverage buffers beyond the band budget are split into bands", "[plan]") {
    // il-4x4-64 at 2048x4096: 64 slots of 8 bytes per pixel, 4 GiB of coverage slots: bands of
    // whole rows within the 256 MiB budget.
    RenderSettings s = settingsFor(BackendKind::Mask, "il-4x4-64", 2048, 4096);
    const auto checkTiling = [](const FramePlan& plan, int width, int height) {
        REQUIRE(!plan.mask.value().bands.empty());
        std::uint64_t area = 0;
        for (const MaskBand& band : plan.mask.value().bands) {
            CHECK(band.x >= 0);
            CHECK(band.y >= 0);
            CHECK(band.x + band.width <= width);
            CHECK(band.y + band.height <= height);
            CHECK(band.width <= 16384); // within the viewport limit
            CHECK(band.height <= 16384);
            CHECK(std::uint64_t(band.width) * band.height * plan.mask.value().coverageSlots * 8 <=
                  PlanLimits{}.bandMemoryBudget);
            area += std::uint64_t(band.width) * std::uint64_t(band.height);
        }
        CHECK(area == std::uint64_t(width) * std::uint64_t(height)); // with the bounds: a tiling
    };
    FramePlan plan = makeFramePlan(flat2D(), s);
    CHECK(plan.mask.value().coverageSlots == 64);
    CHECK(plan.mask.value().bands.size() >= 16);
    for (const MaskBand& band : plan.mask.value().bands) CHECK(band.width == 2048); // rows only
    checkTiling(plan, 2048, 4096);
    CHECK(plan.passes[1].name == "coverage band 0"); // after the triangle setup
    // Twice as wide: twice the bands, still whole rows.
    s.width = 4096;
    plan = makeFramePlan(flat2D(), s);
    CHECK(plan.mask.value().bands.size() >= 32);
    checkTiling(plan, 4096, 4096);
    const nlohmann::json j = toJson(plan);
    REQUIRE(j["bands"].size() == plan.mask.value().bands.size());
    CHECK(j["bands"][1]["x"] == plan.mask.value().bands[1].x);
    CHECK(j["bands"][1]["width"] == plan.mask.value().bands[1].width);
}

TEST_CASE("a small band memory budget splits the coverage buffer too", "[plan]") {
    const RenderSettings s = settingsFor(BackendKind::Mask, "il-4x4-4", 256, 256);
    PlanLimits limits;
    // 4 slots x 8 bytes per pixel: 8 KiB per row of 256 px; 64 KiB = 8 rows.
    limits.bandMemoryBudget = 64 << 10;
    const FramePlan plan = makeFramePlan(flat2D(), s, limits);
    CHECK(plan.mask.value().bands.size() == 32); // 256 pixel rows / 8
    CHECK(plan.mask.value().bands.front().height == 8);
    CHECK(plan.mask.value().bands.front().width == 256);
    limits.bandMemoryBudget = 16; // not even one pixel's 4 slots (32 bytes)
    CHECK_THROWS_AS(makeFramePlan(flat2D(), s, limits), RenderError);
    // The precision changes nothing: the same table at 2 or 8 bits plans the same bands.
    for (int bits : {2, 8}) {
        sp::InterleavedTable table = sp::loadTable("il-4x4-4");
        table.subPixelBits = bits;
        for (sp::Sample& sample : table.samples)
            for (double& x : sample.pos) x = std::floor(x * 4) / 4; // on the 1/4 lattice
        RenderSettings other = s;
        other.table = table;
        limits.bandMemoryBudget = 64 << 10;
        const FramePlan same = makeFramePlan(flat2D(), other, limits);
        CHECK(same.mask.value().bands.size() == plan.mask.value().bands.size());
        CHECK(same.attachment("coverage")->bytes() == plan.attachment("coverage")->bytes());
    }
}

TEST_CASE("impossible requests are clear errors", "[plan]") {
    RenderSettings msaa = settingsFor(BackendKind::Msaa, "");
    msaa.spp = 8; // the driver's MSAA backend is 4x only
    CHECK_THROWS_WITH(makeFramePlan(flat2D(), msaa), Catch::Contains("spp must be 4"));
    RenderSettings ssaa = settingsFor(BackendKind::Ssaa, "");
    ssaa.spp = 3; // neither n^2 nor 2 n^2
    CHECK_THROWS_WITH(makeFramePlan(flat2D(), ssaa), Catch::Contains("n^2 or 2 n^2"));
    ssaa.spp = 8; // 4 x 2
    CHECK(makeFramePlan(flat2D(), ssaa).attachment("color")->width == 4 * 64);
    PlanLimits few;
    few.maxFramebufferLayers = 8; // il-4x4-4 has 64 layers
    CHECK_THROWS_WITH(makeFramePlan(flat2D(), settingsFor(BackendKind::Grids, "il-4x4-4"), few),
                      Catch::Contains("use --backend multipass"));
    CHECK_NOTHROW(makeFramePlan(flat2D(), settingsFor(BackendKind::Multipass, "il-4x4-4"), few));
    CHECK_THROWS_WITH(makeFramePlan(flat2D(), settingsFor(BackendKind::Mask, "")),
                      Catch::Contains("needs an interleaved table"));
    CHECK_THROWS_WITH(makeFramePlan(flat2D(), settingsFor(BackendKind::Mask, "il-4x4-4", 0, 8)),
                      Catch::Contains("image size"));
}

TEST_CASE("plan JSON has the keys weave plan promises", "[plan]") {
    const FramePlan plan = makeFramePlan(flat2D(), settingsFor(BackendKind::Grids, "il-4x4-4"));
    const nlohmann::json j = toJson(plan);
    for (const char* key : {"passes", "attachments", "dims", "pipelines", "backend", "needs_depth"})
        CHECK(j.contains(key));
    REQUIRE(j["attachments"].is_array());
    for (const auto& a : j["attachments"]) {
        CHECK(a.contains("name"));
        CHECK(a.contains("format"));
    }
    CHECK(j["dims"] == nlohmann::json::array({"x", "y"}));
    CHECK(j["attachments"][0]["format"] == "R32G32B32A32_SFLOAT"); // the sample buffer
    CHECK(j["passes"][0]["kind"] == "graphics");
}

TEST_CASE("a plan carries only its own backend's part", "[plan]") {
    struct Case {
        BackendKind backend;
        std::string table;
        int spp;
    };
    for (const Case& c :
         {Case{BackendKind::Mask, "il-4x4-4", 4}, Case{BackendKind::Grids, "il-4x4-4", 4},
          Case{BackendKind::Multipass, "il-4x4-4", 4}, Case{BackendKind::Ssaa, "", 4},
          Case{BackendKind::Msaa, "", 4}}) {
        RenderSettings s = settingsFor(c.backend, c.table);
        s.spp = c.spp;
        const FramePlan plan = makeFramePlan(flat2D(), s);
        INFO(toString(c.backend));
        CHECK(plan.mask.has_value() == (c.backend == BackendKind::Mask));
        CHECK(plan.ssaa.has_value() == (c.backend == BackendKind::Ssaa));
        CHECK_FALSE(plan.volume.has_value()); // a flat scene: no volume, no area light
        CHECK_FALSE(plan.shadows.has_value());
        const nlohmann::json j = toJson(plan);
        CHECK(j.contains("bands") == plan.mask.has_value());
        CHECK(j.contains("ssaa_scale") == plan.ssaa.has_value());
    }
    RenderSettings ssaa = settingsFor(BackendKind::Ssaa, "");
    ssaa.spp = 8; // 2 n^2: sx = 2 sy
    const FramePlan plan = makeFramePlan(flat2D(), ssaa);
    CHECK(plan.ssaa.value().scaleX == 4);
    CHECK(plan.ssaa.value().scaleY == 2);
    CHECK(plan.pattern == "regular-4x2");
}
