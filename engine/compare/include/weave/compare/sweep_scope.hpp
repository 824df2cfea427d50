// What one runSweep call does of its sweep, so that a sweep can be cut into jobs that other
// machines run (jobs.hpp) and put together again by the same code that runs it in one process.
//
// The units of one scene's sweep, numbered in sweep order:
//   references  one per filter (volumes: per filter and xys table), 0 .. R-1;
//   renders     one per configuration that renders (a scheme, table, ssaa or msaa through one
//               backend at one spp, filter, planes and framebuffer; all of random's seeds),
//               0 .. N-1. A configuration skipped before rendering (random on a volume, lens
//               or lit scene) is no unit: every run reports it the same way.
// A reference's result is its cache file (reference.hpp), a render's its result file
// (render_cache.hpp); both are written atomically and read only when their key and checksum
// hold.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace weave::compare {

struct SweepUnit {
    enum class Kind { Reference, Render };
    Kind kind = Kind::Render;
    int index = 0;    // within its kind, in sweep order
    std::string what; // "reference box on fence", "interleaved/mask 4 spp box on fence"
    // A render: the reference it is scored against (its index).
    int reference = 0;
    // Collect: why it has no valid result (the file missing or refused, its reference missing).
    std::string why;
};

struct SweepScope {
    enum class Part {
        Everything,   // the in-process sweep: render what has no valid result, load the rest
        List,         // nothing loaded or rendered: `units` gets every unit
        OneReference, // only reference `index` (loaded from the cache when valid)
        OneRender,    // only render `index`; its references must be in the cache
        Collect,      // nothing rendered: every unit loaded; `units` gets each one without a
                      // valid result (a render whose reference is missing counts as missing)
    };
    Part part = Part::Everything;
    int index = 0;
    std::vector<SweepUnit> units;
    // OneReference, OneRender: whether the unit's result was present and valid already.
    bool wasPresent = false;
    // OneReference, OneRender: whether `index` named a unit of the sweep at all, and the
    // unit's result file (the reference's cache file, the render's renders/<key>.json).
    bool found = false;
    std::filesystem::path result;
};

} // namespace weave::compare
