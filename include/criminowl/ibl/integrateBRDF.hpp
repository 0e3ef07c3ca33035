// integrateBRDF (C++ twin): one texel of the split-sum BRDF LUT.
// GLSL and doc block: glsl/criminowl/ibl/integrateBRDF.glsl
// use: glm::vec<2, T> integrateBRDF(T NoV, T roughness, int samples)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/brdf/G_SchlickGGX.hpp"
#include "criminowl/ibl/hammersley.hpp"
#include "criminowl/ibl/iblConstants.hpp"
#include "criminowl/ibl/importanceSampleGGX.hpp"
#include "criminowl/math/constants.hpp"

namespace criminowl {

// The smallest NoV the LUT integrates (see guards).
constexpr float kIntegrateBRDFMinNoV = 1e-4f;

template <class T>
glm::vec<2, T> integrateBRDF(T NoV, T roughness, int samples) {
  const T nv = glm::clamp(NoV, T(kIntegrateBRDFMinNoV), T(1));
  const T r = glm::clamp(roughness, T(0), T(1));
  const int n = glm::clamp(samples, 1, kIblMaxSamples);
  const glm::vec<3, T> V(glm::sqrt(glm::max(T(1) - nv * nv, T(0))), T(0), nv);
  const T k = k_SchlickGGXIBL(r);
  const T gv = G_SchlickGGX(nv, k);
  T A = T(0);
  T B = T(0);
  for (int i = 0; i < n; ++i) {
    const glm::vec<3, T> H = importanceSampleGGX(hammersley<T>(i, n), r);
    const T VoH0 = glm::dot(V, H);
    const glm::vec<3, T> L = T(2) * VoH0 * H - V;
    const T NoL = glm::clamp(L.z, T(0), T(1));
    if (NoL > T(0)) {
      const T NoH = glm::clamp(H.z, T(0), T(1));
      const T VoH = glm::clamp(VoH0, T(0), T(1));
      const T Gvis = G_SchlickGGX(NoL, k) * gv * VoH / glm::max(NoH * nv, fltMin<T>());
      const T x = T(1) - VoH;
      const T x2 = x * x;
      const T Fc = x2 * x2 * x;
      A += (T(1) - Fc) * Gvis;
      B += Fc * Gvis;
    }
  }
  return glm::vec<2, T>(A, B) / T(n);
}

}  // namespace criminowl
