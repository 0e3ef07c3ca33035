// criminowl::half: IEEE 754 binary16 arithmetic for the C++ mirrors (the `cpu16` backend).
//
// A software half, not the compiler's _Float16: GCC 12 and Clang 14 compute _Float16 expressions
// in float and round only where the language asks them to (excess precision), so two compilers,
// or two optimisation levels, give different halves. Here every operation rounds its result to
// binary16, round to nearest, ties to even, with subnormals and overflow to infinity: the
// arithmetic of a GPU's float16_t with denormals kept.
//
// Each operation is computed in float and rounded once to half. For + - * / and sqrt that is the
// correctly rounded half result: float's 24 significant bits are at least 2 x 11 + 2, so rounding
// twice cannot differ from rounding once (Figueroa 1995, "When is double rounding innocuous?").
// The functions GLM and the mirrors call on a scalar (std::sqrt, std::floor, std::sin, ...) reach
// half through its conversion to float, and their float result is rounded back to half where it
// is stored: for the transcendental ones that is float's result, rounded, within half an ULP of
// half of the exact value plus float's own error, far inside what GLSL allows a float16_t sin.
//
// use: criminowl::half h(0.1);  float(h) == 0.0999755859375f;  glm::vec<3, criminowl::half> v;
#pragma once

#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace criminowl {

// The binary16 value nearest to f (ties to even), as a float: exact, since every half is a float.
inline float round_to_half(float f) {
  if (!std::isfinite(f)) return f;
  const float a = std::fabs(f);
  if (a >= 65520.0f) return std::copysign(std::numeric_limits<float>::infinity(), f);  // past 65504 + half an ULP
  float quantum;
  if (a < 0x1p-14f) {
    quantum = 0x1p-24f;  // subnormal halves: a fixed spacing
  } else {
    int e = 0;
    std::frexp(a, &e);                   // a = m 2^e, m in [0.5, 1)
    quantum = std::ldexp(1.0f, e - 11);  // 11 significant bits
  }
  return std::copysign(std::nearbyint(a / quantum) * quantum, f);  // a / quantum is exact
}

class half {
 public:
  half() = default;
  half(float f) : v_(round_to_half(f)) {}  // NOLINT: implicit, as float's from double is
  half(double d) : v_(round_to_half(float(d))) {}
  half(int i) : v_(round_to_half(float(i))) {}
  half(unsigned u) : v_(round_to_half(float(u))) {}
  operator float() const { return v_; }  // exact
  // To an integer, saturating, NaN to 0, as GPUs convert (GLSL leaves an out-of-range conversion
  // undefined). The mirrors' guards keep a float in range before they convert it, but half's range
  // is smaller: the noise's period of 65536 is infinite in half, and a NaN cell must still hash.
  explicit operator int() const { return int(saturate(-2147483648.0, 2147483647.0)); }
  explicit operator unsigned() const { return unsigned(saturate(0.0, 4294967295.0)); }

  // The 16 bits (sign, 5 exponent bits, 10 fraction bits).
  uint16_t bits() const;

  half& operator+=(half o) { return *this = half(v_ + o.v_); }
  half& operator-=(half o) { return *this = half(v_ - o.v_); }
  half& operator*=(half o) { return *this = half(v_ * o.v_); }
  half& operator/=(half o) { return *this = half(v_ / o.v_); }
  half operator-() const {
    half h;
    h.v_ = -v_;
    return h;
  }
  half operator+() const { return *this; }

