f

float f(float x) { return x; }
vec2 f(vec2 x) { return x * 2.0; }
