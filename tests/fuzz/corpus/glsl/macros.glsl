g

#define T float
#ifdef T
T g(const in T x) { return x; }
#endif
