// woodd (C++ twin): the wood's summed height with its analytic gradient, and each layer's.
// GLSL and doc block: glsl/criminowl/wood/woodd.glsl
// use: glm::vec<4, T> woodd(glm::vec<3, T> p, const WoodParams& w); woodd(p, w, glm::vec<3, T>& albedo); glm::vec<4, T>
// wooddDefault(glm::vec<3, T> p)
//      glm::vec<4, T> woodBased(p, w), woodBrushd(p, w, lightness), woodScratchesd(p, w), woodVeinsd(p, w),
//        woodChipsd(p, w); T woodRampSlope(T edge0, T edge1, T x)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"
#include "criminowl/math/safesmoothstep.hpp"
#include "criminowl/noise/fbmd.hpp"
#include "criminowl/noise/gradientnoised.hpp"
#include "criminowl/noise/turbulenced.hpp"
#include "criminowl/wood/WoodParams.hpp"
#include "criminowl/wood/wood.hpp"

namespace criminowl {

template <class T>
T woodRampSlope(T edge0, T edge1, T x) {
  T halfWidth = T(0.5) * edge1 - T(0.5) * edge0;
  if (!(halfWidth >= fltMin<T>())) return T(0);
  T u = (T(0.5) * x - T(0.5) * edge0) / halfWidth;
  if (!(u > T(0) && u < T(1))) return T(0);
  return T(3) * u * (T(1) - u) / halfWidth;
}

template <class T>
glm::vec<4, T> woodBased(glm::vec<3, T> p, const WoodParams& w) {
  using V = glm::vec<3, T>;
  glm::vec<4, T> f = fbmd(woodScale(p, T(w.baseFrequency), T(1)), T(w.baseOctaves), T(2), T(0.5));
  T x = T(w.baseContrast) * f.x;
  T slope = woodRampSlope(T(-1), T(1), x) * T(w.baseContrast) * T(w.baseFrequency);
  return glm::vec<4, T>(safesmoothstep(T(-1), T(1), x), slope * V(f.y, f.z, f.w));
}

template <class T>
glm::vec<4, T> woodBrushd(glm::vec<3, T> p, const WoodParams& w, glm::vec<4, T> lightness) {
  using V = glm::vec<3, T>;
  V q = woodScale(p, T(w.brushFrequency), T(w.brushStretch));
  glm::vec<4, T> n = gradientnoised(q);
  q.x = glm::clamp(q.x + T(w.brushWarp) * n.x, -fltMax<T>(), fltMax<T>());
  glm::vec<4, T> marks = turbulenced(q, T(w.brushOctaves), T(2), T(0.5));
  V gradQ = V(marks.y, marks.z, marks.w) + (marks.y * T(w.brushWarp)) * V(n.y, n.z, n.w);
  V gradMarks = gradQ * V(T(w.brushFrequency), T(w.brushFrequency) * T(w.brushStretch), T(w.brushFrequency));
  T l = glm::clamp(lightness.x, T(0), T(1));
  V gradL = lightness.x > T(0) && lightness.x < T(1) ? V(lightness.y, lightness.z, lightness.w) : V(T(0));
  T raw = T(w.brushStrength) * l * marks.x;
  V gradient = raw > T(0) && raw < T(1) ? T(w.brushStrength) * (l * gradMarks + marks.x * gradL) : V(T(0));
  return glm::vec<4, T>(glm::clamp(raw, T(0), T(1)), gradient);
}

// k slicednoise(q, octaves, cap, fuzz) on q = scale * p, with its gradient in p.
template <class T>
glm::vec<4, T> woodSlicesd(glm::vec<3, T> q, glm::vec<3, T> scale, T octaves, T cap, T fuzz, T strength) {
  using V = glm::vec<3, T>;
  glm::vec<4, T> f = fbmd(q, octaves, T(2), T(0.5));
  T edge0 = glm::max(cap - glm::max(fuzz, T(0)), -fltMax<T>());
  T k = glm::clamp(strength, T(0), T(1));
  return glm::vec<4, T>(safesmoothstep(edge0, cap, f.x), k * woodRampSlope(edge0, cap, f.x) * scale * V(f.y, f.z, f.w));
}

template <class T>
glm::vec<4, T> woodScratchesd(glm::vec<3, T> p, const WoodParams& w) {
  glm::vec<4, T> s = woodSlicesd(woodScale(p, T(w.scratchFrequency), T(1)), glm::vec<3, T>(T(w.scratchFrequency)),
                                 T(w.scratchOctaves), T(w.scratchCap), T(w.scratchFuzz), T(w.scratchStrength));
  return glm::vec<4, T>(glm::clamp(T(w.scratchStrength), T(0), T(1)) * s.x, s.y, s.z, s.w);
}

template <class T>
glm::vec<4, T> woodVeinsd(glm::vec<3, T> p, const WoodParams& w) {
  using V = glm::vec<3, T>;
  V q = woodScale(p, T(w.veinFrequency), T(1)) * V(T(1), T(w.veinYScale), T(1));
  V scale(T(w.veinFrequency), T(w.veinFrequency) * T(w.veinYScale), T(w.veinFrequency));
  glm::vec<4, T> s = woodSlicesd(q, scale, T(w.veinOctaves), T(w.veinCap), T(w.veinFuzz), T(w.veinStrength));
  T streaks = T(1) - s.x;
  return glm::vec<4, T>(glm::clamp(T(w.veinStrength), T(0), T(1)) * (T(1) - streaks), s.y, s.z, s.w);
}

template <class T>
glm::vec<4, T> woodChipsd(glm::vec<3, T> p, const WoodParams& w) {
  glm::vec<4, T> s = woodSlicesd(woodScale(p, T(w.chipFrequency), T(1)), glm::vec<3, T>(T(w.chipFrequency)),
                                 T(w.chipOctaves), T(w.chipCap), T(w.chipFuzz), T(w.chipStrength));
  return glm::vec<4, T>(glm::clamp(T(w.chipStrength), T(0), T(1)) * s.x, s.y, s.z, s.w);
}

// The height and its gradient, and in albedo wood(p, w).rgb bit for bit (one pass).
template <class T>
glm::vec<4, T> woodd(glm::vec<3, T> p, const WoodParams& w, glm::vec<3, T>& albedo) {
  using V = glm::vec<3, T>;
  const auto tail = [](const glm::vec<4, T>& v) { return V(v.y, v.z, v.w); };
  T height = T(0);
  V gradient(T(0));
  glm::vec<4, T> lightness(T(0.5), T(0), T(0), T(0));
  if (w.baseEnabled > 0.5f) {
    lightness = woodBased(p, w);
    height += glm::clamp(T(w.baseHeight), T(-1), T(1)) * lightness.x;
    gradient += glm::clamp(T(w.baseHeight), T(-1), T(1)) * tail(lightness);
  }
  albedo = woodBaseColor(lightness.x, w);
  if (w.brushEnabled > 0.5f) {
    glm::vec<4, T> brush = woodBrushd(p, w, lightness);
    albedo = woodBlend(albedo, woodColor<T>(w.darkColor), brush.x);
    height += glm::clamp(T(w.brushHeight), T(-1), T(1)) * brush.x;
    gradient += glm::clamp(T(w.brushHeight), T(-1), T(1)) * tail(brush);
  }
  if (w.scratchEnabled > 0.5f) {
    glm::vec<4, T> scratches = woodScratchesd(p, w);
    albedo = woodBlend(albedo, woodColor<T>(w.scratchColor), scratches.x);
    height += glm::clamp(T(w.scratchHeight), T(-1), T(1)) * scratches.x;
    gradient += glm::clamp(T(w.scratchHeight), T(-1), T(1)) * tail(scratches);
  }
  if (w.veinEnabled > 0.5f) {
    glm::vec<4, T> veins = woodVeinsd(p, w);
    albedo = woodBlend(albedo, woodColor<T>(w.veinColor), veins.x);
    height += glm::clamp(T(w.veinHeight), T(-1), T(1)) * veins.x;
    gradient += glm::clamp(T(w.veinHeight), T(-1), T(1)) * tail(veins);
  }
  if (w.chipEnabled > 0.5f) {
    glm::vec<4, T> chips = woodChipsd(p, w);
    albedo = woodBlend(albedo, woodColor<T>(w.chipColor), chips.x);
    height += glm::clamp(T(w.chipHeight), T(-1), T(1)) * chips.x;
    gradient += glm::clamp(T(w.chipHeight), T(-1), T(1)) * tail(chips);
  }
  albedo = glm::clamp(albedo, T(0), T(1));
  T norm = woodHeightNorm<T>(w);
  if (norm > T(1)) {
    height = height / norm;
    gradient = gradient / norm;
  }
  bool clamped = !(height > T(-1) && height < T(1));
  return glm::vec<4, T>(glm::clamp(height, T(-1), T(1)), clamped ? V(T(0)) : gradient);
}

template <class T>
glm::vec<4, T> woodd(glm::vec<3, T> p, const WoodParams& w) {
  glm::vec<3, T> albedo;
  return woodd(p, w, albedo);
}

template <class T>
glm::vec<4, T> wooddDefault(glm::vec<3, T> p) {
  return woodd(p, woodDefaults());
}

}  // namespace criminowl
