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
  Under a footprint (p's units, from fwidth or given; 0: unfiltered, bit for bit the forms above),
  every layer's noise fades the octaves finer than it (fbmdfiltered, turbulencedfiltered; in each
  layer's own coordinates, the footprint times its frequency and, for the brush and the veins,
  their larger axis scale), and `variance` returns E|removed grad h|^2: each layer's
  noiseFadedVariance through its chain rule (ramp slope times scale, the axes' mean square for
  the anisotropic ones), weighted by the layer's height squared, over norm^2, the layers taken
  as independent: what a shading normal filtered to the footprint no longer shows (Toksvig 2005).
use: vec4 woodd(vec3 p, WoodParams w); vec4 woodd(vec3 p, WoodParams w, out vec3 albedo) (the albedo
  too, from the same pass); vec4 woodd(vec3 p, WoodParams w, float footprint, out vec3 albedo,
  out float variance) (filtered to a footprint; every layer has the same two extra arguments); vec4 woodBased(vec3 p, WoodParams w);
  vec4 woodBrushd(vec3 p, WoodParams w, vec4 lightness); vec4 woodScratchesd(vec3 p, WoodParams w);
  vec4 woodVeinsd(vec3 p, WoodParams w); vec4 woodChipsd(vec3 p, WoodParams w);
  float woodRampSlope(float edge0, float edge1, float x); vec4 wooddDefault(vec3 p); with the paper's
  look, vec4 woodBasedDefault(vec3 p), woodBrushdDefault(vec3 p) (the base's lightness),
  woodScratchesdDefault(vec3 p), woodVeinsdDefault(vec3 p), woodChipsdDefault(vec3 p)
reference: wood (the layers and their sum); fbmd, turbulenced and gradientnoised for the noise's
  gradients; the chain rule; fbmdfiltered for the footprint (Ebert et al. 2003, ch. 2; Toksvig 2005)
guards: the layers' and wood's guards. woodRampSlope: a ramp narrower than 2 kFltMin (safesmoothstep's
  step) has slope 0 (a step's derivative, away from its edge); outside [edge0, edge1], 0.
tolerance: per component (harness/library/tolerances_wood.hpp), for woodDefaults() on |p| <= 2,
  unfiltered: the values as the layers' and wood's height (kWoodBaseAbs ... kWoodHeightAbs); the
  gradients (kWoodBasedGradientAbs ... kWooddGradientAbs, per axis) each noise gradient's error
  (fbmd's at the layer's frequencies: the coordinates' roundings times the noise's curvature 40)
  times its ramp's slope, plus the slope's error (the ramp's second derivative, 6 / width^2, times
  the noise value's error) times the noise gradient, through the chain factors and the weights:
  woodd 6.6 on x and z, 4.6 on y (of gradients up to 670); woodBased 1.4e-2, woodBrushd 0.33
  (0.078 on y), woodScratchesd 18.8, woodVeinsd 8.4 (0.67 on y), woodChipsd 8.3. The brush and the
  height have decisions where the gradient jumps (the turbulence octaves' signs, gradL's switch at
  0 < lightness < 1, raw's clamp to [0, 1], the height's clamp to [-1, 1]): where the double value
  lies within the float error of such a threshold (twice the value bounds, for GLSL's rounding in
  either direction) the bound is widened by the jump there, sample by sample
  (harness/library/widening_wood.hpp); the ramps' ends, woodScale's clamps and the norm are
  continuous. Measured over 2^20 samples on llvmpipe (gl, gl-frag, vk; cpu32 the same): largest
  errors woodd 2.4, woodBrushd 9.6 (at widened samples), woodScratchesd 0.12; 1.8% of woodd's and
  woodBrushd's samples widened.
*/
#ifndef FNC_WOODD
#define FNC_WOODD

#include "criminowl/math/constants.glsl"
#include "criminowl/math/safesmoothstep.glsl"
#include "criminowl/noise/fbmd.glsl"
#include "criminowl/noise/fbmdfiltered.glsl"
#include "criminowl/noise/gradientnoised.glsl"
#include "criminowl/noise/turbulenced.glsl"
#include "criminowl/pattern/filteredsmoothstep.glsl"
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

// safesmoothstep(edge0, edge1, x) box-filtered over a width of x (filteredsmoothstep), with the
// box mean's derivative in x, slope = (s(x + width/2) - s(x - width/2)) / width, and the box mean
// of the unfiltered slope's square, (1/width) int s'^2 = 36 / (W width) [P(t)] with t the box's
// ends in the ramp's units (clamped to it), W the ramp's width, P(t) = t^3/3 - t^4/2 + t^5/5.
// A width below 1e-3 of the ramp (or a ramp narrower than 2 kFltMin, a step) is a point sample:
// the ramp, woodRampSlope and its square.
float woodRampFiltered(float edge0, float edge1, float x, float width, out float slope, out float slopeSquareMean) {
  float ramp = edge1 - edge0;
  float w = abs(width);
  if (!(w > 1e-3 * ramp) || !(ramp >= 2.0 * kFltMin)) {
    slope = woodRampSlope(edge0, edge1, x);
    slopeSquareMean = slope * slope;
    return safesmoothstep(edge0, edge1, x);
  }
  w = min(w, kFilterMaxWidth);
  float lo = x - 0.5 * w;
  float hi = x + 0.5 * w;
  slope = (safesmoothstep(edge0, edge1, hi) - safesmoothstep(edge0, edge1, lo)) / w;
  float t0 = clamp((lo - edge0) / ramp, 0.0, 1.0);
  float t1 = clamp((hi - edge0) / ramp, 0.0, 1.0);
  float p0 = t0 * t0 * t0 * (1.0 / 3.0 - t0 * (0.5 - 0.2 * t0));
  float p1 = t1 * t1 * t1 * (1.0 / 3.0 - t1 * (0.5 - 0.2 * t1));
  slopeSquareMean = 36.0 * max(p1 - p0, 0.0) / (ramp * w);
  return filteredsmoothstep(edge0, edge1, x, w);
}

// The layers under a footprint (in p's units; 0: unfiltered): each noise fades the octaves finer
// than the footprint (fbmdfiltered, turbulencedfiltered); a ramp of a noise (the base's lightness,
// the slices) is box-filtered over the noise's spread within the footprint, footprint |grad n| of
// the kept octaves, so a chip's or a scratch's edge is filtered, not only its noise; and
// `variance` is the gradient's spread left inside the footprint, E|grad|^2 - |E grad|^2: the box
// mean of the ramp's squared slope times the kept and the faded noise gradients' squares, less
// the filtered gradient's square. The brush's warp, one octave of displacement that never shows
// itself, is left unfiltered.

// The spread of a ramp's input within a footprint (in the noise's units): first order in the
// kept octaves' gradient. The faded octaves' own spread (a box sqrt(12) times their deviation) is
// left out: added, it blurred the chips' edges past a 64-sample reference (0.329/255 against
// 0.277/255 without it, 320 x 180, default camera), since a faded octave still shows within the
// footprint in part, and the fade already takes its mean.
float woodSpread(vec4 f, float footprint) {
  return footprint > 0.0 ? min(footprint * length(f.yzw), kFltMax) : 0.0;
}

// The gradient's spread inside the footprint of a ramp of a noise (see above): scale is the noise
// coordinate's per-axis scale in p, k the layer's gain.
float woodRampVariance(float k, float slope, float slopeSquareMean, vec3 scale, vec3 gradient, float octaves,
                       float footprint) {
  vec3 g = scale * gradient;
  float kept = dot(g, g);
  float faded = (dot(scale, scale) / 3.0) * noiseFadedVariance(octaves, 2.0, 0.5, footprint);
  return footprint > 0.0 ? max(k * k * (slopeSquareMean * (kept + faded) - slope * slope * kept), 0.0) : 0.0;
}

vec4 woodBased(vec3 p, WoodParams w, float footprint, out float variance) {
  float fp = min(abs(footprint) * abs(w.baseFrequency), kFltMax);
  vec4 f = fbmdfiltered(woodScale(p, w.baseFrequency, 1.0), w.baseOctaves, 2.0, 0.5, fp);
  float x = w.baseContrast * f.x;
  float rampSlope;
  float slopeSquareMean;
  float lightness = woodRampFiltered(-1.0, 1.0, x, abs(w.baseContrast) * woodSpread(f, fp), rampSlope,
                                     slopeSquareMean);
  float slope = rampSlope * w.baseContrast * w.baseFrequency;
  variance = woodRampVariance(w.baseContrast, rampSlope, slopeSquareMean, vec3(w.baseFrequency), f.yzw, w.baseOctaves,
                              fp);
  return vec4(lightness, slope * f.yzw);
}

vec4 woodBased(vec3 p, WoodParams w) {
  float variance;
  return woodBased(p, w, 0.0, variance);
}

vec4 woodBrushd(vec3 p, WoodParams w, vec4 lightness, float footprint, out float variance) {
  vec3 q = woodScale(p, w.brushFrequency, w.brushStretch);
  vec4 n = gradientnoised(q);
  q.x = clamp(q.x + w.brushWarp * n.x, -kFltMax, kFltMax);
  float fp = min(abs(footprint) * abs(w.brushFrequency) * max(abs(w.brushStretch), 1.0), kFltMax);
  vec4 marks = turbulencedfiltered(q, w.brushOctaves, 2.0, 0.5, fp);
  vec3 scale = vec3(w.brushFrequency, w.brushFrequency * w.brushStretch, w.brushFrequency);
  vec3 gradQ = marks.yzw + (marks.y * w.brushWarp) * n.yzw;
  vec3 gradMarks = gradQ * scale;
  float l = clamp(lightness.x, 0.0, 1.0);
  vec3 gradL = lightness.x > 0.0 && lightness.x < 1.0 ? lightness.yzw : vec3(0.0);
  float raw = w.brushStrength * l * marks.x;
  bool inside = raw > 0.0 && raw < 1.0;
  vec3 gradient = inside ? w.brushStrength * (l * gradMarks + marks.x * gradL) : vec3(0.0);
  float k = w.brushStrength * l;
  variance = inside && fp > 0.0 ? k * k * (dot(scale, scale) / 3.0) * noiseFadedVariance(w.brushOctaves, 2.0, 0.5, fp)
                                : 0.0;
  return vec4(clamp(raw, 0.0, 1.0), gradient);
}

vec4 woodBrushd(vec3 p, WoodParams w, vec4 lightness) {
  float variance;
  return woodBrushd(p, w, lightness, 0.0, variance);
}

// k slicednoise(q, octaves, cap, fuzz) on q = scale * p, with its gradient in p; footprint in q's units.
vec4 woodSlicesd(vec3 q, vec3 scale, float octaves, float cap, float fuzz, float strength, float footprint,
                 out float variance) {
  vec4 f = fbmdfiltered(q, octaves, 2.0, 0.5, footprint);
  float edge0 = max(cap - max(fuzz, 0.0), -kFltMax);
  float k = clamp(strength, 0.0, 1.0);
  float rampSlope;
  float slopeSquareMean;
  float value = woodRampFiltered(edge0, cap, f.x, woodSpread(f, footprint), rampSlope, slopeSquareMean);
  float slope = k * rampSlope;
  variance = woodRampVariance(k, rampSlope, slopeSquareMean, scale, f.yzw, octaves, footprint);
  return vec4(value, slope * scale * f.yzw);
}

vec4 woodSlicesd(vec3 q, vec3 scale, float octaves, float cap, float fuzz, float strength) {
  float variance;
  return woodSlicesd(q, scale, octaves, cap, fuzz, strength, 0.0, variance);
}

vec4 woodScratchesd(vec3 p, WoodParams w, float footprint, out float variance) {
  float fp = min(abs(footprint) * abs(w.scratchFrequency), kFltMax);
  vec4 s = woodSlicesd(woodScale(p, w.scratchFrequency, 1.0), vec3(w.scratchFrequency), w.scratchOctaves,
                       w.scratchCap, w.scratchFuzz, w.scratchStrength, fp, variance);
  return vec4(clamp(w.scratchStrength, 0.0, 1.0) * s.x, s.yzw);
}

vec4 woodScratchesd(vec3 p, WoodParams w) {
  float variance;
  return woodScratchesd(p, w, 0.0, variance);
}

vec4 woodVeinsd(vec3 p, WoodParams w, float footprint, out float variance) {
  vec3 q = woodScale(p, w.veinFrequency, 1.0) * vec3(1.0, w.veinYScale, 1.0);
  vec3 scale = vec3(w.veinFrequency, w.veinFrequency * w.veinYScale, w.veinFrequency);
  float fp = min(abs(footprint) * abs(w.veinFrequency) * max(abs(w.veinYScale), 1.0), kFltMax);
  vec4 s = woodSlicesd(q, scale, w.veinOctaves, w.veinCap, w.veinFuzz, w.veinStrength, fp, variance);
  float streaks = 1.0 - s.x;
  return vec4(clamp(w.veinStrength, 0.0, 1.0) * (1.0 - streaks), s.yzw);
}

vec4 woodVeinsd(vec3 p, WoodParams w) {
  float variance;
  return woodVeinsd(p, w, 0.0, variance);
}

vec4 woodChipsd(vec3 p, WoodParams w, float footprint, out float variance) {
  float fp = min(abs(footprint) * abs(w.chipFrequency), kFltMax);
  vec4 s = woodSlicesd(woodScale(p, w.chipFrequency, 1.0), vec3(w.chipFrequency), w.chipOctaves, w.chipCap,
                       w.chipFuzz, w.chipStrength, fp, variance);
  return vec4(clamp(w.chipStrength, 0.0, 1.0) * s.x, s.yzw);
}

vec4 woodChipsd(vec3 p, WoodParams w) {
  float variance;
  return woodChipsd(p, w, 0.0, variance);
}

// Each layer with the paper's look (woodDefaults()), the brush with woodd's lightness: what the
// registry checks.
vec4 woodBasedDefault(vec3 p) {
  return woodBased(p, woodDefaults());
}

vec4 woodBrushdDefault(vec3 p) {
  WoodParams w = woodDefaults();
  return woodBrushd(p, w, woodBased(p, w));
}

vec4 woodScratchesdDefault(vec3 p) {
  return woodScratchesd(p, woodDefaults());
}

vec4 woodVeinsdDefault(vec3 p) {
  return woodVeinsd(p, woodDefaults());
}

vec4 woodChipsdDefault(vec3 p) {
  return woodChipsd(p, woodDefaults());
}

// The height and its gradient under a footprint, in albedo the filtered layers' colour (wood(p,
// w).rgb bit for bit at footprint 0), and in variance E|removed grad h|^2: what the footprint took
// out of the height's gradient, the layers taken as independent. One pass over the layers gives
// the whole of what the shading reads.
vec4 woodd(vec3 p, WoodParams w, float footprint, out vec3 albedo, out float variance) {
  float height = 0.0;
  vec3 gradient = vec3(0.0);
  vec4 lightness = vec4(0.5, 0.0, 0.0, 0.0);
  float removed = 0.0;
  float v = 0.0;
  if (w.baseEnabled > 0.5) {
    float k = clamp(w.baseHeight, -1.0, 1.0);
    lightness = woodBased(p, w, footprint, v);
    height += k * lightness.x;
    gradient += k * lightness.yzw;
    removed += k * k * v;
  }
  albedo = woodBaseColor(lightness.x, w);
  if (w.brushEnabled > 0.5) {
    float k = clamp(w.brushHeight, -1.0, 1.0);
    vec4 brush = woodBrushd(p, w, lightness, footprint, v);
    albedo = woodBlend(albedo, woodColor(w.darkColor), brush.x);
    height += k * brush.x;
    gradient += k * brush.yzw;
    removed += k * k * v;
  }
  if (w.scratchEnabled > 0.5) {
    float k = clamp(w.scratchHeight, -1.0, 1.0);
    vec4 scratches = woodScratchesd(p, w, footprint, v);
    albedo = woodBlend(albedo, woodColor(w.scratchColor), scratches.x);
    height += k * scratches.x;
    gradient += k * scratches.yzw;
    removed += k * k * v;
  }
  if (w.veinEnabled > 0.5) {
    float k = clamp(w.veinHeight, -1.0, 1.0);
    vec4 veins = woodVeinsd(p, w, footprint, v);
    albedo = woodBlend(albedo, woodColor(w.veinColor), veins.x);
    height += k * veins.x;
    gradient += k * veins.yzw;
    removed += k * k * v;
  }
  if (w.chipEnabled > 0.5) {
    float k = clamp(w.chipHeight, -1.0, 1.0);
    vec4 chips = woodChipsd(p, w, footprint, v);
    albedo = woodBlend(albedo, woodColor(w.chipColor), chips.x);
    height += k * chips.x;
    gradient += k * chips.yzw;
    removed += k * k * v;
  }
  albedo = clamp(albedo, 0.0, 1.0);
  float norm = woodHeightNorm(w);
  if (norm > 1.0) {
    height = height / norm;
    gradient = gradient / norm;
    removed = removed / (norm * norm);
  }
  bool clamped = !(height > -1.0 && height < 1.0);
  variance = clamped ? 0.0 : min(removed, kFltMax);
  return vec4(clamp(height, -1.0, 1.0), clamped ? vec3(0.0) : gradient);
}

vec4 woodd(vec3 p, WoodParams w, out vec3 albedo) {
  float variance;
  return woodd(p, w, 0.0, albedo, variance);
}

vec4 woodd(vec3 p, WoodParams w) {
  vec3 albedo;
  return woodd(p, w, albedo);
}

vec4 wooddDefault(vec3 p) {
  return woodd(p, woodDefaults());
}

#endif
