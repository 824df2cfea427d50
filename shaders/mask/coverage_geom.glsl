// Coverage pass, geometry stage (included by coverage.geom and, with WEAVE_MASK_ALPHA_TEST,
// coverage_alpha.geom): sets each triangle up for coverage_body.glsl's exact per-sample
// tests and emits a conservative pixel-rate polygon over it, so that every pixel that may
// own a covered sample gets one fragment, which then tests its mask's samples (DESIGN.md
// section 2). Two kinds of set-up, passed on as flat varyings:
//
//   exact (kModeExact): every corner in front of the eye (w > 0) and within 2^21 px of the
//     screen. The corners are snapped to the device's sub-pixel grid (screen.z = 2^bits, 8
//     on lavapipe), as the native rasteriser does, and kept as integers; the fragment stage
//     evaluates the edge functions in 64-bit integers at the sample's lattice position (an
//     integer on that grid: K <= 2^subPixelPrecisionBits), with Vulkan's top-left rule for
//     samples exactly on an edge. So the coverage is the driver's own, bit for bit, at any
//     table precision. Depth is the snapped triangle's screen-linear z at the sample.
//   homogeneous (kModeHomogeneous): a corner behind the eye or too far out. Coverage by
//     2D homogeneous rasterisation: the edge functions f_i(q) = r_i . (qx, qy, 1) of the
//     clip-space corners (r_i: the adjugate rows, as setup.comp's) have one sign inside the
//     triangle's visible part; depth z/w = sum f_i z_i / det. No clipping, no snapping: floats,
//     which only the rare triangle that crosses the near plane needs. Its polygon is the box of
//     the part in front of the near plane, clamped to the screen.
//
// Faces are culled here (the draw's cull mode: Vulkan's facing from the sign of the snapped
// framebuffer-space area, counter-clockwise front), and exact triangles are reoriented so
// that their edge functions are positive inside.
#include "mask/mask_interop.h"

layout(triangles) in;
layout(triangle_strip, max_vertices = 7) out;

layout(push_constant) uniform MaskCoveragePushBlock { MaskCoveragePush pc; };

layout(location = 0) flat in uint inTriangle[];
#ifdef WEAVE_MASK_ALPHA_TEST
layout(location = 1) in vec2 inUv[];
layout(location = 2) in vec4 inColor[];
#endif

const uint kModeExact = 0u;
const uint kModeHomogeneous = 1u;

#define WEAVE_COVERAGE_VARYING out
#include "mask/coverage_varyings.glsl"

// Farther than this from the screen's origin (in pixels) a corner's fixed-point edge
// products could pass 2^62: such triangles take the homogeneous path.
const float kExactReach = 2097152.0; // 2^21

// The triangle's set-up, in the (possibly reordered) corner order.
struct Setup {
    ivec2 corner[3];
    uint flags;
    vec3 depth;
    vec4 invW;
    vec3 rows[3];
    int order[3]; // input corner of each set-up corner
};

// The polygon to rasterise, in screen pixels, at most 7 corners (a box cut by three edges).
vec2 polygon[8];
int polygonSize;

bool culled(bool front) {
    uint cull = pc.draw.y;
    return (cull & (front ? 1u : 2u)) != 0u;
}

// Sutherland-Hodgman: keeps the part of the polygon where dot(plane.xy, p) + plane.z >= 0.
void clipPolygon(vec3 plane) {
    vec2 kept[8];
    int count = 0;
    for (int i = 0; i < polygonSize; ++i) {
        vec2 a = polygon[i];
        vec2 b = polygon[(i + 1) % polygonSize];
        float da = dot(plane.xy, a) + plane.z;
        float db = dot(plane.xy, b) + plane.z;
        if (da >= 0.0 && count < 8)
            kept[count++] = a;
        if ((da >= 0.0) != (db >= 0.0) && count < 8)
            kept[count++] = mix(a, b, da / (da - db));
    }
    polygonSize = count;
    for (int i = 0; i < count; ++i)
        polygon[i] = kept[i];
}

