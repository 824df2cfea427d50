// The on-disk pipeline cache (pipeline_cache.hpp): saved when a context ends, loaded by the
// next one for the same device, driver and shaders, and a damaged or foreign file is never
// used (the cache then starts empty). Every context runs under validation, zero messages.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "test/fill.h"
#include "vk_test_context.hpp"
#include "weave/vk/pipelines.hpp"

using namespace weave::vulkan;
namespace gpu = weave::gpu;

namespace {

// Makes a context on `dir`, builds one compute pipeline through the cache, and returns the
// status the cache had when the context was made.
std::string buildOnce(const std::filesystem::path& dir) {
    ContextOptions options = testing::validatedOptions();
    options.pipelineCacheDir = dir;
    std::shared_ptr<const ValidationLog> log;
    std::string status;
    {
        Context ctx(options);
        log = ctx.sharedValidationLog();
        status = ctx.pipelineCacheFile().status();
        CHECK(*ctx.pipelineCache()); // a real cache, whatever the file said
        const ComputePipeline fill = makeComputePipeline(
            ctx,
            {.shader = "test/fill.comp",
             .bindings = {{gpu::kFillBufferBinding, vk::DescriptorType::eStorageBuffer},
                          {gpu::kFillImageBinding, vk::DescriptorType::eStorageImage}},
             .pushConstantSize = sizeof(gpu::FillPushConstants)},
            "fill");
        CHECK(*fill.pipeline);
    }
    INFO(log->summary());
    CHECK(log->count() == 0);
    return status;
}

std::filesystem::path onlyFile(const std::filesystem::path& dir) {
    std::filesystem::path found;
    int count = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        found = e.path();
        ++count;
    }
    REQUIRE(count == 1); // no temporary left behind
    return found;
}

} // namespace

TEST_CASE("the pipeline cache is saved when a context ends and loaded by the next one") {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                      ("weave-pipeline-cache-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    CHECK(buildOnce(dir) == "missing");
    const std::filesystem::path file = onlyFile(dir);
    CHECK(file.filename().string().rfind("pipelines-", 0) == 0);
    CHECK(std::filesystem::file_size(file) > 40); // our header and the driver's own
    CHECK(buildOnce(dir) == "loaded");

    // Damaged (a byte flipped past the header, then cut short): not used, rebuilt, and good
    // again for the next context.
    {
        std::fstream f(file, std::ios::binary | std::ios::in | std::ios::out);
        f.seekp(41);
        f.put('\x5a');
    }
    CHECK(buildOnce(dir).rfind("invalid", 0) == 0);
    CHECK(buildOnce(dir) == "loaded");
    std::filesystem::resize_file(file, 20);
    CHECK(buildOnce(dir) == "invalid: shorter than its header");
    {
        std::ofstream(file, std::ios::binary)
            << "not a cache at all, but long enough to have a header";
    }
    CHECK(buildOnce(dir) == "invalid: not a weave pipeline cache");
    CHECK(buildOnce(dir) == "loaded");
    std::filesystem::remove_all(dir);
}

TEST_CASE("without a folder the context has no cache file and saves nothing") {
    ContextOptions options = testing::validatedOptions();
    options.pipelineCacheDir.clear();
    Context ctx(options);
    CHECK(ctx.pipelineCacheFile().status() == "off");
    CHECK(ctx.pipelineCacheFile().file().empty());
}
