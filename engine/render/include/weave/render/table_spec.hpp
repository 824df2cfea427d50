// Generator specs: a table named by how to make it, `METHOD:TILE:SPP[:OPT=VALUE...]`, for
// example `bluenoise:4x4:4:bits=4:seed=1`, so that a study can sweep generators, tile sizes
// and precisions without writing files first. render::requestTable (table_request.hpp) takes
// a spec wherever it takes a table name or file; this is the parser and generator behind it.
//
//   METHOD   bluenoise, jitter, halton, random, regular (sp::parseMethod)
//   TILE     WxH in pixels (1 to sp::InterleavedTable::kMaxTileSize)
//   SPP      samples per pixel, >= 1
//   options  bits=B        sub-pixel bits, 2 to 8 (default 4, the hardware's 1/16 px)
//            seed=N        generator seed, an unsigned integer (default 1)
//            stratified=0|1  exactly SPP samples in every pixel (default 1, as the shipped
//                          tables; jitter and regular are always stratified)
//            dims=LIST     xy plus t, lens, light, slice joined by '+' (default xy)
// The table's name says all of it: `bluenoise-4x4-4-b4-s1` (plus `-u` when not stratified,
// `-<dims>` with extra dims), so rows, images and result keys name the spec.
#pragma once

#include <string>

#include "weave/samplepatterns/table.hpp"

namespace weave::render {

// True when `text` has the shape of a spec (a ':' and neither a '/' nor a ".json" end), so
// that requestTable treats it as one; a path with a ':' in it still needs a '/' ("./a:b").
bool looksLikeTableSpec(const std::string& text);

// Parses and generates; throws sp::TableError with one line naming the spec and the culprit:
// an unknown method (listing them), a malformed tile or spp, an unknown option (listing
// them), an option without '=' or given twice, a value out of range.
sp::InterleavedTable generateFromSpec(const std::string& spec);

} // namespace weave::render