// The polygon starts as the box [lo, hi] cut to the screen (with a pixel to spare).
void startBox(vec2 lo, vec2 hi) {
    lo = max(lo, vec2(-1.0));
    hi = min(hi, pc.screen.xy + 1.0);
    polygonSize = 0;
    if (any(greaterThan(lo, hi)))
        return;
    polygon[0] = lo;
    polygon[1] = vec2(hi.x, lo.y);
    polygon[2] = hi;
    polygon[3] = vec2(lo.x, hi.y);
    polygonSize = 4;
}

void emitPolygon(Setup s) {
    if (polygonSize < 3)
        return;
    for (int k = 0; k < polygonSize; ++k) {
        // Zig-zag (0, 1, n-1, 2, n-2, ...): one strip covers the convex polygon.
        int i = (k % 2 == 1) ? (k + 1) / 2 : (polygonSize - k / 2) % polygonSize;
        gl_Position = vec4(polygon[i] / pc.screen.xy * 2.0 - 1.0, 0.5, 1.0);
        corner01 = ivec4(s.corner[0], s.corner[1]);
        corner2 = s.corner[2];
        triangle = uvec2(inTriangle[0], s.flags);
        cornerDepth = s.depth;
        invW = s.invW;
        row0 = s.rows[0];
        row1 = s.rows[1];
        row2 = s.rows[2];
#ifdef WEAVE_MASK_ALPHA_TEST
        uv01 = vec4(inUv[s.order[0]], inUv[s.order[1]]);
        uv2 = inUv[s.order[2]];
        color0 = inColor[s.order[0]];
        color1 = inColor[s.order[1]];
        color2 = inColor[s.order[2]];
#endif
        EmitVertex();
    }
    EndPrimitive();
}

// Whether edge d (from a corner to the next, inside on its positive side) takes samples
// exactly on it: Vulkan's top-left rule in framebuffer coordinates (y down): a left edge
// (the inside to its right: d.y < 0) or a top edge (horizontal, the inside below: d.x > 0).
bool topLeft(ivec2 d) { return d.y < 0 || (d.y == 0 && d.x > 0); }

void exactTriangle(vec4 clip[3]) {
    float snap = pc.screen.z;
    ivec2 f[3];
    for (int i = 0; i < 3; ++i) {
        // The window position as the native path computes it, snapped to its fixed point.
        vec2 screen = (clip[i].xy / clip[i].w * 0.5 + 0.5) * pc.screen.xy;
        f[i] = ivec2(round(screen * snap));
    }
    // Twice the signed area in framebuffer units; Vulkan's facing a = -area / 2 > 0 is
    // counter-clockwise, the front.
    i64vec2 e1 = i64vec2(f[1] - f[0]), e2 = i64vec2(f[2] - f[0]);
    int64_t area = e1.x * e2.y - e1.y * e2.x;
    if (area == 0 || culled(area < 0))
        return;
    Setup s;
    s.order = area > 0 ? int[3](0, 1, 2) : int[3](0, 2, 1);
    for (int i = 0; i < 3; ++i) {
        int c = s.order[i];
        s.corner[i] = f[c];
        s.depth[i] = clip[c].z / clip[c].w;
        s.invW[i] = 1.0 / clip[c].w;
        s.rows[i] = vec3(0.0);
    }
    s.invW.w = 0.0;
    uint biases = 0u;
    for (int i = 0; i < 3; ++i)
        if (topLeft(s.corner[(i + 1) % 3] - s.corner[i]))
            biases |= 1u << uint(i);
    s.flags = kModeExact | (biases << 4u);

    // The pixels that may own a covered sample: each pixel square [c - 1/2, c + 1/2]^2 that
    // meets the triangle has its centre c within half the square's extent along each edge's
    // normal, (|dx| + |dy|) / 2 for edge d. Corners relative to the screen's centre in float,
    // with a margin for their rounding there and the native rasteriser's own rounding of the
    // polygon, so that no such centre falls outside.
    vec2 centre = pc.screen.xy * 0.5;
    vec2 v[3];
    float reach = 0.0;
    for (int i = 0; i < 3; ++i) {
        v[i] = vec2(s.corner[i] - ivec2(centre * snap)) / snap;
        reach = max(reach, max(abs(v[i].x), abs(v[i].y)));
    }
    float margin = 0.5 + 1.0 / 128.0 + reach * exp2(-21.0);
    startBox(min(min(v[0], v[1]), v[2]) - margin + centre, max(max(v[0], v[1]), v[2]) + margin + centre);
    for (int i = 0; i < polygonSize; ++i)
        polygon[i] -= centre;
    for (int i = 0; i < 3; ++i) {
        vec2 a = v[i], d = v[(i + 1) % 3] - v[i];
        // d.x (p.y - a.y) - d.y (p.x - a.x) + margin (|d.x| + |d.y|) >= 0
        clipPolygon(vec3(-d.y, d.x, d.y * a.x - d.x * a.y + margin * (abs(d.x) + abs(d.y))));
    }
    for (int i = 0; i < polygonSize; ++i)
        polygon[i] += centre;
    emitPolygon(s);
}

