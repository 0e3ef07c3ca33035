g

#include "user.glsl"
float g(float x) { return x; }
