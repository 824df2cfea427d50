#include "weave/render/table_request.hpp"

#include <utility>

#include "weave/render/table_spec.hpp"
#include "weave/samplepatterns/table_io.hpp"

namespace weave::render {

TableRequest TableRequest::random() {
    TableRequest request;
    request.kind = Kind::Random;
    request.source = "random";
    return request;
}

TableRequest TableRequest::of(sp::InterleavedTable table, std::string source) {
    TableRequest request;
    request.kind = Kind::Table;
    request.source = source.empty() ? table.name : std::move(source);
    request.table = std::move(table);
    return request;
}

void checkRenderable(const sp::InterleavedTable& table, const std::string& where) {
    if (table.subPixelBits < kMinRenderSubPixelBits || table.subPixelBits > kMaxRenderSubPixelBits)
        throw sp::TableError(where + ": subPixelBits " + std::to_string(table.subPixelBits) +
                             " is out of range for rendering (" +
                             std::to_string(kMinRenderSubPixelBits) + " to " +
                             std::to_string(kMaxRenderSubPixelBits) +
                             "; Vulkan drivers use 4): regenerate it with `weave pattern "
                             "generate --subpixel-bits 4`");
}

TableRequest requestTable(const std::string& nameOrPath) {
    if (nameOrPath.empty()) return {};
    if (nameOrPath == "random") return TableRequest::random();
    sp::InterleavedTable table =
        looksLikeTableSpec(nameOrPath) ? generateFromSpec(nameOrPath) : sp::loadTable(nameOrPath);
    checkRenderable(table, nameOrPath);
    return TableRequest::of(std::move(table), nameOrPath);
}

} // namespace weave::render
