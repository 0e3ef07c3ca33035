g

#line 7 3
float g(float x) { return y; }
