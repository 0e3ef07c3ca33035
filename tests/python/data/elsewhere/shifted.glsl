// Its include is found through include_dirs (tests/python/data/include).
#include "mine/offset.glsl"

float shifted(float x) {
  return x + kOffset;
}
