// cubeFaceToDir (C++ twin): GL's cube map convention both ways and a cube texel's solid angle.
// GLSL and doc block: glsl/criminowl/ibl/cubeFaceToDir.glsl
// use: glm::vec<3, T> cubeFaceToDir(int face, glm::vec<2, T> uv);
//      glm::vec<3, T> dirToCubeFace(glm::vec<3, T> dir);
//      T cubeTexelSolidAngle(glm::vec<2, T> uv, T size)
#pragma once

#include "criminowl/scalar.hpp"

#include "criminowl/math/constants.hpp"

namespace criminowl {

template <class T>
glm::vec<3, T> cubeFaceToDir(int face, glm::vec<2, T> uv) {
  const glm::vec<2, T> st = glm::clamp(uv, T(0), T(1)) * T(2) - T(1);
  const int f = glm::clamp(face, 0, 5);
  glm::vec<3, T> d;
  if (f == 0)
    d = glm::vec<3, T>(T(1), -st.y, -st.x);
  else if (f == 1)
    d = glm::vec<3, T>(T(-1), -st.y, st.x);
  else if (f == 2)
    d = glm::vec<3, T>(st.x, T(1), st.y);
  else if (f == 3)
    d = glm::vec<3, T>(st.x, T(-1), -st.y);
  else if (f == 4)
    d = glm::vec<3, T>(st.x, -st.y, T(1));
  else
    d = glm::vec<3, T>(-st.x, -st.y, T(-1));
  return d * glm::inversesqrt(glm::dot(d, d));
}

template <class T>
glm::vec<3, T> dirToCubeFace(glm::vec<3, T> dir) {
  const glm::vec<3, T> a = glm::abs(dir);
  T face, sc, tc, ma;
  if (a.x >= a.y && a.x >= a.z) {
    face = dir.x >= T(0) ? T(0) : T(1);
    sc = dir.x >= T(0) ? -dir.z : dir.z;
    tc = -dir.y;
    ma = a.x;
  } else if (a.y >= a.z) {
    face = dir.y >= T(0) ? T(2) : T(3);
    sc = dir.x;
    tc = dir.y >= T(0) ? dir.z : -dir.z;
    ma = a.y;
  } else {
    face = dir.z >= T(0) ? T(4) : T(5);
    sc = dir.z >= T(0) ? dir.x : -dir.x;
    tc = -dir.y;
    ma = a.z;
  }
  const T m = glm::max(ma, fltMin<T>());
  const glm::vec<2, T> st = glm::clamp((glm::vec<2, T>(sc, tc) / m + T(1)) * T(0.5), T(0), T(1));
  return glm::vec<3, T>(face, st.x, st.y);
}

// A(x, y) of the doc block: the solid angle of the face-plane rectangle [0, x] x [0, y].
template <class T>
T cubeAreaElement(T x, T y) {
  return glm::atan(x * y, glm::sqrt(x * x + y * y + T(1)));
}

template <class T>
T cubeTexelSolidAngle(glm::vec<2, T> uv, T size) {
  const T w = glm::max(size, T(1));
  const glm::vec<2, T> c = glm::clamp(uv, T(0), T(1)) * T(2) - T(1);
  const T h = T(1) / w;
  const T x0 = c.x - h, x1 = c.x + h, y0 = c.y - h, y1 = c.y + h;
  const T area = cubeAreaElement(x1, y1) - cubeAreaElement(x0, y1) - cubeAreaElement(x1, y0) + cubeAreaElement(x0, y0);
  return glm::max(area, T(0));
}

}  // namespace criminowl
