// weave-demo's command line: parsed into DemoOptions and validated before any window or
// device exists, so that a bad flag is one line and exit status 2.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "weave/render/renderer.hpp"
#include "weave/scene/scene.hpp"
#include "window_events.hpp"

namespace weave::demo {

// A user error in the flags: printed as "weave-demo: <message> (see --help)".
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// One pane's starting scheme: "TABLE" (mask for xy tables, grids otherwise), "TABLE@BACKEND"
// or "@ssaa" / "@msaa" (backends with their own pattern).
struct PaneSpec {
    std::string table;
    std::string backend; // "" = the default for the table
};

struct DemoOptions {
    std::string scene = "fence";
    std::vector<PaneSpec> panes;   // 2 to 4
    bool panesFromDefault = false; // no --panes: defaultPanesFor(the scene) replaces them
    std::string filter = "box";
    int width = 512; // the window's framebuffer at start; panes render at its size
    int height = 512;
    render::ShadingRate shading = render::ShadingRate::PerSample;
    render::ShadingCost shadingCost = render::ShadingCost::Cheap;
    std::string device;
    bool validate = false;
    bool animate = false;        // start with the camera orbiting (perspective scenes)
    int frames = 0;              // > 0: render this many frames, then exit
    std::string screenshot;      // with frames: the window as PNG after the last frame
    std::string paneExr;         // with frames: each pane as PANE_EXR_<i>.exr after the last frame
    std::string outputDir = "."; // where the `p` and `e` keys write
    bool stats = false;          // print a JSON summary of frame times on stdout at exit
    // Keys pressed one per frame from the first (upper case = with shift), as if typed: for
    // scripted runs and tests of the bindings. Letters, digits and space.
    std::string keys;
    // With frames: window changes at the start of given frames (--events; window_events.hpp).
    std::vector<WindowEvent> events;
};

inline constexpr int kMaxPanes = 4;
inline constexpr int kMaxWindowSide = 8192;

// "640x360" -> 640, 360: two whole numbers around an 'x', nothing else; false otherwise.
bool parseWxH(const std::string& text, int& width, int& height);

// The default panes: accum-1x1-4 | il-4x4-4, and the random pattern when the engine has one.
std::vector<PaneSpec> defaultPanes();
// The default panes for a scene: a moving scene needs tables with a time dimension
// (accum-1x1-16-xyt | il-2x2-16-xyt, the paper's Figure 4), a volume tables with slice
// offsets (accum-1x1-1-xys | il-4x4-1-xys, Figure 3); otherwise defaultPanes().
std::vector<PaneSpec> defaultPanesFor(const scene::SceneFeatures& features);

// "il-4x4-4", "il-4x4-4@grids", "t.json", "@msaa"; throws UsageError naming --panes for a
// bad backend or a table that requestTable refuses.
PaneSpec parsePaneSpec(const std::string& text);

// The request pane `spec` starts from, with the shared options applied; its table through
// render::requestTable (a shipped name, a file, random).
render::RenderRequest paneRequest(const DemoOptions& options, const PaneSpec& spec);

// Parses argv. Returns false when --help was printed (exit 0). Throws UsageError for bad
// flags or values.
bool parseDemoOptions(int argc, char** argv, DemoOptions& options);

} // namespace weave::demo
