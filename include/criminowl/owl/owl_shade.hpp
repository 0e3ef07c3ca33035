// The C++ twin of glsl/criminowl/owl/owl_shade.glsl: the owl's shading, the same functions, names and order of
// operations, templates on the scalar (read the GLSL file's comment for the formulas and their
// references). cpu_reference/shade.hpp shades a G-buffer pixel with these in double.
#pragma once

#include <cmath>

#include "criminowl/scalar.hpp"

#include "criminowl/math/safenormalize.hpp"

namespace criminowl::owl {

template <class T>
glm::vec<3, T> owlBumpedNormal(const glm::vec<3, T>& restNormal, const glm::vec<3, T>& normal,
                               const glm::vec<3, T>& gradient, T bump) {
  const glm::vec<3, T> surfaceGradient = gradient - glm::dot(gradient, restNormal) * restNormal;
  const glm::vec<3, T> bumped = safenormalize(restNormal - bump * surfaceGradient);
  const T c = glm::dot(restNormal, normal);
  if (c <= T(-0.9999)) return safenormalize(normal - bump * (gradient - glm::dot(gradient, normal) * normal));
  const glm::vec<3, T> axis = glm::cross(restNormal, normal);
  return safenormalize(bumped * c + glm::cross(axis, bumped) + axis * (glm::dot(axis, bumped) / (T(1) + c)));
}

template <class T>
T owlGroove(T displacement, T depth) {
  return depth > T(0) ? glm::clamp(-displacement / depth, T(0), T(1)) : T(0);
}

template <class T>
T owlRoughness(T paint, T chip, T height) {
  return glm::clamp(glm::mix(paint, chip, glm::clamp(T(-4) * height, T(0), T(1))), T(0), T(1));
}

template <class T>
T owlAmbientOcclusion(T ao, T strength) {
  return glm::mix(T(1), glm::clamp(ao, T(0), T(1)), glm::clamp(strength, T(0), T(1)));
}

template <class T>
glm::vec<3, T> owlEnvDirection(const glm::vec<3, T>& d, T radians) {
  const T c = std::cos(radians), s = std::sin(radians);
  return {c * d.x - s * d.z, d.y, s * d.x + c * d.z};
}

template <class T>
T owlSpecularLod(T roughness, T mips) {
  return glm::clamp(roughness, T(0), T(1)) * glm::max(mips - T(1), T(0));
}

template <class T>
glm::vec<3, T> owlShade(const glm::vec<3, T>& albedo, T metallic, T specular, const glm::vec<3, T>& irradiance,
                        const glm::vec<3, T>& prefiltered, const glm::vec<2, T>& brdf, T ao) {
  using V = glm::vec<3, T>;
  const T m = glm::clamp(metallic, T(0), T(1));
  const V f0 = glm::mix(V(T(0.08) * glm::clamp(specular, T(0), T(1))), albedo, m);
  const V specularAlbedo = f0 * brdf.x + brdf.y;
  const V diffuse = albedo * (T(1) - m) * glm::max(V(T(1)) - specularAlbedo, V(T(0))) * irradiance;
  return ao * (diffuse + prefiltered * specularAlbedo);
}

}  // namespace criminowl::owl
