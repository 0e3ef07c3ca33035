/*
name: tonemapACES, exposeEV
description: the display end of the renderer. exposeEV scales scene-linear radiance by 2^ev
  (exposure in photographic stops); tonemapACES maps it to display-linear [0, 1] through
  Narkowicz's fit of the ACES reference rendering transform: a toe, a nearly linear middle and a
  shoulder that reaches 1 at x = 7.2417 (the positive root of 0.08 x^2 - 0.56 x - 0.14 = 0, where
  the numerator overtakes the denominator) and stays there (the fit alone would rise towards
  2.51 / 2.43 = 1.033). Strictly increasing on [0, 7.2417]: the numerator of its derivative is
  1.408 x^2 + 0.7028 x + 0.0042 > 0. Per channel. Encode the result with linearToSrgb.
use: vec3 tonemapACES(vec3 x), vec3 exposeEV(vec3 x, float ev)
reference: Narkowicz 2015, "ACES Filmic Tone Mapping Curve" (the fitted rational curve with
  a = 2.51, b = 0.03, c = 2.43, d = 0.59, e = 0.14, evaluated in that form); the exposure is the
  photographic stop, a factor of 2 per EV.
    tonemapACES(x) = clamp(x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14), 0, 1)
    exposeEV(x, ev) = x exp2(ev)
guards:
  - tonemapACES, x < 0 (negative texels of lossy HDRIs, noise): clamped to 0, which gives 0.
    Unclamped, the rational turns back up below 0 (x = -1 gives 1.25, clamped to white), because
    its denominator stays positive (at least 0.104) while the numerator is positive again below
    x = -0.012.
  - tonemapACES, x > 2^62 (kAcesMaxInput): clamped. Unclamped, 2.51 x^2 overflows to inf beyond
    x = sqrt(FLT_MAX / 2.51) = 2^63.3 and the quotient is inf / inf = NaN; and GLSL bounds the
    division only for divisors up to 2^126 (GLSL 4.50 section 4.7.1; a GPU may compute 1 / den,
    a denormal beyond 2^126 that it may flush to 0, and return 0 instead of 1), so 2.43 x^2 must
    stay below 2^126: x <= 2^62.36. At 2^62 the denominator is 2^125.3. The clamp changes no
    result: beyond 7.25 the curve is 1.
  - tonemapACES, the final clamp to [0, 1]: cuts the shoulder above x = 7.2417 (up to 1.033).
  - exposeEV, ev outside [-64, 64] (kExposureMaxEV): clamped. 2^+-64 is far beyond any exposure
    (a camera spans about 30 stops) and keeps exp2's result finite and normal.
  - exposeEV, |x| > 2^63 (kExposureMaxInput): clamped, so |x| 2^64 <= 2^127 stays finite
    (FLT_MAX 2^64 overflows to inf), even with exp2's allowed error. Radiance beyond 2^63 cannot
    be told apart after tone mapping anyway: tonemapACES maps everything beyond 7.25 to 1.
    Negative x keeps its sign (tonemapACES maps it to 0).
  - exposeEV, the product clamped to +-kFltMax: a no-op in float (|x| 2^64 <= 2^127), it is the
    half guard. In float16_t (CRIMINOWL_HALF) the limits are half's: x up to 128 into the curve,
    ev within +-15 (2^16 is infinite), and a product past 65504 saturates there instead of
    becoming inf (0 inf = NaN is then impossible too); tonemapACES maps it to 1 either way.
tolerance: tonemapACES 16 ULP per channel: no cancellation (every term is positive for x >= 0);
  the numerator carries the roundings of the constants 2.51 and 0.03 (u each, u = 2^-24, the
  float's half ULP) and of its three operations: 4u; the denominator those of 2.43, 0.59, 0.14
  and its four operations: 5u; GLSL's division 2.5 ULP, at most 5u: 14u relative, which is under
  14 ULP (an ULP is more than u of the value).
  exposeEV 72 ULP per channel for |ev| <= 16: GLSL's exp2 is good to (3 + 2 |ev|) ULP (GLSL 4.50
  section 4.7.1), 35 ULP or 70u relative there, and the product adds u: under 71 ULP. On a CPU
  exp2 of an integer is exact, and so is the whole function.
*/
#ifndef FNC_TONEMAPACES
#define FNC_TONEMAPACES

#include "criminowl/math/constants.glsl"

#ifdef CRIMINOWL_HALF
// float16_t: 2.43 x^2 stays below 65504 up to x = 164; the curve is 1 beyond 7.25.
const float kAcesMaxInput = 128.0;
// 2^15 is half's largest power of two below 65504 (2^16 is infinite); the product's own overflow
// is caught by exposeEV's final clamp.
const float kExposureMaxEV = 15.0;
const float kExposureMaxInput = kFltMax;
#else
// 2^62: the largest input of tonemapACES (see guards).
const float kAcesMaxInput = 4611686018427387904.0;
// Exposures beyond +-64 stops are clamped.
const float kExposureMaxEV = 64.0;
// 2^63: the largest |x| exposeEV scales, so that 2^63 2^64 stays finite.
const float kExposureMaxInput = 9223372036854775808.0;
#endif

vec3 tonemapACES(vec3 x) {
  x = clamp(x, vec3(0.0), vec3(kAcesMaxInput));
  vec3 num = x * (2.51 * x + 0.03);
  vec3 den = x * (2.43 * x + 0.59) + 0.14;
  return clamp(num / den, vec3(0.0), vec3(1.0));
}

vec3 exposeEV(vec3 x, float ev) {
  ev = clamp(ev, -kExposureMaxEV, kExposureMaxEV);
  x = clamp(x, vec3(-kExposureMaxInput), vec3(kExposureMaxInput));
  return clamp(x * exp2(ev), vec3(-kFltMax), vec3(kFltMax));
}

#endif
