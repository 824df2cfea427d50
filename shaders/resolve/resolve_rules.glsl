// The resolve rules of resolve::resolveWithGatherTable (engine/resolve/include/weave/resolve/
// cpu_resolve.hpp) in fp32, shared by resolve/gather_main.glsl, resolve/gather_random.comp and the
// mask shade pass where it resolves (mask/shade_body.glsl), so the three cannot drift apart.
// A pixel's samples are added in its list's order; the result is exactly the CPU's order of
// operations.
#include "resolve/resolve_interop.h"

struct ResolveSum {
    float signedSum;
    float positiveSum;
    vec4 signedColour;
    vec4 positiveColour;
};

ResolveSum resolveStart() {
    return ResolveSum(0.0, 0.0, vec4(0.0), vec4(0.0));
}

// Rule 2: any NaN or +-Inf channel (exponent all ones), tested on the bits so that no
// fast-math assumption can remove it. Such samples are dropped (and counted by the caller).
bool resolveNonFinite(vec4 c) {
    uvec4 exponent = floatBitsToUint(c) & 0x7f800000u;
    return any(equal(exponent, uvec4(0x7f800000u)));
}

// A finite sample `c` with filter weight `w`: rule 3 (clamp to 1e36), rule 4 (HDR-robust
// weight 1 / (1 + max(0, Rec. 709 luma))), then the signed and the positive-only sums.
void resolveAdd(inout ResolveSum r, vec4 c, float w, bool hdrRobust) {
    c = clamp(c, vec4(-kResolveMaxMagnitude), vec4(kResolveMaxMagnitude));
    if (hdrRobust)
        w *= 1.0 / (1.0 + max(0.0, 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b));
    r.signedSum += w;
    r.signedColour += w * c;
    if (w > 0.0) {
        r.positiveSum += w;
        r.positiveColour += w * c;
    }
}

// resolveAdd for a list whose weights are all positive (GatherTable::ownPixelOnly), where the
// positive sums are the signed ones: only those are kept, and resolveOwnPixelDone copies them.
// A non-finite sample (`dropped`: the caller counts it) adds weight 0 to colour 0, which
// leaves every sum's bits as they are (a sum that starts at +0 never becomes -0), so the
// result is resolveAdd's bit for bit without a branch around the sample.
void resolveAddPositive(inout ResolveSum r, vec4 c, float w, bool dropped, bool hdrRobust) {
    c = dropped ? vec4(0.0) : clamp(c, vec4(-kResolveMaxMagnitude), vec4(kResolveMaxMagnitude));
    w = dropped ? 0.0 : w;
    if (hdrRobust)
        w *= 1.0 / (1.0 + max(0.0, 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b));
    r.signedSum += w;
    r.signedColour += w * c;
}

void resolveOwnPixelDone(inout ResolveSum r) {
    r.positiveSum = r.signedSum;
    r.positiveColour = r.signedColour;
}

// Rule 5: no positive weight on screen leaves the pixel empty (0, counted by the caller).
bool resolveEmpty(ResolveSum r) {
    return !(r.positiveSum > 0.0);
}

// Rules 5 and 6 for a pixel that is not empty: the signed mean unless its weight sum fell
// below a quarter of the positive one (or the whole list is positive-only), else the mean of
// the positive-weight samples; never below 0.
vec4 resolveResult(ResolveSum r, bool listPositiveOnly) {
    bool keepSigned =
        !listPositiveOnly && r.signedSum >= kResolveMinSignedFraction * r.positiveSum;
    return max(keepSigned ? r.signedColour / r.signedSum : r.positiveColour / r.positiveSum,
               vec4(0.0));
}
