// gradientnoised (C++ twin): gradientnoise with its analytic gradient, vec4(n, grad n).
// GLSL and doc block: glsl/criminowl/noise/gradientnoised.glsl
// use: glm::vec<4, T> gradientnoised(glm::vec<3, T> p)
//
// The value is gradientnoise's bit for bit: the same per-axis cell, fade and hash
// (detail::gradientnoiseAxis), the same corner values (detail::gradientnoiseCorner) and the same blend
// (detail::gradientnoiseBlend).
#pragma once

#include <cstdint>

#include "criminowl/scalar.hpp"

#include "criminowl/noise/gradientnoise.hpp"
#include "criminowl/noise/pcg3d.hpp"

namespace criminowl {

// The cube-edge gradient of gradientnoiseGrad as a vector: su on axis iu, sv on axis iv.
template <class T>
glm::vec<3, T> gradientnoiseGradVector(uint32_t h) {
  uint32_t g = h >> 28u;
  uint32_t iu = detail::gradientnoiseAxisU(g);
  uint32_t iv = detail::gradientnoiseAxisV(g);
  glm::vec<3, T> v(T(0));
  v[int(iu)] = T(1) - T(2) * T(g & 1u);
  v[int(iv)] = T(1) - T(g & 2u);
  return v;
}

template <class T>
glm::vec<4, T> gradientnoised(glm::vec<3, T> p) {
  using V = glm::vec<3, T>;
  using Ops = detail::GradientnoiseScalarOps<false>;
  using Hash = detail::Pcg3dCellHash;
  const auto x = detail::gradientnoiseAxis<Ops, Hash, 0>(p.x);
  const auto y = detail::gradientnoiseAxis<Ops, Hash, 1>(p.y);
  const auto z = detail::gradientnoiseAxis<Ops, Hash, 2>(p.z);
  const uint32_t h000 = Hash::corner(x.h0, y.h0, z.h0), h100 = Hash::corner(x.h1, y.h0, z.h0);
  const uint32_t h010 = Hash::corner(x.h0, y.h1, z.h0), h110 = Hash::corner(x.h1, y.h1, z.h0);
  const uint32_t h001 = Hash::corner(x.h0, y.h0, z.h1), h101 = Hash::corner(x.h1, y.h0, z.h1);
  const uint32_t h011 = Hash::corner(x.h0, y.h1, z.h1), h111 = Hash::corner(x.h1, y.h1, z.h1);
  // The corner values as gradientnoise's scalar path computes them (exact negations of d).
  const T d[12] = {x.f, y.f, z.f, x.g, y.g, z.g, -x.f, -y.f, -z.f, -x.g, -y.g, -z.g};
  auto corner = [&](uint32_t h, uint32_t k) {
    return detail::gradientnoiseCorner(d, (h >> 28u) * 4u, detail::gradientnoisePick(k, false),
                                       detail::gradientnoisePick(k, true));
  };
  T n000 = corner(h000, 0), n100 = corner(h100, 1), n010 = corner(h010, 2), n110 = corner(h110, 3);
  T n001 = corner(h001, 4), n101 = corner(h101, 5), n011 = corner(h011, 6), n111 = corner(h111, 7);
  T value = detail::gradientnoiseBlend(x, y, z, n000, n100, n010, n110, n001, n101, n011, n111);
  V ds = T(30) * (V(x.f, y.f, z.f) * V(x.f, y.f, z.f)) * (V(x.g, y.g, z.g) * V(x.g, y.g, z.g));
  T x00 = n000 + x.s * (n100 - n000);
  T x10 = n010 + x.s * (n110 - n010);
  T x01 = n001 + x.s * (n101 - n001);
  T x11 = n011 + x.s * (n111 - n011);
  T y0 = x00 + y.s * (x10 - x00);
  T y1 = x01 + y.s * (x11 - x01);
  V g000 = gradientnoiseGradVector<T>(h000), g100 = gradientnoiseGradVector<T>(h100);
  V g010 = gradientnoiseGradVector<T>(h010), g110 = gradientnoiseGradVector<T>(h110);
  V g001 = gradientnoiseGradVector<T>(h001), g101 = gradientnoiseGradVector<T>(h101);
  V g011 = gradientnoiseGradVector<T>(h011), g111 = gradientnoiseGradVector<T>(h111);
  V dx00 = g000 + x.s * (g100 - g000) + V(ds.x * (n100 - n000), T(0), T(0));
  V dx10 = g010 + x.s * (g110 - g010) + V(ds.x * (n110 - n010), T(0), T(0));
  V dx01 = g001 + x.s * (g101 - g001) + V(ds.x * (n101 - n001), T(0), T(0));
  V dx11 = g011 + x.s * (g111 - g011) + V(ds.x * (n111 - n011), T(0), T(0));
  V dy0 = dx00 + y.s * (dx10 - dx00) + V(T(0), ds.y * (x10 - x00), T(0));
  V dy1 = dx01 + y.s * (dx11 - dx01) + V(T(0), ds.y * (x11 - x01), T(0));
  V gradient = T(kNoiseScale) * (dy0 + z.s * (dy1 - dy0) + V(T(0), T(0), ds.z * (y1 - y0)));
  return glm::vec<4, T>(value, gradient);
}

}  // namespace criminowl
