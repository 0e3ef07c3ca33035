// Registering the user's function once: its signature in GLSL terms, the GLSL file, the argument
// names, one generic lambda for the mirrors (float, double, half, and the bound type that derives
// the tolerance from the GLSL precision rules), the domain and the tolerance.
#pragma once

#include <criminowl/harness.hpp>

#include "vignette.hpp"

inline criminowl::harness::FunctionSpec vignette_spec() {
  using namespace criminowl::harness;
  return define<float(glm::vec2, float, float)>(
             "vignette", "user/vignette.glsl", {"uv", "radius", "softness"},
             [](auto uv, auto radius, auto softness) { return user::vignette(uv, radius, softness); })
      .domain({{0, 1}, {0, 1}, {0.3, 0.7}, {0.05, 0.5}})  // one range per component
      .generic_extremes(false)  // softness 0 makes GLSL's smoothstep undefined: outside the domain
      .result_range(0, 1)
      .tolerance(Tolerance::derived());  // the GLSL precision rules' envelope, derived from the mirror
}
