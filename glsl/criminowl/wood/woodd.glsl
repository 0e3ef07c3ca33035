/*
name: woodd
description: the wood's summed height with its analytic gradient: vec4(height, dh/dx, dh/dy,
  dh/dz), the height bit for bit wood(p, w).w on the CPU mirrors (the same layers, the same sums).
  Each layer's float and gradient, by the chain rule through its noise (fbmd, gradientnoised,
  turbulenced) and its ramp (safesmoothstep's slope 6 t (1 - t) / (e1 - e0) inside the ramp, 0 on
  either side of it):
    woodBased      l = s(-1, 1, c fbm(q)),  q = f p:  grad l = s' c f grad fbm
    woodBrushd     q = (f, f stretch, f) p, q' = q + (warp n(q), 0, 0), b = min(k l turbulence(q'), 1):
                   grad_q m = grad_q' m + (dm / dq'_x) warp grad n;  grad b = k (l grad m + m grad l)
                   where 0 < b < 1, else 0
    woodScratchesd, woodChipsd   k slicednoise: k s'(cap - fuzz, cap, fbm(f p)) f grad fbm
    woodVeinsd     k (1 - strands): the same on (f, f yScale, f) p
  The height's gradient is the weights' sum of these, over the norm; 0 where the height is clamped.
  woodScale's clamps (at +-kFltMax) are taken as the identity: past them no gradient is left. One
  evaluation replaces the seven of central differences, and is exact rather than O(h^2).
use: vec4 woodd(vec3 p, WoodParams w); vec4 woodd(vec3 p, WoodParams w, out vec3 albedo) (the albedo
  too, from the same pass); vec4 woodBased(vec3 p, WoodParams w);
  vec4 woodBrushd(vec3 p, WoodParams w, vec4 lightness); vec4 woodScratchesd(vec3 p, WoodParams w);
  vec4 woodVeinsd(vec3 p, WoodParams w); vec4 woodChipsd(vec3 p, WoodParams w);
  float woodRampSlope(float edge0, float edge1, float x); vec4 wooddDefault(vec3 p)
reference: wood (the layers and their sum); fbmd, turbulenced and gradientnoised for the noise's
  gradients; the chain rule
guards: the layers' and wood's guards. woodRampSlope: a ramp narrower than 2 kFltMin (safesmoothstep's
  step) has slope 0 (a step's derivative, away from its edge); outside [edge0, edge1], 0.
tolerance: height as wood's (kWoodHeightAbs); gradient (tol::kWooddGradientAbs) the layers' noise
  gradients' errors (fbmd's bound at their frequencies) times their ramp slopes and weights.
*/
#ifndef FNC_WOODD
#define FNC_WOODD

#include "criminowl/math/constants.glsl"
#include "criminowl/math/safesmoothstep.glsl"
#include "criminowl/noise/fbmd.glsl"
#include "criminowl/noise/gradientnoised.glsl"
#include "criminowl/noise/turbulenced.glsl"
#include "criminowl/wood/WoodParams.glsl"
#include "criminowl/wood/wood.glsl"

// d/dx safesmoothstep(edge0, edge1, x): 6 t (1 - t) dt/dx, dt/dx = 0.5 / halfWidth; 0 off the ramp.
float woodRampSlope(float edge0, float edge1, float x) {
  float halfWidth = 0.5 * edge1 - 0.5 * edge0;
  if (!(halfWidth >= kFltMin)) return 0.0;
  float u = (0.5 * x - 0.5 * edge0) / halfWidth;
  if (!(u > 0.0 && u < 1.0)) return 0.0;
  return 3.0 * u * (1.0 - u) / halfWidth;
}

vec4 woodBased(vec3 p, WoodParams w) {
  vec4 f = fbmd(woodScale(p, w.baseFrequency, 1.0), w.baseOctaves, 2.0, 0.5);
  float x = w.baseContrast * f.x;
  float slope = woodRampSlope(-1.0, 1.0, x) * w.baseContrast * w.baseFrequency;
  return vec4(safesmoothstep(-1.0, 1.0, x), slope * f.yzw);
}

vec4 woodBrushd(vec3 p, WoodParams w, vec4 lightness) {
  vec3 q = woodScale(p, w.brushFrequency, w.brushStretch);
  vec4 n = gradientnoised(q);
  q.x = clamp(q.x + w.brushWarp * n.x, -kFltMax, kFltMax);
  vec4 marks = turbulenced(q, w.brushOctaves, 2.0, 0.5);
  vec3 gradQ = marks.yzw + (marks.y * w.brushWarp) * n.yzw;
  vec3 gradMarks = gradQ * vec3(w.brushFrequency, w.brushFrequency * w.brushStretch, w.brushFrequency);
  float l = clamp(lightness.x, 0.0, 1.0);
  vec3 gradL = lightness.x > 0.0 && lightness.x < 1.0 ? lightness.yzw : vec3(0.0);
  float raw = w.brushStrength * l * marks.x;
  vec3 gradient = raw > 0.0 && raw < 1.0 ? w.brushStrength * (l * gradMarks + marks.x * gradL) : vec3(0.0);
  return vec4(clamp(raw, 0.0, 1.0), gradient);
}

