// A user's shader function, tested with criminowl from its GLSL alone (README, "Testing your own
// shader function"): the windowed inverse-square falloff of a point light, Karis 2013, "Real
// Shading in Unreal Engine 4", SIGGRAPH course notes, equation 9:
//   falloff = saturate(1 - (d / radius)^4)^2 / (d^2 + 1)
// It includes a file of criminowl's GLSL library, as a user's function may.
#include "criminowl/math/constants.glsl"

float falloff(float d, float radius) {
  float x = d / max(radius, kFltMin);
  float x2 = x * x;
  float w = clamp(1.0 - x2 * x2, 0.0, 1.0);
  return w * w / (d * d + 1.0);
}
