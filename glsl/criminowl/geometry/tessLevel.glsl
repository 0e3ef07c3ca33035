/*
name: tessLevel
description: the tessellation level of an edge from its eye mask:
    result = mix(1, L, clamp(mask, 0, 1)),   L = clamp(maxLevel, 1, kTessMaxLevel)
  exactly 1 where the mask is 0 (1 (1 - 0) + L 0), so a patch away from the eyes is drawn as the one
  triangle it is, and exactly L where it is 1. Written as mix, not as 1 + (L - 1) m: Mesa's
  compiler rewrites that sum into mix's x (1 - a) + y a, whose rounding differs (by up to 2 ULP
  of the level), and GLSL's precision rules bind the equation written, so the derived envelope
  (criminowl check --tolerance derived) holds only for the form the compiler keeps. The control stage gives each outer level the tessLevel of
  its edge's eyeEdgeMask and the inner level the largest of the three.
use: float tessLevel(float mask, float maxLevel)
reference: GLSL 4.50 section 11.2.2 (tessellation levels; equal_spacing rounds up to an integer)
guards:
  - maxLevel below 1 or above kTessMaxLevel = 64 (the smallest GL_MAX_TESS_GEN_LEVEL a GL 4.5
    implementation may have; levels above it are clamped by the tessellator anyway): clamped.
  - mask outside [0, 1]: clamped.
tolerance: abs 2e-5: two products and one sum of terms <= 64, each 0.5 ULP(64) = 3.8e-6.
*/
#ifndef FNC_TESSLEVEL
#define FNC_TESSLEVEL

const float kTessMaxLevel = 64.0;

float tessLevel(float mask, float maxLevel) {
  float top = clamp(maxLevel, 1.0, kTessMaxLevel);
  return mix(1.0, top, clamp(mask, 0.0, 1.0));
}

#endif
