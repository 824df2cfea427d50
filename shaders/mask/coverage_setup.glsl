// The coverage pass's per-triangle set-up (included by setup.comp, once per triangle and
// frame, on every core): everything coverage.vert and coverage.frag need, in the layout of
// mask_interop.h ("The coverage set-up"), so that the coverage draw needs no geometry stage.
// Two kinds of set-up:
//
//   exact (kCoverageExact): every corner in front of the eye (w > 0) and within 2^21 px of
//     the screen. The corners are snapped to the device's sub-pixel grid (screen.z =
//     2^bits, 8 on lavapipe), as the native rasteriser does, and kept as integers; the
//     fragment stage evaluates the edge functions in 64-bit integers at the sample's lattice
//     position (an integer on that grid: K <= 2^subPixelPrecisionBits), with Vulkan's
//     top-left rule for samples exactly on an edge. So the coverage is the driver's own, bit
//     for bit, at any table precision. Depth is the snapped triangle's screen-linear z.
//   homogeneous (kCoverageHomogeneous): a corner behind the eye or too far out. Coverage by
//     2D homogeneous rasterisation: the edge functions f_i(q) = r_i . (qx, qy, 1) of the
//     clip-space corners (r_i: the adjugate rows) have one sign inside the triangle's
//     visible part; depth z/w = sum f_i z_i / det. No clipping, no snapping: floats, which
//     only the rare triangle that crosses the near plane needs. Its polygon is the box of
//     the part in front of the near plane, clamped to the screen.
//
// The facing (Vulkan's, from the sign of the snapped framebuffer-space area,
// counter-clockwise front) is recorded, and the coverage pass's vertex stage culls by the
// draw's mode; exact triangles are reoriented so that their edge functions are positive
// inside.
#ifndef WEAVE_SHADERS_MASK_COVERAGE_SETUP_GLSL
#define WEAVE_SHADERS_MASK_COVERAGE_SETUP_GLSL

#include "mask/mask_interop.h"

// A storage texel buffer: a storage buffer's descriptor would bound it by
// maxStorageBufferRange (128 MiB on lavapipe, 600,000 triangles).
layout(set = 0, binding = kMaskCoverageSetupBinding, rgba32ui) uniform writeonly uimageBuffer
    coverageSetup;

// Farther than this from the screen's origin (in pixels) a corner's fixed-point edge
// products could pass 2^62: such triangles take the homogeneous path.
const float kExactReach = 2097152.0; // 2^21

// A triangle's corners as setup.comp has them: clip position, uv and colour.
struct CoverageCorners {
    vec4 clip[3];
    vec2 uv[3];
    vec4 color[3];
};

// The polygon to rasterise, in screen pixels, at most 7 corners (a box cut by three edges).
vec2 polygon[8];
int polygonSize;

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
    polygonSize = min(count, int(kMaskCoveragePolygonCorners));
    for (int i = 0; i < polygonSize; ++i)
        polygon[i] = kept[i];
}

// The polygon starts as the box [lo, hi] cut to `screen` (with a pixel to spare).
void startBox(vec2 lo, vec2 hi, vec2 screen) {
    lo = max(lo, vec2(-1.0));
    hi = min(hi, screen + 1.0);
    polygonSize = 0;
    if (any(greaterThan(lo, hi)))
        return;
    polygon[0] = lo;
    polygon[1] = vec2(hi.x, lo.y);
    polygon[2] = hi;
    polygon[3] = vec2(lo.x, hi.y);
    polygonSize = 4;
}

// Whether edge d (from a corner to the next, inside on its positive side) takes samples
// exactly on it: Vulkan's top-left rule in framebuffer coordinates (y down): a left edge
// (the inside to its right: d.y < 0) or a top edge (horizontal, the inside below: d.x > 0).
bool topLeft(ivec2 d) { return d.y < 0 || (d.y == 0 && d.x > 0); }

