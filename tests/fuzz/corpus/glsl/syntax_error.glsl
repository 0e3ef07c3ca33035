g

float g(float x) { return x +; }
