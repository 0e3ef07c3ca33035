// linearToSrgb (C++ twin): the sRGB transfer function both ways.
// GLSL and doc block: glsl/criminowl/color/linearToSrgb.glsl
// use: glm::vec<3, T> linearToSrgb(glm::vec<3, T> c); glm::vec<3, T> srgbToLinear(glm::vec<3, T> c)
#pragma once

#include "criminowl/scalar.hpp"

namespace criminowl {

// IEC 61966-2-1's thresholds (float constants: both precisions take the same piece for the same
// float input): on the linear side and on the encoded side.
constexpr float kSrgbLinearThreshold = 0.0031308f;
constexpr float kSrgbEncodedThreshold = 0.04045f;
// 1 / 2.4 (a double, like kPi: T(kSrgbInverseGamma) is the nearest float for float).
constexpr double kSrgbInverseGamma = 0.416666666666666667;

template <class T>
glm::vec<3, T> linearToSrgb(glm::vec<3, T> c) {
  using V = glm::vec<3, T>;
  c = glm::clamp(c, V(0), V(1));
  const V linearPiece = T(12.92) * c;
  const V p = glm::pow(c, V(T(kSrgbInverseGamma)));
  const V powerPiece = p + T(0.055) * (p - T(1));
  return glm::clamp(glm::mix(powerPiece, linearPiece, glm::lessThanEqual(c, V(T(kSrgbLinearThreshold)))), V(0), V(1));
}

template <class T>
glm::vec<3, T> srgbToLinear(glm::vec<3, T> c) {
  using V = glm::vec<3, T>;
  c = glm::clamp(c, V(0), V(1));
  const V linearPiece = c / T(12.92);
  const V powerPiece = glm::pow((c + T(0.055)) / T(1.055), V(T(2.4)));
  return glm::clamp(glm::mix(powerPiece, linearPiece, glm::lessThanEqual(c, V(T(kSrgbEncodedThreshold)))), V(0), V(1));
}

}  // namespace criminowl
