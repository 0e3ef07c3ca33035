// criminowl harness: the named tolerances of the wood layers (glsl/criminowl/wood/), derived from
// the noise's (harness/library/tolerances_noise.hpp) for the registered functions: the layers with
// woodDefaults() on the owl's box |p| <= kWoodBox. The derivations are constexpr arithmetic on
// the defaults themselves (woodDefaults() is constexpr in C++), so a change of the look moves
// its tolerances with it. u = 2^-24, float's unit roundoff.
//
// The one step every layer shares: an fbm or turbulence at lacunarity 2 and gain 0.5 of a wood
// position q = p * frequency (|q_k| <= r_k, off by e_k on axis k from the float products). fbm
// scales q exactly by 2^i in octave i and adds i * kNoiseOctaveOffset, which rounds once, by
// u (2^i r_k + i |offset_k|); the position's own error grows to 2^i e_k. Weighted by 2^-i (over a
// divisor >= 1, as in fbm.glsl) and summed over the axes (the noise's slope bound is per axis,
// |n(p + h) - n(p)| <= kNoiseSlope |h|_1), for n octaves:
//   coordinate error = n sum_k (e_k + u r_k) + u 150.125 sum_{i<n} i 2^-i     (cells)
// (150.125 is the sum of the three offset components). fbm's error is that times kNoiseSlope,
// plus the noise's own kGradientnoiseAbs (a weighted mean passes it unchanged), plus
// kMeanRoundings for the weighted mean itself. Each layer then multiplies by its ramp's slope.
// For the defaults (the numbers quoted below) the bounds are: base 1.6e-4, brush 1.0e-3, scratches
// 2.4e-3, veins 2.7e-3, chips 3.6e-3, albedo 5.3e-3, height 2.2e-3.
#pragma once

#include "criminowl/wood/WoodParams.hpp"
#include "harness/library/tolerances.hpp"
#include "harness/library/tolerances_noise.hpp"

