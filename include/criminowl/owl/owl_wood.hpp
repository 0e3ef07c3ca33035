// The owl's wood with the paint chips biased around the eyes: the C++ twin of glsl/criminowl/owl/owl_wood.glsl
// (read its comment for the formula). Used by the CPU bake (cpu_reference/bake), the bake's
// accuracy measurement (harness/bake_accuracy) and the CPU shading of a pixel (cpu_reference/shade).
#pragma once

#include <vector>

#include "criminowl/scalar.hpp"

#include "criminowl/geometry/EyeFrame.hpp"
#include "criminowl/geometry/eyeMask.hpp"
#include "criminowl/wood/wood.hpp"

namespace criminowl::owl {

// The eyes and the bias, as the uniforms uEyeCentre..., uChipEyeBias and uChipEyeReach carry them.
struct ChipEyeBias {
  std::vector<EyeFrame> eyes;  // at most kOwlMaxEyes (4) are used, as in glsl/criminowl/owl/owl_eyes.glsl
  float bias = 0.0f;
  float reach = 0.0f;
};

template <class T>
T owl_eye_proximity(const glm::vec<3, T>& p, const ChipEyeBias& b) {
  using V = glm::vec<3, T>;
  T m = T(0);
  const size_t eyes = std::min<size_t>(b.eyes.size(), 4);
  for (size_t i = 0; i < eyes; ++i) {
    const EyeFrame& e = b.eyes[i];
    m = glm::max(m, eyeMask(p, V(e.centre), V(e.axis), V(e.up), T(e.radius), T(b.reach)));
  }
  return m;
}

// The chip cap is a float uniform-derived value on the GPU; here it is computed in T and stored in
// WoodParams' float, as the wood mirror takes it.
template <class T>
WoodParams owl_wood_params(WoodParams w, const glm::vec<3, T>& p, const ChipEyeBias& b) {
  if (b.bias != 0.0f) w.chipCap = float(T(w.chipCap) - T(b.bias) * owl_eye_proximity(p, b));
  return w;
}

template <class T>
glm::vec<4, T> owl_wood(const glm::vec<3, T>& p, const WoodParams& w, const ChipEyeBias& b) {
  return criminowl::wood(p, owl_wood_params(w, p, b));
}

// glsl/criminowl/owl/owl_wood.glsl's owlWoodTaps' gradient, in T: the taps at the float positions p +- step
// along each axis (as the GPU forms them), central differences.
template <class T>
glm::vec<3, T> owl_wood_gradient(const glm::vec3& p, const glm::vec3& step, const WoodParams& w, const ChipEyeBias& b) {
  using V = glm::vec<3, T>;
  const auto h = [&](const glm::vec3& q) { return owl_wood(V(q), w, b).w; };
  const glm::vec3 dx(step.x, 0, 0), dy(0, step.y, 0), dz(0, 0, step.z);
  return V(h(p + dx) - h(p - dx), h(p + dy) - h(p - dy), h(p + dz) - h(p - dz)) / (T(2) * V(step));
}

}  // namespace criminowl::owl
