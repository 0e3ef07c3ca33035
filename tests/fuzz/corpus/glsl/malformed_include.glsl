g

#include <criminowl/math/constants.glsl>
float g(float x) { return x; }
