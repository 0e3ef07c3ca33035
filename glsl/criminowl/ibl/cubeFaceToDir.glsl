/*
name: cubeFaceToDir, dirToCubeFace, cubeTexelSolidAngle
description: GL's cube map convention both ways, and the solid angle of a cube texel. Faces are
  numbered as GL_TEXTURE_CUBE_MAP_POSITIVE_X + face: 0 +X, 1 -X, 2 +Y, 3 -Y, 4 +Z, 5 -Z; (s, t) in
  [0, 1]^2 with t along the rows as uploaded (row 0 at t = 0). dirToCubeFace returns (face, s, t)
  with the face as a float; cubeFaceToDir the unit direction through (s, t) of a face;
  cubeTexelSolidAngle the exact solid angle of the texel of a size x size face whose centre is uv.
use: vec3 cubeFaceToDir(int face, vec2 uv); vec3 dirToCubeFace(vec3 dir);
  float cubeTexelSolidAngle(vec2 uv, float size)
reference: OpenGL 4.5 core specification, section 8.13 (Cube Map Texture Selection), Table 8.19:
  +X: (sc, tc, ma) = (-rz, -ry, rx); -X: (rz, -ry, rx); +Y: (rx, rz, ry); -Y: (rx, -rz, ry);
  +Z: (rx, -ry, rz); -Z: (-rx, -ry, rz); s = (sc / |ma| + 1) / 2, t = (tc / |ma| + 1) / 2.
  The texel solid angle: the area element of the face plane at distance 1, dA / (1 + x^2 + y^2)^1.5,
  integrates to A(x, y) = atan(x y / sqrt(1 + x^2 + y^2)), so a texel [x0, x1] x [y0, y1] subtends
  A(x1, y1) - A(x0, y1) - A(x1, y0) + A(x0, y0) (x, y = 2 s - 1, 2 t - 1; Girard's theorem on the
  spherical rectangle; the same as Driscoll 2012, "Cubemap Texel Solid Angle").
guards:
  - ties in |rx|, |ry|, |rz| (the spec leaves them to the implementation): x wins, then y.
  - |ma| below FLT_MIN (zero or denormal dir; sc / ma would be 0 / 0): |ma| is raised to FLT_MIN,
    so s = t = 0.5; s and t are clamped to [0, 1].
  - face outside [0, 5] is clamped; uv is clamped to [0, 1]^2; size below 1 is taken as 1 (a texel
    of 2 / size would exceed the face).
tolerance: cubeFaceToDir abs 1e-6 (a normalisation of components at most 1); dirToCubeFace abs 1e-6
  on s and t (2.5 ULP division, results in [0, 1]), the face exact; cubeTexelSolidAngle abs 3e-5
  (four atan terms of up to 1 cancel down to the texel's 4 / size^2; GLSL leaves atan's precision
  open and llvmpipe's is 7e-6 relative, so the error is absolute, 4 * 7e-6; a CPU's is 3e-7). The
  pipeline divides sums of these by sums of these, where the errors largely cancel.
envelope: cubeTexelSolidAngle is tighter than the envelope under atan's 4096 ULP (the Vulkan
  environment's; GLSL leaves atan open), which is all of its width; so it is a claim about llvmpipe
  and lavapipe, not about GLSL; `--tolerance derived` holds any conforming GPU (docs/derived.md,
  datasheet.csv's envelope_over_hand).
*/
#ifndef FNC_CUBEFACETODIR
#define FNC_CUBEFACETODIR

#include "criminowl/math/constants.glsl"

vec3 cubeFaceToDir(int face, vec2 uv) {
  vec2 st = clamp(uv, 0.0, 1.0) * 2.0 - 1.0;
  int f = clamp(face, 0, 5);
  vec3 d;
  if (f == 0) d = vec3(1.0, -st.y, -st.x);
  else if (f == 1) d = vec3(-1.0, -st.y, st.x);
  else if (f == 2) d = vec3(st.x, 1.0, st.y);
  else if (f == 3) d = vec3(st.x, -1.0, -st.y);
  else if (f == 4) d = vec3(st.x, -st.y, 1.0);
  else d = vec3(-st.x, -st.y, -1.0);
  return d * inversesqrt(dot(d, d));
}

vec3 dirToCubeFace(vec3 dir) {
  vec3 a = abs(dir);
  float face;
  float sc;
  float tc;
  float ma;
  if (a.x >= a.y && a.x >= a.z) {
    face = dir.x >= 0.0 ? 0.0 : 1.0;
    sc = dir.x >= 0.0 ? -dir.z : dir.z;
    tc = -dir.y;
    ma = a.x;
  } else if (a.y >= a.z) {
    face = dir.y >= 0.0 ? 2.0 : 3.0;
    sc = dir.x;
    tc = dir.y >= 0.0 ? dir.z : -dir.z;
    ma = a.y;
  } else {
    face = dir.z >= 0.0 ? 4.0 : 5.0;
    sc = dir.z >= 0.0 ? dir.x : -dir.x;
    tc = -dir.y;
    ma = a.z;
  }
  float m = max(ma, kFltMin);
  vec2 st = clamp((vec2(sc, tc) / m + 1.0) * 0.5, 0.0, 1.0);
  return vec3(face, st);
}

// A(x, y) of the doc block: the solid angle of the face-plane rectangle [0, x] x [0, y].
float cubeAreaElement(float x, float y) {
  return atan(x * y, sqrt(x * x + y * y + 1.0));
}

float cubeTexelSolidAngle(vec2 uv, float size) {
  float w = max(size, 1.0);
  vec2 c = clamp(uv, 0.0, 1.0) * 2.0 - 1.0;
  float h = 1.0 / w;
  float x0 = c.x - h;
  float x1 = c.x + h;
  float y0 = c.y - h;
  float y1 = c.y + h;
  float area = cubeAreaElement(x1, y1) - cubeAreaElement(x0, y1) - cubeAreaElement(x1, y0) + cubeAreaElement(x0, y0);
  return max(area, 0.0);
}

#endif
