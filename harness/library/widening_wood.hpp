// criminowl harness: where the wood's gradient may jump in float (Tolerance::widened), for woodd and
// woodBrushd with woodDefaults(). The other layers have no decision with a jump: their ramps'
// slopes go to 0 continuously at the ramps' ends (woodRampSlope), and the noise is C^2 across its
// cells, so their plain bounds (harness/library/tolerances_wood.hpp) hold everywhere. The brush
// and the height have four:
//   - the signs of the brush's turbulence octaves (widening_noise.hpp), at its warped position,
//     whose float error is bounded here from the position's products and the warp noise's error;
//   - gradL = lightness's gradient where 0 < lightness < 1, else 0: lightness.yzw goes to 0 at the
//     ramp's ends, but a float lightness may round to 1 (or differ by its error) while the double
//     one is inside: the jump is k marks |lightness.yzw|;
//   - the brush's raw = k l marks, whose gradient is 0 outside (0, 1): near 0 or 1 the jump is the
//     whole unclamped gradient;
//   - the height's clamp at -1 and 1 (never reached by the defaults, whose height lies in
//     [-0.625, 0.375]), where the gradient is 0: near them, the whole gradient.
// woodd's division by its norm is no decision with a jump: the norm depends on the parameters alone,
// and at norm 1 dividing is the identity. Where a float path may take a side the double does not,
// the extra is the jump there plus the decisions the float path may meet on that side; where both
// sides give 0 (a clamp both take), nothing.
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "criminowl/noise/gradientnoised.hpp"
#include "criminowl/noise/turbulenced.hpp"
#include "criminowl/wood/woodd.hpp"
#include "harness/library/tolerances_wood.hpp"
#include "harness/library/widening_noise.hpp"

