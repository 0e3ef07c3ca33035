// Calls a function of criminowl's GLSL library: the distance from p to the circle of radius r.
#include "criminowl/math/safelength.glsl"

float ring(vec2 p, float r) {
  return abs(safelength(p) - r);
}
