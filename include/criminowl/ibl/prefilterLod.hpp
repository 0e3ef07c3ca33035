/*
name: prefilterLod
description: the source mip level for one sample of filtered importance sampling: the level whose
  texels subtend about the solid angle the sample stands for, so a sample of a bright, small
  texel is spread over its share of the lobe instead of becoming a firefly.
use: float prefilterLod(float pdf, float faceSize, float samples)
reference: Krivanek & Colbert 2008, "Real-time Shading with Filtered Importance Sampling", EGSR,
  Eq. 13: l = max(0.5 log2(Omega_s / Omega_p) + 1, 0) with Omega_s = 1 / (N p(l)) the sample's
  solid angle and Omega_p = 4 pi / (6 w^2) a texel's at level 0 of a w x w cube face (the +1 is
  the paper's bias towards blur). Computed as a difference of logs so the ratio cannot overflow:
    l = max(0.5 (log2(w^2 6 / (4 pi)) - log2(N p)) + 1, 0).
guards:
  - pdf <= 0 or tiny (a sample the lobe barely reaches, log2(0) undefined) and N p overflowing:
    N p is clamped to [FLT_MIN, FLT_MAX], so the level lies in [0, 80].
  - samples below 1 is taken as 1; faceSize is clamped to [1, 65536] (w^2 stays finite).
tolerance: abs 2e-5 (two log2 of 3 ULP each, absolute 2^-21 near 1, over results up to 80:
  about 3 ULP of 80 plus the products).
*/
#pragma once

#include <glm/glm.hpp>

#include "criminowl/math/constants.hpp"

namespace criminowl {

template <class T>
T prefilterLod(T pdf, T faceSize, T samples) {
  const T n = glm::max(samples, T(1));
  const T w = glm::clamp(faceSize, T(1), T(65536));
  const T np = glm::clamp(n * glm::max(pdf, T(0)), T(kFltMin), T(kFltMax));
  const T texels = w * w * (T(6) / (T(4) * T(kPi)));
  return glm::max(T(0.5) * (glm::log2(texels) - glm::log2(np)) + T(1), T(0));
}

}  // namespace criminowl
