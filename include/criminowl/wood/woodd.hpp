// woodd (C++ twin): the wood's summed height with its analytic gradient, and each layer's.
// GLSL and doc block: glsl/criminowl/wood/woodd.glsl
// use: glm::vec<4, T> woodd(glm::vec<3, T> p, const WoodParams& w); woodd(p, w, glm::vec<3, T>& albedo); glm::vec<4, T>
// wooddDefault(glm::vec<3, T> p)
//      glm::vec<4, T> woodBased(p, w), woodBrushd(p, w, lightness), woodScratchesd(p, w), woodVeinsd(p, w),
//        woodChipsd(p, w); T woodRampSlope(T edge0, T edge1, T x);
//      woodd(p, w, T footprint, albedo, T& variance) (filtered; every layer has the same two extra arguments);
//      glm::vec<4, T> woodBasedDefault(p), woodBrushdDefault(p), woodScratchesdDefault(p), woodVeinsdDefault(p),
//        woodChipsdDefault(p)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"
#include "criminowl/math/safesmoothstep.hpp"
#include "criminowl/noise/fbmd.hpp"
#include "criminowl/noise/fbmdfiltered.hpp"
#include "criminowl/noise/gradientnoised.hpp"
#include "criminowl/noise/turbulenced.hpp"
#include "criminowl/pattern/filteredsmoothstep.hpp"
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

// safesmoothstep box-filtered over a width of x, its derivative and the box mean of the squared
// slope (see the GLSL).
template <class T>
T woodRampFiltered(T edge0, T edge1, T x, T width, T& slope, T& slopeSquareMean) {
  T ramp = edge1 - edge0;
  T w = glm::abs(width);
  if (!(w > T(1e-3) * ramp) || !(ramp >= T(2) * fltMin<T>())) {
    slope = woodRampSlope(edge0, edge1, x);
    slopeSquareMean = slope * slope;
    return safesmoothstep(edge0, edge1, x);
  }
  w = glm::min(w, filterMaxWidth<T>());
  T lo = x - T(0.5) * w;
  T hi = x + T(0.5) * w;
  slope = (safesmoothstep(edge0, edge1, hi) - safesmoothstep(edge0, edge1, lo)) / w;
  T t0 = glm::clamp((lo - edge0) / ramp, T(0), T(1));
  T t1 = glm::clamp((hi - edge0) / ramp, T(0), T(1));
  T p0 = t0 * t0 * t0 * (T(1.0 / 3.0) - t0 * (T(0.5) - T(0.2) * t0));
  T p1 = t1 * t1 * t1 * (T(1.0 / 3.0) - t1 * (T(0.5) - T(0.2) * t1));
  slopeSquareMean = T(36) * glm::max(p1 - p0, T(0)) / (ramp * w);
  return filteredsmoothstep(edge0, edge1, x, w);
}

// The spread of a ramp's input within a footprint (see the GLSL).
template <class T>
T woodSpread(const glm::vec<4, T>& f, T footprint) {
  return footprint > T(0) ? glm::min(footprint * glm::length(glm::vec<3, T>(f.y, f.z, f.w)), fltMax<T>()) : T(0);
}

// The gradient's spread inside the footprint of a ramp of a noise (see the GLSL).
template <class T>
T woodRampVariance(T k, T slope, T slopeSquareMean, glm::vec<3, T> scale, glm::vec<3, T> gradient, T octaves,
                   T footprint) {
  glm::vec<3, T> g = scale * gradient;
  T kept = glm::dot(g, g);
  T faded = (glm::dot(scale, scale) / T(3)) * noiseFadedVariance(octaves, T(2), T(0.5), footprint);
  return footprint > T(0) ? glm::max(k * k * (slopeSquareMean * (kept + faded) - slope * slope * kept), T(0)) : T(0);
}

