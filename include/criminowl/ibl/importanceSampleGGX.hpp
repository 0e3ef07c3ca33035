// importanceSampleGGX (C++ twin): GGX importance sampling of h, its pdf and the tangent frame.
// GLSL and doc block: glsl/criminowl/ibl/importanceSampleGGX.glsl
// use: glm::vec<3, T> importanceSampleGGX(glm::vec<2, T> Xi, T roughness);
//      T pdfGGX(T NoH, T VoH, T roughness);
//      glm::vec<3, T> tangentToWorld(glm::vec<3, T> v, glm::vec<3, T> N)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/brdf/D_GGX_Perceptual.hpp"
#include "criminowl/math/constants.hpp"
#include "criminowl/math/safenormalize.hpp"

namespace criminowl {

template <class T>
glm::vec<3, T> importanceSampleGGX(glm::vec<2, T> Xi, T roughness) {
  const glm::vec<2, T> xi = glm::clamp(Xi, T(0), T(1));
  const T r = glm::clamp(roughness, T(0), T(1));
  const T a = glm::max(r * r, T(kGGXMinAlpha));
  const T a2 = a * a;
  const T d = (T(1) - xi.y) + a2 * xi.y;
  if (!(d >= fltMin<T>())) return glm::vec<3, T>(T(0), T(0), T(1));
  const T cosTheta = glm::sqrt((T(1) - xi.y) / d);
  const T sinTheta = glm::sqrt(a2 * xi.y / d);
  const T phi = T(kTwoPi) * xi.x;
  return glm::vec<3, T>(sinTheta * glm::cos(phi), sinTheta * glm::sin(phi), cosTheta);
}

template <class T>
T pdfGGX(T NoH, T VoH, T roughness) {
  const T nh = glm::clamp(NoH, T(0), T(1));
  const T vh = glm::max(VoH, fltMin<T>());
  return glm::min(D_GGX_Perceptual(nh, roughness) * (nh / (T(4) * vh)), fltMax<T>());
}

template <class T>
glm::vec<3, T> tangentToWorld(glm::vec<3, T> v, glm::vec<3, T> N) {
  glm::vec<3, T> t = safenormalize(v);
  if (t == glm::vec<3, T>(0)) t = glm::vec<3, T>(0, 0, 1);  // no direction: +Z (see guards)
  glm::vec<3, T> n = safenormalize(N);
  if (n == glm::vec<3, T>(0)) n = glm::vec<3, T>(0, 0, 1);  // no direction: +Z (see guards)
  const T s = n.z >= T(0) ? T(1) : T(-1);
  const T a = T(-1) / (s + n.z);
  const T b = n.x * n.y * a;
  const glm::vec<3, T> tangent(T(1) + s * n.x * n.x * a, s * b, -s * n.x);
  const glm::vec<3, T> bitangent(b, s + n.y * n.y * a, -n.y);
  return safenormalize(t.x * tangent + t.y * bitangent + t.z * n);
}

}  // namespace criminowl