// k slicednoise(q, octaves, cap, fuzz) on q = scale * p, with its gradient in p.
vec4 woodSlicesd(vec3 q, vec3 scale, float octaves, float cap, float fuzz, float strength) {
  vec4 f = fbmd(q, octaves, 2.0, 0.5);
  float edge0 = max(cap - max(fuzz, 0.0), -kFltMax);
  float k = clamp(strength, 0.0, 1.0);
  return vec4(safesmoothstep(edge0, cap, f.x), k * woodRampSlope(edge0, cap, f.x) * scale * f.yzw);
}

vec4 woodScratchesd(vec3 p, WoodParams w) {
  vec4 s = woodSlicesd(woodScale(p, w.scratchFrequency, 1.0), vec3(w.scratchFrequency), w.scratchOctaves,
                       w.scratchCap, w.scratchFuzz, w.scratchStrength);
  return vec4(clamp(w.scratchStrength, 0.0, 1.0) * s.x, s.yzw);
}

vec4 woodVeinsd(vec3 p, WoodParams w) {
  vec3 q = woodScale(p, w.veinFrequency, 1.0) * vec3(1.0, w.veinYScale, 1.0);
  vec3 scale = vec3(w.veinFrequency, w.veinFrequency * w.veinYScale, w.veinFrequency);
  vec4 s = woodSlicesd(q, scale, w.veinOctaves, w.veinCap, w.veinFuzz, w.veinStrength);
  float streaks = 1.0 - s.x;
  return vec4(clamp(w.veinStrength, 0.0, 1.0) * (1.0 - streaks), s.yzw);
}

vec4 woodChipsd(vec3 p, WoodParams w) {
  vec4 s = woodSlicesd(woodScale(p, w.chipFrequency, 1.0), vec3(w.chipFrequency), w.chipOctaves, w.chipCap,
                       w.chipFuzz, w.chipStrength);
  return vec4(clamp(w.chipStrength, 0.0, 1.0) * s.x, s.yzw);
}

// The height and its gradient, and in albedo wood(p, w).rgb bit for bit: one pass over the layers
// gives the whole of what the shading reads.
vec4 woodd(vec3 p, WoodParams w, out vec3 albedo) {
  float height = 0.0;
  vec3 gradient = vec3(0.0);
  vec4 lightness = vec4(0.5, 0.0, 0.0, 0.0);
  if (w.baseEnabled > 0.5) {
    lightness = woodBased(p, w);
    height += clamp(w.baseHeight, -1.0, 1.0) * lightness.x;
    gradient += clamp(w.baseHeight, -1.0, 1.0) * lightness.yzw;
  }
  albedo = woodBaseColor(lightness.x, w);
  if (w.brushEnabled > 0.5) {
    vec4 brush = woodBrushd(p, w, lightness);
    albedo = woodBlend(albedo, woodColor(w.darkColor), brush.x);
    height += clamp(w.brushHeight, -1.0, 1.0) * brush.x;
    gradient += clamp(w.brushHeight, -1.0, 1.0) * brush.yzw;
  }
  if (w.scratchEnabled > 0.5) {
    vec4 scratches = woodScratchesd(p, w);
    albedo = woodBlend(albedo, woodColor(w.scratchColor), scratches.x);
    height += clamp(w.scratchHeight, -1.0, 1.0) * scratches.x;
    gradient += clamp(w.scratchHeight, -1.0, 1.0) * scratches.yzw;
  }
  if (w.veinEnabled > 0.5) {
    vec4 veins = woodVeinsd(p, w);
    albedo = woodBlend(albedo, woodColor(w.veinColor), veins.x);
    height += clamp(w.veinHeight, -1.0, 1.0) * veins.x;
    gradient += clamp(w.veinHeight, -1.0, 1.0) * veins.yzw;
  }
  if (w.chipEnabled > 0.5) {
    vec4 chips = woodChipsd(p, w);
    albedo = woodBlend(albedo, woodColor(w.chipColor), chips.x);
    height += clamp(w.chipHeight, -1.0, 1.0) * chips.x;
    gradient += clamp(w.chipHeight, -1.0, 1.0) * chips.yzw;
  }
  albedo = clamp(albedo, 0.0, 1.0);
  float norm = woodHeightNorm(w);
  if (norm > 1.0) {
    height = height / norm;
    gradient = gradient / norm;
  }
  bool clamped = !(height > -1.0 && height < 1.0);
  return vec4(clamp(height, -1.0, 1.0), clamped ? vec3(0.0) : gradient);
}

vec4 woodd(vec3 p, WoodParams w) {
  vec3 albedo;
  return woodd(p, w, albedo);
}

vec4 wooddDefault(vec3 p) {
  return woodd(p, woodDefaults());
}

#endif
