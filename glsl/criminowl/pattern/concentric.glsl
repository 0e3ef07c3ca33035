/*
name: concentric
description: concentric rings around the origin: rings of width `thickness` separated by `gap`,
  centred on the radii r = k * g, k = 0, 1, 2, ... with the pitch g = gap + thickness (k = 0 is a
  disc of diameter thickness: the pupil). Each ring has soft edges of width `fuzz`, centred on its
  edges. The paper's noise on the position and on the result is the caller's: perturb p before
  the call and add to the result after it.
  The paper's two statements are reconciled so: Algorithm 1 as printed wraps r by g * sum (sum =
  (x + y) / r), which is Algorithm 2 (eye) at warp 1 and exponent 1 and is not concentric; the text
  says warp 0 gives concentric circles. Here concentric is truly concentric (uniform period g),
  and eye at warp 0 and exponent 1 equals it (exactly in C++; on a GPU up to pow(r, 1)'s ULPs).
use: float concentric(vec2 p, float fuzz, float gap, float thickness)
reference: "Principles of Rendering: Criminowl", Algorithm 1 (concentric rings from a smooth pulse
  train over r = |p|); pulse train: spte
guards:
  - gap < 0 and thickness < 0 are taken as 0; gap = thickness = 0 leaves one ring at r = 0 of
    width 0 (spte with period 0).
  - g = gap + thickness overflowing: clamped to kFltMax.
  - |p| huge: safelength clamps the components (r <= 2^60.5); p = 0 or tiny: r = 0, the centre.
  - fuzz 0 or negative: hard edges, as in spte.
tolerance: abs 1e-4 over the checked domain (|p| <= 4 per component, fuzz >= 0.05): r is off by
  2.5 ULP of r <= 5.7 (1.2e-6) and the wrap by 0.5 ULP more, the ramp slope is at most
  1.5 / fuzz = 30, so 4.3e-5, plus spte's own.
envelope: concentric is tighter than the GLSL 4.60 envelope at its widest (near |p| = 4, a fuzz of
  0.05): r's error above counts round to nearest, and GLSL's undefined rounding direction and sqrt
  as 1 / inversesqrt add to it; so it is a claim about llvmpipe and lavapipe, not about GLSL;
  `--tolerance derived` holds any conforming GPU (docs/derived.md, datasheet.csv's
  envelope_over_hand).
*/
#ifndef FNC_CONCENTRIC
#define FNC_CONCENTRIC

#include "criminowl/math/constants.glsl"
#include "criminowl/math/safelength.glsl"
#include "criminowl/pattern/spte.glsl"

float concentric(vec2 p, float fuzz, float gap, float thickness) {
  float width = max(thickness, 0.0);
  float pitch = min(max(gap, 0.0) + width, kFltMax);
  return spte(-0.5 * width, 0.5 * width, fuzz, pitch, safelength(p));
}

#endif