// The layers under a footprint (see the GLSL): `variance` gets the gradient's spread left inside
// the footprint.
template <class T>
glm::vec<4, T> woodBased(glm::vec<3, T> p, const WoodParams& w, T footprint, T& variance) {
  using V = glm::vec<3, T>;
  T fp = glm::min(glm::abs(footprint) * glm::abs(T(w.baseFrequency)), fltMax<T>());
  glm::vec<4, T> f = fbmdfiltered(woodScale(p, T(w.baseFrequency), T(1)), T(w.baseOctaves), T(2), T(0.5), fp);
  T x = T(w.baseContrast) * f.x;
  T rampSlope, slopeSquareMean;
  T lightness =
      woodRampFiltered(T(-1), T(1), x, glm::abs(T(w.baseContrast)) * woodSpread(f, fp), rampSlope, slopeSquareMean);
  T slope = rampSlope * T(w.baseContrast) * T(w.baseFrequency);
  variance = woodRampVariance(T(w.baseContrast), rampSlope, slopeSquareMean, V(T(w.baseFrequency)), V(f.y, f.z, f.w),
                              T(w.baseOctaves), fp);
  return glm::vec<4, T>(lightness, slope * V(f.y, f.z, f.w));
}

template <class T>
glm::vec<4, T> woodBased(glm::vec<3, T> p, const WoodParams& w) {
  T variance;
  return woodBased(p, w, T(0), variance);
}

template <class T>
glm::vec<4, T> woodBrushd(glm::vec<3, T> p, const WoodParams& w, glm::vec<4, T> lightness, T footprint, T& variance) {
  using V = glm::vec<3, T>;
  V q = woodScale(p, T(w.brushFrequency), T(w.brushStretch));
  glm::vec<4, T> n = gradientnoised(q);
  q.x = glm::clamp(q.x + T(w.brushWarp) * n.x, -fltMax<T>(), fltMax<T>());
  T fp = glm::min(glm::abs(footprint) * glm::abs(T(w.brushFrequency)) * glm::max(glm::abs(T(w.brushStretch)), T(1)),
                  fltMax<T>());
  glm::vec<4, T> marks = turbulencedfiltered(q, T(w.brushOctaves), T(2), T(0.5), fp);
  V scale(T(w.brushFrequency), T(w.brushFrequency) * T(w.brushStretch), T(w.brushFrequency));
  V gradQ = V(marks.y, marks.z, marks.w) + (marks.y * T(w.brushWarp)) * V(n.y, n.z, n.w);
  V gradMarks = gradQ * scale;
  T l = glm::clamp(lightness.x, T(0), T(1));
  V gradL = lightness.x > T(0) && lightness.x < T(1) ? V(lightness.y, lightness.z, lightness.w) : V(T(0));
  T raw = T(w.brushStrength) * l * marks.x;
  bool inside = raw > T(0) && raw < T(1);
  V gradient = inside ? T(w.brushStrength) * (l * gradMarks + marks.x * gradL) : V(T(0));
  T k = T(w.brushStrength) * l;
  variance = inside && fp > T(0)
                 ? k * k * (glm::dot(scale, scale) / T(3)) * noiseFadedVariance(T(w.brushOctaves), T(2), T(0.5), fp)
                 : T(0);
  return glm::vec<4, T>(glm::clamp(raw, T(0), T(1)), gradient);
}

template <class T>
glm::vec<4, T> woodBrushd(glm::vec<3, T> p, const WoodParams& w, glm::vec<4, T> lightness) {
  T variance;
  return woodBrushd(p, w, lightness, T(0), variance);
}

// k slicednoise(q, octaves, cap, fuzz) on q = scale * p, with its gradient in p; footprint in q's units.
template <class T>
glm::vec<4, T> woodSlicesd(glm::vec<3, T> q, glm::vec<3, T> scale, T octaves, T cap, T fuzz, T strength, T footprint,
                           T& variance) {
  using V = glm::vec<3, T>;
  glm::vec<4, T> f = fbmdfiltered(q, octaves, T(2), T(0.5), footprint);
  T edge0 = glm::max(cap - glm::max(fuzz, T(0)), -fltMax<T>());
  T k = glm::clamp(strength, T(0), T(1));
  T rampSlope, slopeSquareMean;
  T value = woodRampFiltered(edge0, cap, f.x, woodSpread(f, footprint), rampSlope, slopeSquareMean);
  T slope = k * rampSlope;
  variance = woodRampVariance(k, rampSlope, slopeSquareMean, scale, V(f.y, f.z, f.w), octaves, footprint);
  return glm::vec<4, T>(value, slope * scale * V(f.y, f.z, f.w));
}

