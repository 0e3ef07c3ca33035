/*
name: safenormalize
description: the unit vector along v, for every finite v: vec3(0) when v has no direction (zero,
  or all components below kFltMin), so callers test one value instead of dividing by a length.
  Tiny vectors keep their direction (v / m is scaled up before the squares are taken). A caller
  that needs a fallback direction instead of 0 chooses it explicitly (the IBL functions take +Z).
use: vec3 safenormalize(vec3 v)
reference: GLSL 4.50 section 8.5, normalize(x) = x / length(x) (undefined for x = 0); the
  scaling by the largest |component| first is the usual guard against overflow and underflow of
  dot(v, v) (as in LAPACK's dnrm2):
    m = max(|v.x|, |v.y|, |v.z|),  safenormalize = clamp(normalize(v / m), -1, 1)
guards:
  - v = 0 or only denormal components (normalize(0) is undefined; a GPU may flush denormals to
    0): m < kFltMin returns vec3(0).
  - |v| beyond 1.8e19 (dot(v, v) overflows) or below 1e-19 (it underflows): v / m has its largest
    component +-1 and a squared length in [1, 3], so normalize is safe for every finite v, and
    the direction is kept at every magnitude (no clamp of large components).
  - inversesqrt's 2 ULP can put a component an ULP beyond +-1: clamped to [-1, 1].
tolerance: 16 ULP per component: v / m 5u (GLSL's 2.5 ULP division, u = 2^-24), dot of those
  components about 12u, of which the inverse square root takes half and adds its own 2 ULP (4u),
  the product 0.5u: 15.5u; an ULP is at least u of the value. For components of at most 1 that is
  at most 1e-6 absolute. Components far below the largest can differ more on a GPU that flushes
  denormals (only for |v| spread over 2^126).
envelope: safenormalize is tighter than the GLSL 4.60 envelope: the sum above counts u, round to
  nearest's half ULP, per rounding, where GLSL leaves the rounding direction undefined (up to 1 ULP
  each), and its inversesqrt feeds a 2.5 ULP division whose error the envelope follows through every
  component; so it is a claim about llvmpipe and lavapipe, not about GLSL; `--tolerance derived`
  holds any conforming GPU (docs/derived.md, datasheet.csv's envelope_over_hand).
*/
#ifndef FNC_SAFENORMALIZE
#define FNC_SAFENORMALIZE

#include "criminowl/math/constants.glsl"

vec3 safenormalize(vec3 v) {
  float m = max(max(abs(v.x), abs(v.y)), abs(v.z));
  if (!(m >= kFltMin)) return vec3(0.0);
  return clamp(normalize(v / m), -1.0, 1.0);
}

#endif
