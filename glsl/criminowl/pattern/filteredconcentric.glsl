/*
name: filteredconcentric
description: concentric's rings box-filtered over a footprint: the mean of concentric along the
  radius, over r in [|p| - width/2, |p| + width/2] (a window that reaches past the centre folds
  back, as a line through the centre would see it). The radius grows at unit rate in p, so width
  is the footprint in p's units: fwidth of the pattern coordinate (or the larger of
  length(dFdx(p)) and length(dFdy(p))), or given. At width 0 it is concentric; a footprint of many
  rings sees the mean, thickness / (gap + thickness).
use: float filteredconcentric(vec2 p, float fuzz, float gap, float thickness, float width)
reference: "Principles of Rendering: Criminowl", Algorithm 1 (concentric); filteredspte for the
  filtered pulse train
guards: concentric's and filteredspte's (width's magnitude; NaN or tiny: unfiltered).
tolerance: abs 1e-4 over concentric's checked domain: r is off as in concentric, and the filtered
  slope is at most the unfiltered's.
*/
#ifndef FNC_FILTEREDCONCENTRIC
#define FNC_FILTEREDCONCENTRIC

#include "criminowl/math/constants.glsl"
#include "criminowl/math/safelength.glsl"
#include "criminowl/pattern/filteredspte.glsl"

float filteredconcentric(vec2 p, float fuzz, float gap, float thickness, float width) {
  float ringWidth = max(thickness, 0.0);
  float pitch = min(max(gap, 0.0) + ringWidth, kFltMax);
  return filteredspte(-0.5 * ringWidth, 0.5 * ringWidth, fuzz, pitch, safelength(p), width);
}

#endif
