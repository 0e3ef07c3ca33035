g

float g(float x, out float y) { y = x; return x; }
