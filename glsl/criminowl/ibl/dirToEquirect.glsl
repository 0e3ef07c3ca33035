/*
name: dirToEquirect, equirectToDir
description: the equirectangular (latitude-longitude) mapping between a direction and texture
  coordinates, +Y up, the convention of harness/gpu/environment.hpp: u = 0.5 + phi / (2 pi) with
  phi = atan(x, -z) the longitude (u = 0.5, the image centre, looks along -Z, u = 0.75 along +X,
  u = 0 and 1 along +Z), v = theta / pi with theta the angle from +Y (v = 0 is the top row of the
  image, +Y; v = 1 the bottom, -Y).
use: vec2 dirToEquirect(vec3 dir); vec3 equirectToDir(vec2 uv)
reference: Blinn & Newell 1976, "Texture and Reflection in Computer Generated Images" (the
  latitude-longitude map); spherical coordinates x = sin(theta) sin(phi), y = cos(theta),
  z = -sin(theta) cos(phi). theta = atan(sqrt(x^2 + z^2), y) rather than acos(y): acos is
  ill-conditioned at the poles (a 1e-7 error in y near 1 moves theta by 4.5e-4).
guards:
  - dir of any finite length goes through safenormalize; the zero vector (no direction) is taken as +Z; at the poles
    x = z = 0, where atan(0, 0) is undefined (GLSL 4.50 section 8.1), phi is taken as 0.
  - uv outside [0, 1]: u wraps (fract: longitude is periodic), v is clamped to [0, 1]; sin and cos
    therefore only see angles within [-pi, pi].
tolerance: dirToEquirect abs 1e-5 (atan: not bounded by GLSL 4.50 section 4.7.1; llvmpipe's is
  7e-6 relative, over 2 pi and pi of results below 1, plus safenormalize's 1e-6); equirectToDir
  abs 2e-6 (sin and cos of angles within [-pi, pi], products of values at most 1).
envelope: dirToEquirect is tighter than the envelope under atan's 4096 ULP (the Vulkan
  environment's; GLSL leaves atan open), and equirectToDir than the one under sin and cos's 2^-11;
  so both are a claim about llvmpipe and lavapipe, not about GLSL; `--tolerance derived` holds any
  conforming GPU (docs/derived.md, datasheet.csv's envelope_over_hand).
*/
#ifndef FNC_DIRTOEQUIRECT
#define FNC_DIRTOEQUIRECT

#include "criminowl/math/constants.glsl"
#include "criminowl/math/safenormalize.glsl"

vec2 dirToEquirect(vec3 dir) {
  vec3 d = safenormalize(dir);
  if (d == vec3(0.0)) d = vec3(0.0, 0.0, 1.0);  // no direction: +Z (see guards)
  float rxz = length(d.xz);
  float phi = (abs(d.x) >= kFltMin || abs(d.z) >= kFltMin) ? atan(d.x, -d.z) : 0.0;
  float theta = atan(rxz, d.y);
  return clamp(vec2(0.5 + phi / kTwoPi, theta / kPi), 0.0, 1.0);
}

vec3 equirectToDir(vec2 uv) {
  float u = fract(uv.x);
  float v = clamp(uv.y, 0.0, 1.0);
  float phi = (u - 0.5) * kTwoPi;
  float theta = v * kPi;
  float s = sin(theta);
  return vec3(s * sin(phi), cos(theta), -s * cos(phi));
}

#endif
