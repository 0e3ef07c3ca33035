/*
name: vignette
description: a user's own GLSL function, checked against its C++ mirror (include/user/vignette.hpp):
  1 inside radius - softness, 0 beyond radius, smooth between, around the centre of the unit square.
use: float vignette(vec2 uv, float radius, float softness)
guards: none; its domain keeps softness > 0, where GLSL's smoothstep is defined.
tolerance: derived (Tolerance::derived()): the GLSL precision envelope of these operations, which
  the mirror on criminowl::bound::Affine computes for each sample. By hand it would be about 1e-5:
  length has 2.5 ULP of r <= 0.71, times smoothstep's slope 1.5/softness <= 30.
*/
#ifndef FNC_VIGNETTE
#define FNC_VIGNETTE

float vignette(vec2 uv, float radius, float softness) {
  return 1.0 - smoothstep(radius - softness, radius, length(uv - 0.5));
}

#endif