// The set-up's texels of triangle t, the corner attributes in `order`.
void storeCoverageSetup(uint t, uvec4 t0, uvec4 t1, uvec4 t2, vec3 depth, vec3 invW,
                        CoverageCorners c, ivec3 order) {
    uint base = t * kMaskCoverageSetupTexels;
    imageStore(coverageSetup, int(base), t0);
    imageStore(coverageSetup, int(base + 1u), t1);
    imageStore(coverageSetup, int(base + 2u), t2);
    imageStore(coverageSetup, int(base + 3u), uvec4(floatBitsToUint(depth), 0u));
    imageStore(coverageSetup, int(base + 4u), uvec4(floatBitsToUint(invW), 0u));
    imageStore(coverageSetup, int(base + 5u), floatBitsToUint(vec4(c.uv[order.x], c.uv[order.y])));
    imageStore(coverageSetup, int(base + 6u), floatBitsToUint(vec4(c.uv[order.z], 0.0, 0.0)));
    for (int i = 0; i < 3; ++i)
        imageStore(coverageSetup, int(base + 7u + uint(i)), floatBitsToUint(c.color[order[i]]));
    for (int i = 0; i < 4; ++i) {
        vec2 a = polygon[min(2 * i, max(polygonSize - 1, 0))];
        vec2 b = polygon[min(2 * i + 1, max(polygonSize - 1, 0))];
        imageStore(coverageSetup, int(base + kMaskCoveragePolygonTexel + uint(i)), floatBitsToUint(vec4(a, b)));
    }
}

// A triangle that covers nothing: no polygon.
void storeNothing(uint t) {
    polygonSize = 0;
    CoverageCorners none;
    for (int i = 0; i < 3; ++i) {
        none.uv[i] = vec2(0.0);
        none.color[i] = vec4(0.0);
    }
    storeCoverageSetup(t, uvec4(0u), uvec4(0u), uvec4(0u), vec3(0.0), vec3(0.0), none, ivec3(0, 1, 2));
}

void exactSetup(uint t, CoverageCorners c, vec3 screen) {
    float snap = screen.z;
    ivec2 f[3];
    for (int i = 0; i < 3; ++i) {
        // The window position as the native path computes it, snapped to its fixed point.
        vec2 window = (c.clip[i].xy / c.clip[i].w * 0.5 + 0.5) * screen.xy;
        f[i] = ivec2(round(window * snap));
    }
    // Twice the signed area in framebuffer units; Vulkan's facing a = -area / 2 > 0 is
    // counter-clockwise, the front.
    i64vec2 e1 = i64vec2(f[1] - f[0]), e2 = i64vec2(f[2] - f[0]);
    int64_t area = e1.x * e2.y - e1.y * e2.x;
    if (area == 0) {
        storeNothing(t);
        return;
    }
    ivec3 order = area > 0 ? ivec3(0, 1, 2) : ivec3(0, 2, 1);
    ivec2 corner[3];
    vec3 depth, invW;
    for (int i = 0; i < 3; ++i) {
        int k = order[i];
        corner[i] = f[k];
        depth[i] = c.clip[k].z / c.clip[k].w;
        invW[i] = 1.0 / c.clip[k].w;
    }
    uint biases = 0u;
    for (int i = 0; i < 3; ++i)
        if (topLeft(corner[(i + 1) % 3] - corner[i]))
            biases |= 1u << uint(i);
    uint flags = kCoverageExact | (biases << 4u) | kCoverageDrawn |
                 (area < 0 ? kCoverageFront : 0u);

    // The pixels that may own a covered sample: each pixel square [c - 1/2, c + 1/2]^2 that
    // meets the triangle has its centre c within half the square's extent along each edge's
    // normal, (|dx| + |dy|) / 2 for edge d. Corners relative to the screen's centre in float,
    // with a margin for their rounding there and the native rasteriser's own rounding of the
    // polygon, so that no such centre falls outside.
    vec2 centre = screen.xy * 0.5;
    vec2 v[3];
    float reach = 0.0;
    for (int i = 0; i < 3; ++i) {
        v[i] = vec2(corner[i] - ivec2(centre * snap)) / snap;
        reach = max(reach, max(abs(v[i].x), abs(v[i].y)));
    }
    float margin = 0.5 + 1.0 / 128.0 + reach * exp2(-21.0);
    vec2 lo = min(min(v[0], v[1]), v[2]) - margin, hi = max(max(v[0], v[1]), v[2]) + margin;
    startBox(lo + centre, hi + centre, screen.xy);
    // A triangle whose box is a few pixels gets the box: cutting its corners saves fewer
    // fragments than the cut polygon's extra triangles cost.
    if (polygonSize > 0 && (hi.x - lo.x) * (hi.y - lo.y) > 8.0) {
        for (int i = 0; i < polygonSize; ++i)
            polygon[i] -= centre;
        for (int i = 0; i < 3; ++i) {
            vec2 a = v[i], d = v[(i + 1) % 3] - v[i];
            // d.x (p.y - a.y) - d.y (p.x - a.x) + margin (|d.x| + |d.y|) >= 0
            clipPolygon(vec3(-d.y, d.x, d.y * a.x - d.x * a.y + margin * (abs(d.x) + abs(d.y))));
        }
        for (int i = 0; i < polygonSize; ++i)
            polygon[i] += centre;
    }
    storeCoverageSetup(t, uvec4(ivec4(corner[0], corner[1])), uvec4(ivec4(corner[2], 0, 0)),
                       uvec4(flags, 0u, 0u, uint(polygonSize)), depth, invW, c, order);
}

