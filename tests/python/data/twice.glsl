// One name, two overloads: the signature picks one.
float twice(float x) {
  return 2.0 * x;
}

vec2 twice(vec2 v) {
  return v + v + vec2(0.0, 1.0);
}
