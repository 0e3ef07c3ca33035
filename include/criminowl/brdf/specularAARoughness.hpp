// specularAARoughness (C++ twin): the roughness widened by the normals a pixel averages.
// GLSL and doc block: glsl/criminowl/brdf/specularAARoughness.glsl
// use: T specularAARoughness(T roughness, glm::vec<3, T> dndx, glm::vec<3, T> dndy, T slopeVariance)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"

namespace criminowl {

constexpr float kSpecularAAPixelVariance = 1.0f / 12.0f;
constexpr float kSpecularAAMaxKernel = 0.18f;

template <class T>
T specularAARoughness(T roughness, glm::vec<3, T> dndx, glm::vec<3, T> dndy, T slopeVariance) {
  T r = glm::clamp(roughness, T(0), T(1));
  T a2 = r * r * (r * r);
  T dx = glm::min(glm::dot(dndx, dndx), fltMax<T>());
  T dy = glm::min(glm::dot(dndy, dndy), fltMax<T>());
  T sigma2 = T(kSpecularAAPixelVariance) * glm::min(dx + dy, fltMax<T>());
  T v = glm::min(glm::max(sigma2, T(0)) + glm::max(slopeVariance, T(0)), fltMax<T>());
  T kernel = glm::min(T(2) * v, T(kSpecularAAMaxKernel));
  T filtered = glm::clamp(a2 + kernel, T(0), T(1));
  return glm::sqrt(glm::sqrt(filtered));
}

}  // namespace criminowl