  // Every operation on a half and a number is a half operation (as GLSL's float16_t with a
  // float16_t literal): the number is rounded to half first.
#define CRIMINOWL_HALF_OPERATORS(OTHER)                                      \
  friend half operator+(half a, OTHER b) { return half(a.v_ + half(b).v_); } \
  friend half operator-(half a, OTHER b) { return half(a.v_ - half(b).v_); } \
  friend half operator*(half a, OTHER b) { return half(a.v_ * half(b).v_); } \
  friend half operator/(half a, OTHER b) { return half(a.v_ / half(b).v_); } \
  friend half operator+(OTHER a, half b) { return half(half(a).v_ + b.v_); } \
  friend half operator-(OTHER a, half b) { return half(half(a).v_ - b.v_); } \
  friend half operator*(OTHER a, half b) { return half(half(a).v_ * b.v_); } \
  friend half operator/(OTHER a, half b) { return half(half(a).v_ / b.v_); } \
  friend bool operator<(half a, OTHER b) { return a.v_ < half(b).v_; }       \
  friend bool operator>(half a, OTHER b) { return a.v_ > half(b).v_; }       \
  friend bool operator<=(half a, OTHER b) { return a.v_ <= half(b).v_; }     \
  friend bool operator>=(half a, OTHER b) { return a.v_ >= half(b).v_; }     \
  friend bool operator==(half a, OTHER b) { return a.v_ == half(b).v_; }     \
  friend bool operator!=(half a, OTHER b) { return a.v_ != half(b).v_; }     \
  friend bool operator<(OTHER a, half b) { return half(a).v_ < b.v_; }       \
  friend bool operator>(OTHER a, half b) { return half(a).v_ > b.v_; }       \
  friend bool operator<=(OTHER a, half b) { return half(a).v_ <= b.v_; }     \
  friend bool operator>=(OTHER a, half b) { return half(a).v_ >= b.v_; }     \
  friend bool operator==(OTHER a, half b) { return half(a).v_ == b.v_; }     \
  friend bool operator!=(OTHER a, half b) { return half(a).v_ != b.v_; }
  CRIMINOWL_HALF_OPERATORS(float)
  CRIMINOWL_HALF_OPERATORS(double)
  CRIMINOWL_HALF_OPERATORS(int)
#undef CRIMINOWL_HALF_OPERATORS
  friend half operator+(half a, half b) { return half(a.v_ + b.v_); }
  friend half operator-(half a, half b) { return half(a.v_ - b.v_); }
  friend half operator*(half a, half b) { return half(a.v_ * b.v_); }
  friend half operator/(half a, half b) { return half(a.v_ / b.v_); }
  friend bool operator<(half a, half b) { return a.v_ < b.v_; }
  friend bool operator>(half a, half b) { return a.v_ > b.v_; }
  friend bool operator<=(half a, half b) { return a.v_ <= b.v_; }
  friend bool operator>=(half a, half b) { return a.v_ >= b.v_; }
  friend bool operator==(half a, half b) { return a.v_ == b.v_; }
  friend bool operator!=(half a, half b) { return a.v_ != b.v_; }

 private:
  double saturate(double lo, double hi) const {
    if (std::isnan(v_)) return 0.0;
    return std::trunc(std::fmin(std::fmax(double(v_), lo), hi));
  }
  float v_;  // always exactly a binary16 value (uninitialised by default, as a float)
};

inline uint16_t half::bits() const {
  uint32_t f;
  std::memcpy(&f, &v_, sizeof f);
  const uint16_t sign = uint16_t((f >> 16) & 0x8000u);
  const float a = std::fabs(v_);
  if (std::isnan(v_)) return uint16_t(sign | 0x7E00u);
  if (std::isinf(v_)) return uint16_t(sign | 0x7C00u);
  if (a < 0x1p-14f) return uint16_t(sign | uint16_t(a * 0x1p24f));  // subnormal: the count of 2^-24
  int e = 0;
  const float m = std::frexp(a, &e);  // a = m 2^e, m in [0.5, 1)
  return uint16_t(sign | uint16_t((e - 1 + 15) << 10) | (uint16_t(m * 2048.0f) & 0x3FFu));
}

}  // namespace criminowl

