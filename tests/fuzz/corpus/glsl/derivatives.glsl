g

float g(float x) { return fwidth(x); }
