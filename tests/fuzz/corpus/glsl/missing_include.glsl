g

#include "nowhere/none.glsl"
float g(float x) { return x; }