void homogeneousSetup(uint t, CoverageCorners c, vec3 screen) {
    vec3 r0 = cross(c.clip[1].xyw, c.clip[2].xyw);
    vec3 r1 = cross(c.clip[2].xyw, c.clip[0].xyw);
    vec3 r2 = cross(c.clip[0].xyw, c.clip[1].xyw);
    float det = dot(r0, c.clip[0].xyw);
    // With every w > 0 the snapped area has det's sign (screen y is NDC y, scaled).
    if (det == 0.0 || isnan(det) || isinf(det)) {
        storeNothing(t);
        return;
    }
    float side = sign(det);
    r0 *= side;
    r1 *= side;
    r2 *= side;
    uint flags = kCoverageHomogeneous | kCoverageDrawn | (det < 0.0 ? kCoverageFront : 0u);

    // The box of the part in front of the near plane (z >= 0): clip the corners there.
    vec4 front[4];
    int count = 0;
    for (int i = 0; i < 3; ++i) {
        vec4 a = c.clip[i], b = c.clip[(i + 1) % 3];
        if (a.z >= 0.0)
            front[count++] = a;
        if ((a.z >= 0.0) != (b.z >= 0.0))
            front[count++] = mix(a, b, a.z / (a.z - b.z));
    }
    polygonSize = 0;
    if (count > 0) {
        vec2 lo = vec2(1e30), hi = vec2(-1e30);
        for (int i = 0; i < count; ++i) {
            if (!(front[i].w > 0.0)) { // a part in front of the near plane but not of the eye
                lo = vec2(-1.0);
                hi = screen.xy + 1.0;
                break;
            }
            vec2 window = (front[i].xy / front[i].w * 0.5 + 0.5) * screen.xy;
            lo = min(lo, window);
            hi = max(hi, window);
        }
        startBox(floor(lo) - 1.0, ceil(hi) + 1.0, screen.xy);
    }
    vec3 depth = vec3(c.clip[0].z, c.clip[1].z, c.clip[2].z);
    storeCoverageSetup(t, floatBitsToUint(vec4(r0, r1.x)), floatBitsToUint(vec4(r1.yz, r2.xy)),
                       uvec4(flags, floatBitsToUint(r2.z), floatBitsToUint(abs(det)),
                             uint(polygonSize)),
                       depth, vec3(0.0), c, ivec3(0, 1, 2));
}

// The coverage set-up of triangle t on a W x H screen with the vertex grid's snap
// (screen = (W, H, snap)).
void coverageSetupOf(uint t, CoverageCorners c, vec3 screen) {
    for (int i = 0; i < 3; ++i)
        if (any(isnan(c.clip[i])) || any(isinf(c.clip[i]))) {
            storeNothing(t); // a corner without a position covers nothing
            return;
        }
    bool exact = true;
    for (int i = 0; i < 3; ++i) {
        vec2 window = (c.clip[i].xy / c.clip[i].w * 0.5 + 0.5) * screen.xy;
        exact = exact && c.clip[i].w > 0.0 && all(lessThan(abs(window), vec2(kExactReach)));
    }
    if (exact)
        exactSetup(t, c, screen);
    else
        homogeneousSetup(t, c, screen);
}

#endif // WEAVE_SHADERS_MASK_COVERAGE_SETUP_GLSL
