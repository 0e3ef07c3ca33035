// A vector argument and a vector result: p scaled by s, component by component.
vec3 scale(vec3 p, float s) {
  return p * s;
}