void homogeneousTriangle(vec4 clip[3]) {
    vec3 r0 = cross(clip[1].xyw, clip[2].xyw);
    vec3 r1 = cross(clip[2].xyw, clip[0].xyw);
    vec3 r2 = cross(clip[0].xyw, clip[1].xyw);
    float det = dot(r0, clip[0].xyw);
    // With every w > 0 the snapped area has det's sign (screen y is NDC y, scaled).
    if (det == 0.0 || isnan(det) || culled(det < 0.0))
        return;
    float side = sign(det);
    Setup s;
    s.order = int[3](0, 1, 2);
    s.rows[0] = side * r0;
    s.rows[1] = side * r1;
    s.rows[2] = side * r2;
    for (int i = 0; i < 3; ++i) {
        s.corner[i] = ivec2(0);
        s.depth[i] = clip[i].z;
    }
    s.invW = vec4(0.0, 0.0, 0.0, abs(det));
    s.flags = kModeHomogeneous;

    // The box of the part in front of the near plane (z >= 0): clip the corners there.
    vec4 front[4];
    int count = 0;
    for (int i = 0; i < 3; ++i) {
        vec4 a = clip[i], b = clip[(i + 1) % 3];
        if (a.z >= 0.0)
            front[count++] = a;
        if ((a.z >= 0.0) != (b.z >= 0.0))
            front[count++] = mix(a, b, a.z / (a.z - b.z));
    }
    if (count == 0)
        return;
    vec2 lo = vec2(1e30), hi = vec2(-1e30);
    for (int i = 0; i < count; ++i) {
        if (!(front[i].w > 0.0)) { // a part in front of the near plane but not of the eye
            lo = vec2(-1.0);
            hi = pc.screen.xy + 1.0;
            break;
        }
        vec2 screen = (front[i].xy / front[i].w * 0.5 + 0.5) * pc.screen.xy;
        lo = min(lo, screen);
        hi = max(hi, screen);
    }
    startBox(floor(lo) - 1.0, ceil(hi) + 1.0);
    emitPolygon(s);
}

void main() {
    vec4 clip[3] = vec4[3](gl_in[0].gl_Position, gl_in[1].gl_Position, gl_in[2].gl_Position);
    for (int i = 0; i < 3; ++i)
        if (any(isnan(clip[i])) || any(isinf(clip[i])))
            return; // a corner without a position covers nothing
    bool exact = true;
    for (int i = 0; i < 3; ++i) {
        vec2 screen = (clip[i].xy / clip[i].w * 0.5 + 0.5) * pc.screen.xy;
        exact = exact && clip[i].w > 0.0 && all(lessThan(abs(screen), vec2(kExactReach)));
    }
    if (exact)
        exactTriangle(clip);
    else
        homogeneousTriangle(clip);
}
