/*
name: filteredEyeDisplacement
description: eyeDisplacement with its rings box-filtered over a footprint: the same carving,
    result = -depth * filteredeye(e.xy, fuzz, gap, thickness, warp, exponent, width / radius) * rim
  where e = eyeCoordinates(p, ...) and width is the footprint in p's units (object units: fwidth of
  the rest position, or given), which eyeCoordinates' division by the radius carries into the
  pattern's units. The rim's fade is left unfiltered: it spans a tenth of the radius, far wider
  than the rings it carries. What the owl's fragment stage darkens its grooves by, so that rings
  finer than a pixel average to their duty cycle instead of beating against the pixel grid.
  At width 0 it is eyeDisplacement bit for bit.
use: float filteredEyeDisplacement(vec3 p, vec3 centre, vec3 axis, vec3 up, float radius, float fuzz,
  float gap, float thickness, float warp, float exponent, float depth, float width)
reference: "Principles of Rendering: Criminowl", Algorithm 2 (the eye) and the carving;
  eyeDisplacement; filteredeye (Apodaca & Gritz 2000, "Advanced RenderMan", ch. 11)
guards: eyeDisplacement's and filteredeye's (width negative: its magnitude; NaN or 0: unfiltered;
  width / radius overflowing: filteredeye's clamp, the rings' mean).
tolerance: abs 2.5e-4, eyeDisplacement's (tol::kEyeDisplacementAbs) on its checked domain: depth
  times filteredeye's error, whose slope is at most eye's.
*/
#ifndef FNC_FILTEREDEYEDISPLACEMENT
#define FNC_FILTEREDEYEDISPLACEMENT

#include "criminowl/geometry/eyeCoordinates.glsl"
#include "criminowl/geometry/eyeDisplacement.glsl"
#include "criminowl/geometry/geometryClamp.glsl"
#include "criminowl/math/safelength.glsl"
#include "criminowl/math/safesmoothstep.glsl"
#include "criminowl/pattern/filteredeye.glsl"

float filteredEyeDisplacement(vec3 p, vec3 centre, vec3 axis, vec3 up, float radius, float fuzz, float gap,
                              float thickness, float warp, float exponent, float depth, float width) {
  vec3 e = eyeCoordinates(p, centre, axis, up, radius);
  float s = max(safelength(e.xy), abs(e.z));
  if (s >= 1.0) return 0.0;
  float rim = 1.0 - safesmoothstep(kEyeRimStart, 1.0, s);
  float w = abs(width) / min(radius, kGeometryMaxCoord);
  float carve = filteredeye(e.xy, fuzz, gap, thickness, warp, exponent, w) * rim;
  return -clamp(depth, -kGeometryMaxCoord, kGeometryMaxCoord) * carve;
}

#endif
