falloff

#version 450
float falloff(float x, float k) { return exp(-k * x); }
