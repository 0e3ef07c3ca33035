// Includes a file that is nowhere.
#include "criminowl/no_such_topic/no_such_file.glsl"

float lost(float x) {
  return x;
}
