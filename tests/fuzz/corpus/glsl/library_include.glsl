band
float(float,float)
#include "criminowl/math/constants.glsl"
float band(float x, float w) { return step(abs(x), w) * PI; }
