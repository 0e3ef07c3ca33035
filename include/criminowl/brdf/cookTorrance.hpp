// cookTorrance (C++ twin): the Cook-Torrance BRDF times NoL, with a Lambertian diffuse term.
// GLSL and doc block: glsl/criminowl/brdf/cookTorrance.glsl
// use: glm::vec<3, T> cookTorrance(glm::vec<3, T> n, glm::vec<3, T> v, glm::vec<3, T> l,
//        glm::vec<3, T> albedo, T roughness, T metallic)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/brdf/D_GGX_Perceptual.hpp"
#include "criminowl/brdf/F_Schlick.hpp"
#include "criminowl/brdf/G_Smith.hpp"
#include "criminowl/math/constants.hpp"
#include "criminowl/math/safenormalize.hpp"

namespace criminowl {

template <class T>
glm::vec<3, T> cookTorrance(glm::vec<3, T> n, glm::vec<3, T> v, glm::vec<3, T> l, glm::vec<3, T> albedo, T roughness,
                            T metallic) {
  using V3 = glm::vec<3, T>;
  n = safenormalize(n);
  v = safenormalize(v);
  l = safenormalize(l);
  T NoV = glm::dot(n, v);
  T NoL = glm::dot(n, l);
  if (!(NoV > T(0)) || !(NoL > T(0))) return V3(0);
  const V3 h = safenormalize(v + l);
  const T NoH = glm::dot(n, h);
  const T VoH = glm::dot(v, h);
  NoV = glm::min(NoV, T(1));
  NoL = glm::min(NoL, T(1));
  const T r = glm::clamp(roughness, T(0), T(1));
  const T m = glm::clamp(metallic, T(0), T(1));
  const V3 a = glm::clamp(albedo, V3(0), V3(1));
  const V3 F0 = V3(T(0.04)) * (T(1) - m) + a * m;
  const T D = D_GGX_Perceptual(NoH, r);
  const T G = G_Smith(NoV, NoL, k_SchlickGGXDirect(r));
  const V3 F = F_Schlick(F0, VoH);
  const V3 kd = (T(1) - F) * (T(1) - m);
  const V3 specular = F * (D * G / glm::max(T(4) * NoV * NoL, fltMin<T>()));
  return (kd * a / T(kPi) + specular) * NoL;
}

}  // namespace criminowl
