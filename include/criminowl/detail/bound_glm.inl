// GLM's vector functions on one bound scalar type, CRIMINOWL_BOUND_T (criminowl/bound.hpp
// includes this once for bound::Interval and once for bound::Affine): each scalar function
// component-wise, and the geometric ones by the GLSL specification's equations. No include guard:
// it is meant to be included once per type.
namespace glm {
#define CRIMINOWL_BOUND_UNARY(NAME)                                          \
  template <length_t L, qualifier Q>                                         \
  vec<L, CRIMINOWL_BOUND_T, Q> NAME(vec<L, CRIMINOWL_BOUND_T, Q> const& x) { \
    vec<L, CRIMINOWL_BOUND_T, Q> r;                                          \
    for (length_t i = 0; i < L; ++i) r[i] = criminowl::bound::NAME(x[i]);    \
    return r;                                                                \
  }
CRIMINOWL_BOUND_UNARY(abs)
CRIMINOWL_BOUND_UNARY(acos)
CRIMINOWL_BOUND_UNARY(asin)
CRIMINOWL_BOUND_UNARY(atan)
CRIMINOWL_BOUND_UNARY(ceil)
CRIMINOWL_BOUND_UNARY(cos)
CRIMINOWL_BOUND_UNARY(exp)
CRIMINOWL_BOUND_UNARY(exp2)
CRIMINOWL_BOUND_UNARY(floor)
CRIMINOWL_BOUND_UNARY(fract)
CRIMINOWL_BOUND_UNARY(inversesqrt)
CRIMINOWL_BOUND_UNARY(log)
CRIMINOWL_BOUND_UNARY(log2)
CRIMINOWL_BOUND_UNARY(round)
CRIMINOWL_BOUND_UNARY(sign)
CRIMINOWL_BOUND_UNARY(sin)
CRIMINOWL_BOUND_UNARY(sqrt)
CRIMINOWL_BOUND_UNARY(tan)
CRIMINOWL_BOUND_UNARY(trunc)
#undef CRIMINOWL_BOUND_UNARY

// Binary and ternary: vector-vector, and vector-scalar where GLSL has that overload.
#define CRIMINOWL_BOUND_BINARY(NAME)                                                                                \
  template <length_t L, qualifier Q>                                                                                \
  vec<L, CRIMINOWL_BOUND_T, Q> NAME(vec<L, CRIMINOWL_BOUND_T, Q> const& x, vec<L, CRIMINOWL_BOUND_T, Q> const& y) { \
    vec<L, CRIMINOWL_BOUND_T, Q> r;                                                                                 \
    for (length_t i = 0; i < L; ++i) r[i] = criminowl::bound::NAME(x[i], y[i]);                                     \
    return r;                                                                                                       \
  }                                                                                                                 \
  template <length_t L, qualifier Q>                                                                                \
  vec<L, CRIMINOWL_BOUND_T, Q> NAME(vec<L, CRIMINOWL_BOUND_T, Q> const& x, CRIMINOWL_BOUND_T const& y) {            \
    vec<L, CRIMINOWL_BOUND_T, Q> r;                                                                                 \
    for (length_t i = 0; i < L; ++i) r[i] = criminowl::bound::NAME(x[i], y);                                        \
    return r;                                                                                                       \
  }
CRIMINOWL_BOUND_BINARY(min)
CRIMINOWL_BOUND_BINARY(max)
CRIMINOWL_BOUND_BINARY(mod)
CRIMINOWL_BOUND_BINARY(pow)
CRIMINOWL_BOUND_BINARY(atan)
#undef CRIMINOWL_BOUND_BINARY

template <length_t L, qualifier Q>
vec<L, CRIMINOWL_BOUND_T, Q> step(CRIMINOWL_BOUND_T const& edge, vec<L, CRIMINOWL_BOUND_T, Q> const& x) {
  vec<L, CRIMINOWL_BOUND_T, Q> r;
  for (length_t i = 0; i < L; ++i) r[i] = criminowl::bound::step(edge, x[i]);
  return r;
}
template <length_t L, qualifier Q>
vec<L, CRIMINOWL_BOUND_T, Q> step(vec<L, CRIMINOWL_BOUND_T, Q> const& edge, vec<L, CRIMINOWL_BOUND_T, Q> const& x) {
  vec<L, CRIMINOWL_BOUND_T, Q> r;
  for (length_t i = 0; i < L; ++i) r[i] = criminowl::bound::step(edge[i], x[i]);
  return r;
}
template <length_t L, qualifier Q>
vec<L, CRIMINOWL_BOUND_T, Q> clamp(vec<L, CRIMINOWL_BOUND_T, Q> const& x, vec<L, CRIMINOWL_BOUND_T, Q> const& lo,
                                   vec<L, CRIMINOWL_BOUND_T, Q> const& hi) {
  vec<L, CRIMINOWL_BOUND_T, Q> r;
  for (length_t i = 0; i < L; ++i) r[i] = criminowl::bound::clamp(x[i], lo[i], hi[i]);
  return r;
}
template <length_t L, qualifier Q>
vec<L, CRIMINOWL_BOUND_T, Q> clamp(vec<L, CRIMINOWL_BOUND_T, Q> const& x, CRIMINOWL_BOUND_T const& lo,
                                   CRIMINOWL_BOUND_T const& hi) {
  vec<L, CRIMINOWL_BOUND_T, Q> r;
  for (length_t i = 0; i < L; ++i) r[i] = criminowl::bound::clamp(x[i], lo, hi);
  return r;
}
template <length_t L, qualifier Q>
vec<L, CRIMINOWL_BOUND_T, Q> mix(vec<L, CRIMINOWL_BOUND_T, Q> const& x, vec<L, CRIMINOWL_BOUND_T, Q> const& y,
                                 vec<L, CRIMINOWL_BOUND_T, Q> const& a) {
  vec<L, CRIMINOWL_BOUND_T, Q> r;
  for (length_t i = 0; i < L; ++i) r[i] = criminowl::bound::mix(x[i], y[i], a[i]);
  return r;
}
template <length_t L, qualifier Q>
vec<L, CRIMINOWL_BOUND_T, Q> mix(vec<L, CRIMINOWL_BOUND_T, Q> const& x, vec<L, CRIMINOWL_BOUND_T, Q> const& y,
                                 CRIMINOWL_BOUND_T const& a) {
  vec<L, CRIMINOWL_BOUND_T, Q> r;
  for (length_t i = 0; i < L; ++i) r[i] = criminowl::bound::mix(x[i], y[i], a);
  return r;
}
template <length_t L, qualifier Q>
vec<L, CRIMINOWL_BOUND_T, Q> smoothstep(CRIMINOWL_BOUND_T const& e0, CRIMINOWL_BOUND_T const& e1,
                                        vec<L, CRIMINOWL_BOUND_T, Q> const& x) {
  vec<L, CRIMINOWL_BOUND_T, Q> r;
  for (length_t i = 0; i < L; ++i) r[i] = criminowl::bound::smoothstep(e0, e1, x[i]);
  return r;
}

// The geometric functions by the specification's equations.
template <length_t L, qualifier Q>
CRIMINOWL_BOUND_T dot(vec<L, CRIMINOWL_BOUND_T, Q> const& x, vec<L, CRIMINOWL_BOUND_T, Q> const& y) {
  CRIMINOWL_BOUND_T s = x[0] * y[0];
  for (length_t i = 1; i < L; ++i) s = s + x[i] * y[i];
  return s;
}
template <length_t L, qualifier Q>
CRIMINOWL_BOUND_T length(vec<L, CRIMINOWL_BOUND_T, Q> const& x) {
  return criminowl::bound::sqrt(glm::dot(x, x));
}
template <length_t L, qualifier Q>
CRIMINOWL_BOUND_T distance(vec<L, CRIMINOWL_BOUND_T, Q> const& x, vec<L, CRIMINOWL_BOUND_T, Q> const& y) {
  return glm::length(x - y);
}
template <length_t L, qualifier Q>
vec<L, CRIMINOWL_BOUND_T, Q> normalize(vec<L, CRIMINOWL_BOUND_T, Q> const& x) {
  return x / glm::length(x);
}
template <qualifier Q>
vec<3, CRIMINOWL_BOUND_T, Q> cross(vec<3, CRIMINOWL_BOUND_T, Q> const& x, vec<3, CRIMINOWL_BOUND_T, Q> const& y) {
  return vec<3, CRIMINOWL_BOUND_T, Q>(x.y * y.z - y.y * x.z, x.z * y.x - y.z * x.x, x.x * y.y - y.x * x.y);
}
}  // namespace glm
