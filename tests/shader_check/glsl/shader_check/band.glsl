/*
name: band
description: a soft band around center: 0 outside [center - width, center + width], 1 at center,
  a Hermite ramp on each side. The in-tree user function of criminowl_add_shader_check's test: a
  user's GLSL that includes criminowl's library.
use: float band(float x, float center, float width)
reference: none (a test function); criminowl/math/safesmoothstep.glsl for the ramps
guards: none of its own; widths <= 0 are outside its domain (the ramps become steps).
tolerance: abs 1e-5 for x in [0,1], center in [0.25,0.75], width in [0.05,0.25] (reason in
  tests/shader_check/band_checks.cpp, with the bound).
*/
#ifndef FNC_BAND
#define FNC_BAND

#include "criminowl/math/safesmoothstep.glsl"

float band(float x, float center, float width) {
  return safesmoothstep(center - width, center, x) - safesmoothstep(center, center + width, x);
}

#endif