// GLM's scalar functions ask numeric_limits whether a type is IEEE floating point.
template <>
class std::numeric_limits<criminowl::half> {
 public:
  static constexpr bool is_specialized = true;
  static constexpr bool is_signed = true;
  static constexpr bool is_integer = false;
  static constexpr bool is_exact = false;
  static constexpr bool has_infinity = true;
  static constexpr bool has_quiet_NaN = true;
  static constexpr bool is_iec559 = true;
  static constexpr int digits = 11;
  static constexpr int radix = 2;
  static constexpr int min_exponent = -13;
  static constexpr int max_exponent = 16;
  static criminowl::half epsilon() { return criminowl::half(0x1p-10f); }
  static criminowl::half min() { return criminowl::half(0x1p-14f); }
  static criminowl::half denorm_min() { return criminowl::half(0x1p-24f); }
  static criminowl::half max() { return criminowl::half(65504.0f); }
  static criminowl::half lowest() { return criminowl::half(-65504.0f); }
  static criminowl::half infinity() { return criminowl::half(std::numeric_limits<float>::infinity()); }
  static criminowl::half quiet_NaN() { return criminowl::half(std::numeric_limits<float>::quiet_NaN()); }
};

// GLM on half. GLM's scalar functions reach std:: through `using std::sqrt` and the like, which
// would answer a half with a float; its vector functions pass std:: functions by pointer, which
// have no half overload. These overloads answer half with half, each rounded once. They must be
// declared before a template that calls them is defined: the mirrors include them through
// criminowl/scalar.hpp.
namespace glm {
#define CRIMINOWL_HALF_UNARY(NAME, EXPR)                                 \
  inline criminowl::half NAME(criminowl::half x) {                       \
    const float v = float(x);                                            \
    return criminowl::half(EXPR);                                        \
  }                                                                      \
  template <length_t L, qualifier Q>                                     \
  vec<L, criminowl::half, Q> NAME(vec<L, criminowl::half, Q> const& x) { \
    vec<L, criminowl::half, Q> r;                                        \
    for (length_t i = 0; i < L; ++i) r[i] = NAME(x[i]);                  \
    return r;                                                            \
  }
CRIMINOWL_HALF_UNARY(sqrt, std::sqrt(v))
CRIMINOWL_HALF_UNARY(inversesqrt, 1.0f / std::sqrt(v))
CRIMINOWL_HALF_UNARY(exp, std::exp(v))
CRIMINOWL_HALF_UNARY(exp2, std::exp2(v))
CRIMINOWL_HALF_UNARY(log, std::log(v))
CRIMINOWL_HALF_UNARY(log2, std::log2(v))
CRIMINOWL_HALF_UNARY(sin, std::sin(v))
CRIMINOWL_HALF_UNARY(cos, std::cos(v))
CRIMINOWL_HALF_UNARY(tan, std::tan(v))
CRIMINOWL_HALF_UNARY(asin, std::asin(v))
CRIMINOWL_HALF_UNARY(acos, std::acos(v))
CRIMINOWL_HALF_UNARY(atan, std::atan(v))
CRIMINOWL_HALF_UNARY(floor, std::floor(v))
CRIMINOWL_HALF_UNARY(ceil, std::ceil(v))
CRIMINOWL_HALF_UNARY(trunc, std::trunc(v))
CRIMINOWL_HALF_UNARY(round, std::round(v))
CRIMINOWL_HALF_UNARY(fract, v - std::floor(v))
CRIMINOWL_HALF_UNARY(abs, std::fabs(v))
#undef CRIMINOWL_HALF_UNARY

#define CRIMINOWL_HALF_BINARY(NAME, EXPR)                                                                     \
  inline criminowl::half NAME(criminowl::half x, criminowl::half y) {                                         \
    const float a = float(x), b = float(y);                                                                   \
    return criminowl::half(EXPR);                                                                             \
  }                                                                                                           \
  template <length_t L, qualifier Q>                                                                          \
  vec<L, criminowl::half, Q> NAME(vec<L, criminowl::half, Q> const& x, vec<L, criminowl::half, Q> const& y) { \
    vec<L, criminowl::half, Q> r;                                                                             \
    for (length_t i = 0; i < L; ++i) r[i] = NAME(x[i], y[i]);                                                 \
    return r;                                                                                                 \
  }
CRIMINOWL_HALF_BINARY(pow, std::pow(a, b))
CRIMINOWL_HALF_BINARY(atan, std::atan2(a, b))
#undef CRIMINOWL_HALF_BINARY
}  // namespace glm
