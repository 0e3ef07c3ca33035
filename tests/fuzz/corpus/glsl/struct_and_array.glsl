g

struct S { float a; };
float g(S s, float v[2]) { return s.a + v[0]; }
uint h(uvec3 u, int i) { return u.x + uint(i); }