template <class T>
glm::vec<4, T> woodSlicesd(glm::vec<3, T> q, glm::vec<3, T> scale, T octaves, T cap, T fuzz, T strength) {
  T variance;
  return woodSlicesd(q, scale, octaves, cap, fuzz, strength, T(0), variance);
}

template <class T>
glm::vec<4, T> woodScratchesd(glm::vec<3, T> p, const WoodParams& w, T footprint, T& variance) {
  T fp = glm::min(glm::abs(footprint) * glm::abs(T(w.scratchFrequency)), fltMax<T>());
  glm::vec<4, T> s =
      woodSlicesd(woodScale(p, T(w.scratchFrequency), T(1)), glm::vec<3, T>(T(w.scratchFrequency)), T(w.scratchOctaves),
                  T(w.scratchCap), T(w.scratchFuzz), T(w.scratchStrength), fp, variance);
  return glm::vec<4, T>(glm::clamp(T(w.scratchStrength), T(0), T(1)) * s.x, s.y, s.z, s.w);
}

template <class T>
glm::vec<4, T> woodScratchesd(glm::vec<3, T> p, const WoodParams& w) {
  T variance;
  return woodScratchesd(p, w, T(0), variance);
}

template <class T>
glm::vec<4, T> woodVeinsd(glm::vec<3, T> p, const WoodParams& w, T footprint, T& variance) {
  using V = glm::vec<3, T>;
  V q = woodScale(p, T(w.veinFrequency), T(1)) * V(T(1), T(w.veinYScale), T(1));
  V scale(T(w.veinFrequency), T(w.veinFrequency) * T(w.veinYScale), T(w.veinFrequency));
  T fp = glm::min(glm::abs(footprint) * glm::abs(T(w.veinFrequency)) * glm::max(glm::abs(T(w.veinYScale)), T(1)),
                  fltMax<T>());
  glm::vec<4, T> s =
      woodSlicesd(q, scale, T(w.veinOctaves), T(w.veinCap), T(w.veinFuzz), T(w.veinStrength), fp, variance);
  T streaks = T(1) - s.x;
  return glm::vec<4, T>(glm::clamp(T(w.veinStrength), T(0), T(1)) * (T(1) - streaks), s.y, s.z, s.w);
}

template <class T>
glm::vec<4, T> woodVeinsd(glm::vec<3, T> p, const WoodParams& w) {
  T variance;
  return woodVeinsd(p, w, T(0), variance);
}

template <class T>
glm::vec<4, T> woodChipsd(glm::vec<3, T> p, const WoodParams& w, T footprint, T& variance) {
  T fp = glm::min(glm::abs(footprint) * glm::abs(T(w.chipFrequency)), fltMax<T>());
  glm::vec<4, T> s = woodSlicesd(woodScale(p, T(w.chipFrequency), T(1)), glm::vec<3, T>(T(w.chipFrequency)),
                                 T(w.chipOctaves), T(w.chipCap), T(w.chipFuzz), T(w.chipStrength), fp, variance);
  return glm::vec<4, T>(glm::clamp(T(w.chipStrength), T(0), T(1)) * s.x, s.y, s.z, s.w);
}

template <class T>
glm::vec<4, T> woodChipsd(glm::vec<3, T> p, const WoodParams& w) {
  T variance;
  return woodChipsd(p, w, T(0), variance);
}

// Each layer with the paper's look, the brush with woodd's lightness (see the GLSL).
template <class T>
glm::vec<4, T> woodBasedDefault(glm::vec<3, T> p) {
  return woodBased(p, woodDefaults());
}