namespace criminowl::harness::widening {

// woodBrushd(p, w, lightness)'s extra bounds on its gradient, per unit of p, in double; the
// lightness is woodd's (woodBased(p, w) with the base on). The bands are woodDefaults()'s.
inline glm::dvec3 brush_widening(glm::dvec3 p, const WoodParams& w, glm::dvec4 lightness) {
  using V = glm::dvec3;
  const double frequency = w.brushFrequency, stretch = w.brushStretch, warp = w.brushWarp, k = w.brushStrength;
  const V q = woodScale(p, frequency, stretch);
  // woodScale's products: one on x and z, two on y.
  const V q_error(kRound * std::fabs(q.x), kRound * (std::fabs(p.y * frequency) * std::fabs(stretch) + std::fabs(q.y)),
                  kRound * std::fabs(q.z));
  const glm::dvec4 n = gradientnoised(q);
  const double cells = q_error.x + q_error.y + q_error.z;
  const double n_error = tol::kNoiseSlope * cells + kNoiseOwnError;
  const double n_gradient_error = tol::kNoiseCurvature * cells + kNoiseOwnError;
  V warped = q;
  warped.x = std::clamp(q.x + warp * n.x, -double(std::numeric_limits<float>::max()),
                        double(std::numeric_limits<float>::max()));
  V warped_error = q_error;
  warped_error.x = q_error.x + std::fabs(warp) * n_error +
                   kRound * (std::fabs(warp * n.x) + std::fabs(warped.x) + 2 * std::fabs(warp) * n_error);
  const OctaveSigns signs = turbulence_signs(warped, warped_error, w.brushOctaves, 2, 0.5);
  const glm::dvec4 marks = turbulenced(warped, double(w.brushOctaves), 2.0, 0.5);
  const V scale(frequency, frequency * stretch, frequency);
  const V grad_n(n.y, n.z, n.w);

  const double l = std::clamp(lightness.x, 0.0, 1.0);
  const V grad_l = lightness.x > 0 && lightness.x < 1 ? V(lightness.y, lightness.z, lightness.w) : V(0.0);
  const V grad_marks = (V(marks.y, marks.z, marks.w) + (marks.y * warp) * grad_n) * scale;
  const V unclamped = k * (l * grad_marks + marks.x * grad_l);
  const double raw = k * l * marks.x;

  V extra(0.0);
  // The float path can be inside (0, 1): the octaves' signs through gradQ = marks' + marks'_x warp
  // grad n, the chain factors and k l (l at most its band more), and the lightness switch.
  const double raw_band = tol::kWoodBrushRawBand, light_band = tol::kWoodLightnessBand;
  if (raw > -raw_band && raw < 1 + raw_band) {
    const V through_warp = std::fabs(warp) * (glm::abs(grad_n) + V(n_gradient_error)) * signs.extra.x;
    extra += std::fabs(k) * std::min(l + light_band, 1.0) * (signs.extra + through_warp) * glm::abs(scale);
    if (lightness.x <= light_band || lightness.x >= 1 - light_band)
      extra += std::fabs(k) * (marks.x + tol::kWoodBrushAbs) * glm::abs(V(lightness.y, lightness.z, lightness.w));
  }
  // The clamp: either side, the whole unclamped gradient.
  if (std::fabs(raw) <= raw_band || std::fabs(raw - 1) <= raw_band) extra += glm::abs(unclamped);
  return extra;
}

// woodBrushdDefault's widening: the brush with woodDefaults() and the base's lightness.
inline void wood_brushd_widening(const double* in, double* extra) {
  const WoodParams w = woodDefaults();
  const glm::dvec3 p(in[0], in[1], in[2]);
  const glm::dvec3 e = brush_widening(p, w, woodBased(p, w));
  extra[0] = 0;
  for (int k = 0; k < 3; ++k) extra[k + 1] = e[k];
}

// wooddDefault's widening: the brush's, times its weight over the norm, and the height's clamp.
inline void woodd_widening(const double* in, double* extra) {
  using V = glm::dvec3;
  const WoodParams w = woodDefaults();
  const glm::dvec3 p(in[0], in[1], in[2]);
  const auto tail = [](const glm::dvec4& v) { return V(v.y, v.z, v.w); };
  const auto weight = [](float h) { return std::clamp(double(h), -1.0, 1.0); };
  double height = 0;
  V gradient(0.0), layers(0.0);
  glm::dvec4 lightness(0.5, 0, 0, 0);
  if (w.baseEnabled > 0.5f) {
    lightness = woodBased(p, w);
    height += weight(w.baseHeight) * lightness.x;
    gradient += weight(w.baseHeight) * tail(lightness);
  }
  if (w.brushEnabled > 0.5f) {
    const glm::dvec4 brush = woodBrushd(p, w, lightness);
    height += weight(w.brushHeight) * brush.x;
    gradient += weight(w.brushHeight) * tail(brush);
    layers += std::fabs(weight(w.brushHeight)) * brush_widening(p, w, lightness);
  }
  const glm::dvec4 others[] = {w.scratchEnabled > 0.5f ? woodScratchesd(p, w) : glm::dvec4(0.0),
                               w.veinEnabled > 0.5f ? woodVeinsd(p, w) : glm::dvec4(0.0),
                               w.chipEnabled > 0.5f ? woodChipsd(p, w) : glm::dvec4(0.0)};
  const float weights[] = {w.scratchHeight, w.veinHeight, w.chipHeight};
  for (int j = 0; j < 3; ++j) {
    height += weight(weights[j]) * others[j].x;
    gradient += weight(weights[j]) * tail(others[j]);
  }
  const double norm = woodHeightNorm<double>(w);
  if (norm > 1) {
    height /= norm;
    gradient /= norm;
    layers /= norm;
  }
  const double band = tol::kWoodHeightBand;
  V e(0.0);
  if (std::fabs(height) < 1 + band) e += layers;                          // the float path can be unclamped
  if (std::fabs(std::fabs(height) - 1) <= band) e += glm::abs(gradient);  // the clamp, either side
  extra[0] = 0;
  for (int k = 0; k < 3; ++k) extra[k + 1] = e[k];
}

}  // namespace criminowl::harness::widening