namespace criminowl::harness::tol {

// The box of every registered wood function: |p| <= kWoodBox per axis.
constexpr double kWoodBox = 2;

namespace wood_detail {

constexpr criminowl::WoodParams kDefaults = criminowl::woodDefaults();
constexpr double kU = 1.0 / 16777216.0;  // 2^-24
// The sum of kNoiseOctaveOffset's components (19.125 + 47.3125 + 83.6875, fbm.hpp).
constexpr double kOffsetSum = 150.125;
// The weighted mean's own roundings: up to 12 products w_i n_i and sums, the weight sum and GLSL's
// 2.5 ULP division, each within a few u of a result <= 1: 64 u.
constexpr double kMeanRoundings = 64 * kU;

constexpr double absd(double x) { return x < 0 ? -x : x; }
constexpr double maxd(double a, double b) { return a > b ? a : b; }
constexpr double mind(double a, double b) { return a < b ? a : b; }

// The octaves fbm evaluates: ceil(clamp(octaves, 0, 12)).
constexpr int octaves_used(float octaves) {
  const double n = mind(maxd(double(octaves), 0), 12);
  const int whole = int(n);
  return double(whole) < n ? whole + 1 : whole;
}

// sum_{i<n} i 2^-i: how the octave offsets' rounding adds up over n octaves.
constexpr double offset_weight(int octaves) {
  double s = 0, w = 1;
  for (int i = 0; i < octaves; ++i, w *= 0.5) s += i * w;
  return s;
}

// fbm's (and turbulence's: |.| is 1-Lipschitz) error, n octaves at lacunarity 2, for a position
// within (rx, ry, rz) whose components are off by (ex, ey, ez).
constexpr double fbm_error(int octaves, double rx, double ry, double rz, double ex, double ey, double ez) {
  const double cells = octaves * (ex + ey + ez + kU * (rx + ry + rz)) + kU * kOffsetSum * offset_weight(octaves);
  return kNoiseSlope * cells + kGradientnoiseAbs + kMeanRoundings;
}

// fbm of woodScale(p, frequency, 1) with |p| <= kWoodBox: |q| <= r = kWoodBox |frequency|, off by
// u r per axis (one product).
constexpr double scaled_fbm_error(float octaves, float frequency) {
  const double r = kWoodBox * absd(frequency);
  return fbm_error(octaves_used(octaves), r, r, r, kU * r, kU * r, kU * r);
}

// A slicednoise layer: strength (clamped to [0, 1]) times (the ramp's slope 1.5 / fuzz times fbm's
// error, plus safesmoothstep's own error), plus the strength product's rounding.
constexpr double sliced_layer_error(float strength, float fuzz, double fbm) {
  return mind(maxd(double(strength), 0), 1) * (1.5 / double(fuzz) * fbm + kSafeSmoothstepAbs) + kU;
}

// The largest per-component distance of colour c from any point of the box [lo, hi]: how far a
// blend towards c can move an albedo that lies in that box.
struct Rgb {
  double r, g, b;
};
constexpr Rgb rgb(const glm::vec4& c) { return {double(c.x), double(c.y), double(c.z)}; }
constexpr double reach(Rgb c, Rgb lo, Rgb hi) {
  return maxd(maxd(maxd(absd(c.r - lo.r), absd(c.r - hi.r)), maxd(absd(c.g - lo.g), absd(c.g - hi.g))),
              maxd(absd(c.b - lo.b), absd(c.b - hi.b)));
}
constexpr Rgb lower(Rgb a, Rgb b) { return {mind(a.r, b.r), mind(a.g, b.g), mind(a.b, b.b)}; }
constexpr Rgb upper(Rgb a, Rgb b) { return {maxd(a.r, b.r), maxd(a.g, b.g), maxd(a.b, b.b)}; }

}  // namespace wood_detail

// woodBase: fbm(p * 1.5, 4 octaves): 278 u = 1.66e-5 cells, times 3.615, plus 2e-5 and the mean:
// 8.4e-5; the ramp smoothstep(-1, 1, contrast fbm) has slope 1.5 * contrast / 2 = 1.875: 1.57e-4;
// plus safesmoothstep's own 1.5e-6 and the rounding of contrast * fbm (u contrast).
constexpr double kWoodBaseAbs =
    0.75 * wood_detail::absd(wood_detail::kDefaults.baseContrast) *
        wood_detail::scaled_fbm_error(wood_detail::kDefaults.baseOctaves, wood_detail::kDefaults.baseFrequency) +
    kSafeSmoothstepAbs + wood_detail::absd(wood_detail::kDefaults.baseContrast) * wood_detail::kU;

namespace wood_detail {
// woodBrush's position: q = p * 4 (|q.x|, |q.z| <= 8, off by 8 u), q.y * stretch 0.125 (|q.y| <= 1,
// off by 0.125 * 8 u + u = 2 u); the warp 0.5 * gradientnoise(q) is off by 0.5 (kGradientnoiseAbs
// + 3.615 * 18 u) and the sum rounds by u |q.x| <= u 8.5.
constexpr double kBrushR = kWoodBox * absd(kDefaults.brushFrequency);
constexpr double kBrushRy = kBrushR * absd(kDefaults.brushStretch);
constexpr double kBrushE = kU * kBrushR;
constexpr double kBrushEy = absd(kDefaults.brushStretch) * kBrushE + kU * kBrushRy;
constexpr double kBrushWarpError =
    absd(kDefaults.brushWarp) * (kGradientnoiseAbs + kNoiseSlope * (2 * kBrushE + kBrushEy));
constexpr double kBrushRx = kBrushR + absd(kDefaults.brushWarp);
// 5 octaves of turbulence of that position: 3.4e-4.
constexpr double kBrushTurbulence = fbm_error(octaves_used(kDefaults.brushOctaves), kBrushRx, kBrushRy, kBrushR,
                                              kBrushE + kBrushWarpError + kU * kBrushRx, kBrushEy, kBrushE);
}  // namespace wood_detail

// woodBrush: the gain 2 times (turbulence's 3.4e-4 plus the lightness's kWoodBaseAbs times
// turbulence <= 1), plus the two products' roundings: 1.0e-3.
constexpr double kWoodBrushAbs =
    wood_detail::absd(wood_detail::kDefaults.brushStrength) * (wood_detail::kBrushTurbulence + kWoodBaseAbs) +
    2 * wood_detail::kU;

// woodScratches: slicednoise(p * 24, 4 octaves): |q| <= 48, 1358 u = 8.1e-5 cells, fbm off by
// 3.2e-4; the ramp's slope 1.5 / fuzz = 15 (fuzz 0.1): 4.8e-3; times the strength 0.5.
constexpr double kWoodScratchesAbs = wood_detail::sliced_layer_error(
    wood_detail::kDefaults.scratchStrength, wood_detail::kDefaults.scratchFuzz,
    wood_detail::scaled_fbm_error(wood_detail::kDefaults.scratchOctaves, wood_detail::kDefaults.scratchFrequency));

namespace wood_detail {
// woodVeins' position: q = p * 4 (|q| <= 8, off by 8 u), then strands' q.y * yScale 0.08
// (|.| <= 0.64, off by 0.08 * 8 u + 0.64 u = 1.28 u); 5 octaves: fbm off by 1.13e-4.
constexpr double kVeinR = kWoodBox * absd(kDefaults.veinFrequency);
constexpr double kVeinRy = kVeinR * absd(kDefaults.veinYScale);
constexpr double kVeinFbm = fbm_error(octaves_used(kDefaults.veinOctaves), kVeinR, kVeinRy, kVeinR, kU* kVeinR,
                                      absd(kDefaults.veinYScale) * kU * kVeinR + kU * kVeinRy, kU* kVeinR);
}  // namespace wood_detail

// woodVeins: the ramp's slope 1.5 / 0.05 = 30 times 1.13e-4: 3.4e-3, times the strength 0.8, plus
// 1 - strands' rounding (u): 2.7e-3.
constexpr double kWoodVeinsAbs =
    wood_detail::sliced_layer_error(wood_detail::kDefaults.veinStrength, wood_detail::kDefaults.veinFuzz,
                                    wood_detail::kVeinFbm) +
    wood_detail::kU;

// woodChips: slicednoise(p * 2.5, 6 octaves): |q| <= 5, fbm off by 1.2e-4; the ramp's slope
// 1.5 / 0.05 = 30: 3.6e-3; times the strength 1.
constexpr double kWoodChipsAbs = wood_detail::sliced_layer_error(
    wood_detail::kDefaults.chipStrength, wood_detail::kDefaults.chipFuzz,
    wood_detail::scaled_fbm_error(wood_detail::kDefaults.chipOctaves, wood_detail::kDefaults.chipFrequency));

namespace wood_detail {
// How far each blend of the composite can move the albedo, per component, for the default colours:
// the albedo before a blend lies in the box spanned by the colours blended in so far.
constexpr Rgb kDark = rgb(kDefaults.darkColor), kLight = rgb(kDefaults.lightColor);
constexpr Rgb kScratch = rgb(kDefaults.scratchColor), kVein = rgb(kDefaults.veinColor),
              kChip = rgb(kDefaults.chipColor);
constexpr Rgb kLo1 = lower(kDark, kLight), kHi1 = upper(kDark, kLight);
constexpr Rgb kLo2 = lower(kLo1, kScratch), kHi2 = upper(kHi1, kScratch);
constexpr Rgb kLo3 = lower(kLo2, kVein), kHi3 = upper(kHi2, kVein);
constexpr double kBaseReach = reach(kLight, kDark, kDark);     // light - dark: 0.33
constexpr double kBrushReach = reach(kDark, kLo1, kHi1);       // towards dark: 0.33
constexpr double kScratchReach = reach(kScratch, kLo1, kHi1);  // scratch - dark: 0.48
constexpr double kVeinReach = reach(kVein, kLo2, kHi2);        // scratch - vein: 0.54
constexpr double kChipReach = reach(kChip, kLo3, kHi3);        // chip - vein: 0.64
}  // namespace wood_detail

// wood's albedo: each blend a (1 - t) + c t moves by |c - a| times its layer's error, and later
// blends pass an earlier error on with weight 1 - t <= 1; plus about 3 u of rounding per blend
// (five) and the base's mix: 5.3e-3.
constexpr double kWoodAlbedoAbs = wood_detail::kBaseReach * kWoodBaseAbs + wood_detail::kBrushReach * kWoodBrushAbs +
                                  wood_detail::kScratchReach * kWoodScratchesAbs +
                                  wood_detail::kVeinReach * kWoodVeinsAbs + wood_detail::kChipReach * kWoodChipsAbs +
                                  18 * wood_detail::kU;

// wood's height: the weighted sum of the layers' floats, |weight| times each layer's error (the
// default weights' magnitudes sum to 1, so there is no division; one would only shrink the sum
// and add 2.5 ULP), plus the 5 products' and sums' roundings of values <= 1: 2.2e-3.
constexpr double kWoodHeightAbs = wood_detail::absd(wood_detail::kDefaults.baseHeight) * kWoodBaseAbs +
                                  wood_detail::absd(wood_detail::kDefaults.brushHeight) * kWoodBrushAbs +
                                  wood_detail::absd(wood_detail::kDefaults.scratchHeight) * kWoodScratchesAbs +
                                  wood_detail::absd(wood_detail::kDefaults.veinHeight) * kWoodVeinsAbs +
                                  wood_detail::absd(wood_detail::kDefaults.chipHeight) * kWoodChipsAbs +
                                  16 * wood_detail::kU;

// woodDefault returns both in one vec4, and the registry holds one tolerance per function: the
// larger. tests/wood/wood_test.cpp holds the height to kWoodHeightAbs on its own.
constexpr double kWoodAbs = wood_detail::maxd(kWoodAlbedoAbs, kWoodHeightAbs);

// ---- woodd: the layers' and the height's gradients (glsl/criminowl/wood/woodd.glsl) -------------
//
// Each layer's gradient, per unit of p, is a ramp's slope times chain factors times a noise
// gradient: fbmd's (the base, scratches, veins, chips) or turbulenced's (the brush). Its error,
// per axis, is
//   the slope times the noise gradient's error, plus the slope's error (its second derivative
//   times the ramp variable's error, plus its own roundings) times the noise gradient,
// times the chain factors, plus the products' roundings. The ramp is safesmoothstep's: over a width
// W its slope 6 t (1 - t) / W is at most 1.5 / W and moves at most 6 / W^2 per unit of its
// variable, across the ramp's ends too (woodRampSlope is 0 there, continuously). The noise
// gradient's error is fbmd's on the layer's octaves: octave i's coordinate is off by cells_i =
// sum_k 2^i e_k + u (2^i r_k + i |offset_k|) cells, its gradient by kNoiseCurvature cells_i plus
// gradientnoised's own kGradientnoisedAbs, times w_i 2^i = 1 (lacunarity 2, gain 0.5), over the
// weights' sum. These bounds hold away from the layers' decisions: the brush's turbulence signs,
// its clamp and its lightness switch, and the height's clamp, where the widening of
// harness/library/widening_wood.hpp adds the jump sample by sample. Per axis, as the layers' y
// scales differ. u = 2^-24, as the value bounds above (round to nearest; the decision bands of the
// widening take GLSL's rounding in either direction).
namespace wood_detail {

struct Axes {
  double x, y, z;
};
constexpr Axes same(double v) { return {v, v, v}; }
constexpr Axes plus(Axes a, Axes b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr Axes times(double s, Axes a) { return {s * a.x, s * a.y, s * a.z}; }
constexpr Axes times(Axes a, Axes b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }

// The weights' sum of n octaves at gain 0.5, 2 - 2^(1 - n), and fbm's divisor max(sum, 1).
constexpr double octave_norm(int octaves) {
  double s = 0, w = 1;
  for (int i = 0; i < octaves; ++i, w *= 0.5) s += w;
  return maxd(s, 1);
}

// The largest |d fbm / d q_k| of n octaves at lacunarity 2 and gain 0.5 (fbmd's and turbulenced's
// gradient, per unit of q): kNoiseSlope per octave, times w_i 2^i = 1, over the norm.
constexpr double fbmd_slope(int octaves) { return kNoiseSlope * octaves / octave_norm(octaves); }

// fbmd's gradient error per component, per unit of q, for n octaves of a position within r off by
// e (per axis), plus the sum's own roundings (n sums of terms up to kNoiseSlope, and the division).
constexpr double fbmd_gradient_error(int octaves, Axes r, Axes e) {
  double sum = 0, f = 1;
  for (int i = 0; i < octaves; ++i, f *= 2) {
    const double cells = f * (e.x + e.y + e.z) + kU * (f * (r.x + r.y + r.z) + i * kOffsetSum);
    sum += kNoiseCurvature * cells + kGradientnoisedAbs;
  }
  return (sum + (octaves + 3) * kU * octaves * kNoiseSlope) / octave_norm(octaves);
}

// A ramp layer's gradient error on one axis: strength k times (the slope times the noise
// gradient's error g_error, plus the slope's error times its bound g), times the axis's chain
// factor `scale`. The slope's error: its second derivative 6 / W^2 times the ramp variable's error
// x_error, plus 16 ULP of its peak 3 / (W / 2) = 4 * 1.5 / W for its own roundings and its edges'
// (the half width, cap - fuzz); the three products after it, 4 u of the result.
constexpr double ramp_gradient_error(double k, double width, double scale, double x_error, double g, double g_error) {
  const double s1 = 1.5 / width, s2 = 6 / (width * width);
  return absd(k) * absd(scale) * (s1 * g_error + (s2 * x_error + 64 * kU * s1) * g + 4 * kU * s1 * g);
}
// The largest gradient of that layer on that axis.
constexpr double ramp_gradient_bound(double k, double width, double scale, double g) {
  return absd(k) * absd(scale) * 1.5 / width * g;
}

// woodBased: x = contrast fbm(q), q = baseFrequency p (|q| <= r, off by u r), the ramp [-1, 1].
constexpr int kBaseOctaves = octaves_used(kDefaults.baseOctaves);
constexpr double kBaseR = kWoodBox * absd(kDefaults.baseFrequency);
constexpr double kBaseSlope = fbmd_slope(kBaseOctaves);
constexpr double kBaseGradient = fbmd_gradient_error(kBaseOctaves, same(kBaseR), same(kU* kBaseR));
constexpr double kBaseX =
    absd(kDefaults.baseContrast) * (scaled_fbm_error(kDefaults.baseOctaves, kDefaults.baseFrequency) + kU);
constexpr double kBaseScale = absd(kDefaults.baseContrast) * absd(kDefaults.baseFrequency);
constexpr double kBaseGradientBound = ramp_gradient_bound(1, 2, kBaseScale, kBaseSlope);

// A slicednoise layer of woodSlicesd: strength k, ramp [cap - fuzz, cap] on fbm(q) itself, fbm's
// value error plus the edges' roundings (u |cap| + u |cap - fuzz|) as the ramp variable's error.
constexpr double slices_x_error(double fbm, float cap, float fuzz) {
  return fbm + kU * (absd(cap) + absd(double(cap) - double(fuzz)));
}
constexpr Axes slices_gradient_error(float k, float fuzz, Axes scale, double x_error, double g, double g_error) {
  const double kk = mind(maxd(double(k), 0), 1);
  return {ramp_gradient_error(kk, fuzz, scale.x, x_error, g, g_error),
          ramp_gradient_error(kk, fuzz, scale.y, x_error, g, g_error),
          ramp_gradient_error(kk, fuzz, scale.z, x_error, g, g_error)};
}
constexpr Axes slices_gradient_bound(float k, float fuzz, Axes scale, double g) {
  const double kk = mind(maxd(double(k), 0), 1);
  return {ramp_gradient_bound(kk, fuzz, scale.x, g), ramp_gradient_bound(kk, fuzz, scale.y, g),
          ramp_gradient_bound(kk, fuzz, scale.z, g)};
}
// A layer on woodScale(p, frequency, 1): |q| <= kWoodBox |frequency| off by u of it.
constexpr double scaled_gradient_error(float octaves, float frequency) {
  const double r = kWoodBox * absd(frequency);
  return fbmd_gradient_error(octaves_used(octaves), same(r), same(kU * r));
}

}  // namespace wood_detail

// woodBased's gradient: slope 0.75 at most times contrast 2.5 times frequency 1.5 times fbmd's
// slope 7.7 (4 octaves), 21.7 per unit of p; off by that slope times fbmd's 1.6e-3 plus the
// slope's 1.5 per unit of x times x's 2.1e-4 times 7.7: 1.4e-2 per axis.
constexpr wood_detail::Axes kWoodBasedGradientAbs = wood_detail::same(wood_detail::ramp_gradient_error(
    1, 2, wood_detail::kBaseScale, wood_detail::kBaseX, wood_detail::kBaseSlope, wood_detail::kBaseGradient));

// woodScratchesd: strength 0.5, ramp width (fuzz) 0.1 (slope 15, second derivative 600) on 4
// octaves at 24 p (|q| <= 48): fbm's 3.2e-4 moves the slope by 0.19, times fbmd's slope 7.7 and
// the frequency 24 and the strength: 18.8 per axis, of gradients up to 1390.
constexpr wood_detail::Axes kWoodScratchesdGradientAbs = wood_detail::slices_gradient_error(
    wood_detail::kDefaults.scratchStrength, wood_detail::kDefaults.scratchFuzz,
    wood_detail::same(wood_detail::kDefaults.scratchFrequency),
    wood_detail::slices_x_error(
        wood_detail::scaled_fbm_error(wood_detail::kDefaults.scratchOctaves, wood_detail::kDefaults.scratchFrequency),
        wood_detail::kDefaults.scratchCap, wood_detail::kDefaults.scratchFuzz),
    wood_detail::fbmd_slope(wood_detail::octaves_used(wood_detail::kDefaults.scratchOctaves)),
    wood_detail::scaled_gradient_error(wood_detail::kDefaults.scratchOctaves, wood_detail::kDefaults.scratchFrequency));

namespace wood_detail {
// woodVeinsd: q = (f p.x, f p.y yScale, f p.z), as kVeinFbm's; the chain factors (f, f yScale, f).
constexpr Axes kVeinScale = {kDefaults.veinFrequency, double(kDefaults.veinFrequency) * kDefaults.veinYScale,
                             kDefaults.veinFrequency};
constexpr int kVeinOctaves = octaves_used(kDefaults.veinOctaves);
constexpr double kVeinGradient =
    fbmd_gradient_error(kVeinOctaves, {kVeinR, kVeinRy, kVeinR},
                        {kU * kVeinR, absd(kDefaults.veinYScale) * kU* kVeinR + kU* kVeinRy, kU* kVeinR});
}  // namespace wood_detail

// woodVeinsd: strength 0.8, fuzz 0.05 (slope 30, second derivative 2400) on 5 octaves: fbm's
// 1.13e-4 moves the slope by 0.27, times fbmd's slope 9.3, the frequency 4 (0.32 on y) and the
// strength: 8.4 on x and z, 0.67 on y.
constexpr wood_detail::Axes kWoodVeinsdGradientAbs = wood_detail::slices_gradient_error(
    wood_detail::kDefaults.veinStrength, wood_detail::kDefaults.veinFuzz, wood_detail::kVeinScale,
    wood_detail::slices_x_error(wood_detail::kVeinFbm, wood_detail::kDefaults.veinCap, wood_detail::kDefaults.veinFuzz),
    wood_detail::fbmd_slope(wood_detail::kVeinOctaves), wood_detail::kVeinGradient);

// woodChipsd: strength 1, fuzz 0.05 on 6 octaves at 2.5 p (|q| <= 5): fbm's 1.2e-4 moves the
// slope by 0.29, times fbmd's slope 11 and the frequency 2.5: 8.3 per axis, of gradients up to 830.
constexpr wood_detail::Axes kWoodChipsdGradientAbs = wood_detail::slices_gradient_error(
    wood_detail::kDefaults.chipStrength, wood_detail::kDefaults.chipFuzz,
    wood_detail::same(wood_detail::kDefaults.chipFrequency),
    wood_detail::slices_x_error(
        wood_detail::scaled_fbm_error(wood_detail::kDefaults.chipOctaves, wood_detail::kDefaults.chipFrequency),
        wood_detail::kDefaults.chipCap, wood_detail::kDefaults.chipFuzz),
    wood_detail::fbmd_slope(wood_detail::octaves_used(wood_detail::kDefaults.chipOctaves)),
    wood_detail::scaled_gradient_error(wood_detail::kDefaults.chipOctaves, wood_detail::kDefaults.chipFrequency));

namespace wood_detail {
// woodBrushd: the warp noise n = gradientnoised(q) on kBrushR's position (off by kBrushE, kBrushEy,
// kBrushE): its gradient off by kNoiseCurvature times that plus its own error. marks =
// turbulenced(q') on the warped position of kBrushTurbulence; gradQ = marks' + marks'_x warp grad n
// (at most kBrushQ per axis, off by kBrushQError); gradMarks = gradQ (f, f stretch, f).
constexpr int kBrushOctaves = octaves_used(kDefaults.brushOctaves);
constexpr double kBrushWarpGradient = kNoiseCurvature * (2 * kBrushE + kBrushEy) + kGradientnoisedAbs;
constexpr double kBrushMarksSlope = fbmd_slope(kBrushOctaves);
constexpr double kBrushMarksGradient = fbmd_gradient_error(
    kBrushOctaves, {kBrushRx, kBrushRy, kBrushR}, {kBrushE + kBrushWarpError + kU * kBrushRx, kBrushEy, kBrushE});
constexpr double kBrushWarp = absd(kDefaults.brushWarp);
constexpr double kBrushQ = kBrushMarksSlope * (1 + kBrushWarp * kNoiseSlope);
constexpr double kBrushQError = kBrushMarksGradient * (1 + kBrushWarp * kNoiseSlope) +
                                kBrushWarp * kBrushMarksSlope * kBrushWarpGradient + 3 * kU * kBrushQ;
constexpr Axes kBrushScale = {kDefaults.brushFrequency, double(kDefaults.brushFrequency) * kDefaults.brushStretch,
                              kDefaults.brushFrequency};
// gradient = k (l gradMarks + marks gradL): l's error kWoodBaseAbs times gradMarks, gradMarks' own
// error (l <= 1), marks' error kBrushTurbulence times the base's gradient, and the base's gradient
// error (marks <= 1); the products and the sum, 3 u.
constexpr double brush_gradient_error(double scale) {
  const double marks = absd(scale) * kBrushQ, marks_error = absd(scale) * (kBrushQError + kU * kBrushQ);
  return absd(kDefaults.brushStrength) * (kWoodBaseAbs * marks + marks_error + kBrushTurbulence * kBaseGradientBound +
                                          kWoodBasedGradientAbs.x + 3 * kU * (marks + kBaseGradientBound));
}
constexpr double brush_gradient_bound(double scale) {
  return absd(kDefaults.brushStrength) * (absd(scale) * kBrushQ + kBaseGradientBound);
}
}  // namespace wood_detail

// woodBrushd, away from its decisions: gain 2 times (gradMarks up to 4 * 26 = 105 on x and z,
// 13 on y, times l's 1.6e-4; gradMarks' error, turbulenced's 1.1e-2 per unit of q' through the
// warp; the base's gradient 21.7 times marks' 3.4e-4; the base's gradient error): 0.33 on x and z,
// 0.078 on y.
constexpr wood_detail::Axes kWoodBrushdGradientAbs = {wood_detail::brush_gradient_error(wood_detail::kBrushScale.x),
                                                      wood_detail::brush_gradient_error(wood_detail::kBrushScale.y),
                                                      wood_detail::brush_gradient_error(wood_detail::kBrushScale.z)};

namespace wood_detail {
// The largest gradient of each layer, per axis, for the height's roundings.
constexpr Axes kBrushGradientBound = {brush_gradient_bound(kBrushScale.x), brush_gradient_bound(kBrushScale.y),
                                      brush_gradient_bound(kBrushScale.z)};
constexpr double h(float weight) { return absd(mind(maxd(double(weight), -1), 1)); }
constexpr Axes kHeightGradientBound = plus(
    plus(plus(times(h(kDefaults.baseHeight), same(kBaseGradientBound)),
              times(h(kDefaults.brushHeight), kBrushGradientBound)),
         times(h(kDefaults.scratchHeight),
               slices_gradient_bound(kDefaults.scratchStrength, kDefaults.scratchFuzz, same(kDefaults.scratchFrequency),
                                     fbmd_slope(octaves_used(kDefaults.scratchOctaves))))),
    plus(times(h(kDefaults.veinHeight),
               slices_gradient_bound(kDefaults.veinStrength, kDefaults.veinFuzz, kVeinScale, fbmd_slope(kVeinOctaves))),
         times(h(kDefaults.chipHeight),
               slices_gradient_bound(kDefaults.chipStrength, kDefaults.chipFuzz, same(kDefaults.chipFrequency),
                                     fbmd_slope(octaves_used(kDefaults.chipOctaves))))));
}  // namespace wood_detail

// woodd's height gradient: the weights' sum of the layers' gradient errors (the default weights'
// magnitudes sum to 1: no division), plus the 5 products' and sums' roundings of the largest
// gradients, 6 u of them: 6.6 on x and z, 4.6 on y (the scratches' and chips' isotropic bounds).
constexpr wood_detail::Axes kWooddGradientAbs = wood_detail::plus(
    wood_detail::plus(
        wood_detail::plus(
            wood_detail::times(wood_detail::h(wood_detail::kDefaults.baseHeight), kWoodBasedGradientAbs),
            wood_detail::times(wood_detail::h(wood_detail::kDefaults.brushHeight), kWoodBrushdGradientAbs)),
        wood_detail::plus(
            wood_detail::times(wood_detail::h(wood_detail::kDefaults.scratchHeight), kWoodScratchesdGradientAbs),
            wood_detail::times(wood_detail::h(wood_detail::kDefaults.veinHeight), kWoodVeinsdGradientAbs))),
    wood_detail::plus(wood_detail::times(wood_detail::h(wood_detail::kDefaults.chipHeight), kWoodChipsdGradientAbs),
                      wood_detail::times(6 * wood_detail::kU, wood_detail::kHeightGradientBound)));

// The decision bands of woodd's widening (harness/library/widening_wood.hpp): how near its
// threshold a value must lie, in double, for the float evaluation to be able to take the other
// side: twice the value's bound above, for GLSL's rounding in either direction (an ULP per
// operation, where the bounds take round to nearest's half).
constexpr double kWoodLightnessBand = 2 * kWoodBaseAbs;  // woodBrushd's switch of gradL at 0 < l < 1
constexpr double kWoodBrushRawBand = 2 * kWoodBrushAbs;  // woodBrushd's clamp of raw at 0 and 1
constexpr double kWoodHeightBand = 2 * kWoodHeightAbs;   // woodd's clamp of the height at -1 and 1

}  // namespace criminowl::harness::tol