template <class T>
glm::vec<4, T> woodBrushdDefault(glm::vec<3, T> p) {
  const WoodParams w = woodDefaults();
  return woodBrushd(p, w, woodBased(p, w));
}

template <class T>
glm::vec<4, T> woodScratchesdDefault(glm::vec<3, T> p) {
  return woodScratchesd(p, woodDefaults());
}

template <class T>
glm::vec<4, T> woodVeinsdDefault(glm::vec<3, T> p) {
  return woodVeinsd(p, woodDefaults());
}

template <class T>
glm::vec<4, T> woodChipsdDefault(glm::vec<3, T> p) {
  return woodChipsd(p, woodDefaults());
}

// The height and its gradient under a footprint, the albedo and the removed gradient variance
// (one pass; see the GLSL).
template <class T>
glm::vec<4, T> woodd(glm::vec<3, T> p, const WoodParams& w, T footprint, glm::vec<3, T>& albedo, T& variance) {
  using V = glm::vec<3, T>;
  const auto tail = [](const glm::vec<4, T>& v) { return V(v.y, v.z, v.w); };
  T height = T(0);
  V gradient(T(0));
  glm::vec<4, T> lightness(T(0.5), T(0), T(0), T(0));
  T removed = T(0);
  T v = T(0);
  if (w.baseEnabled > 0.5f) {
    T k = glm::clamp(T(w.baseHeight), T(-1), T(1));
    lightness = woodBased(p, w, footprint, v);
    height += k * lightness.x;
    gradient += k * tail(lightness);
    removed += k * k * v;
  }
  albedo = woodBaseColor(lightness.x, w);
  if (w.brushEnabled > 0.5f) {
    T k = glm::clamp(T(w.brushHeight), T(-1), T(1));
    glm::vec<4, T> brush = woodBrushd(p, w, lightness, footprint, v);
    albedo = woodBlend(albedo, woodColor<T>(w.darkColor), brush.x);
    height += k * brush.x;
    gradient += k * tail(brush);
    removed += k * k * v;
  }
  if (w.scratchEnabled > 0.5f) {
    T k = glm::clamp(T(w.scratchHeight), T(-1), T(1));
    glm::vec<4, T> scratches = woodScratchesd(p, w, footprint, v);
    albedo = woodBlend(albedo, woodColor<T>(w.scratchColor), scratches.x);
    height += k * scratches.x;
    gradient += k * tail(scratches);
    removed += k * k * v;
  }
  if (w.veinEnabled > 0.5f) {
    T k = glm::clamp(T(w.veinHeight), T(-1), T(1));
    glm::vec<4, T> veins = woodVeinsd(p, w, footprint, v);
    albedo = woodBlend(albedo, woodColor<T>(w.veinColor), veins.x);
    height += k * veins.x;
    gradient += k * tail(veins);
    removed += k * k * v;
  }
  if (w.chipEnabled > 0.5f) {
    T k = glm::clamp(T(w.chipHeight), T(-1), T(1));
    glm::vec<4, T> chips = woodChipsd(p, w, footprint, v);
    albedo = woodBlend(albedo, woodColor<T>(w.chipColor), chips.x);
    height += k * chips.x;
    gradient += k * tail(chips);
    removed += k * k * v;
  }
  albedo = glm::clamp(albedo, T(0), T(1));
  T norm = woodHeightNorm<T>(w);
  if (norm > T(1)) {
    height = height / norm;
    gradient = gradient / norm;
    removed = removed / (norm * norm);
  }
  bool clamped = !(height > T(-1) && height < T(1));
  variance = clamped ? T(0) : glm::min(removed, fltMax<T>());
  return glm::vec<4, T>(glm::clamp(height, T(-1), T(1)), clamped ? V(T(0)) : gradient);
}

template <class T>
glm::vec<4, T> woodd(glm::vec<3, T> p, const WoodParams& w, glm::vec<3, T>& albedo) {
  T variance;
  return woodd(p, w, T(0), albedo, variance);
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
