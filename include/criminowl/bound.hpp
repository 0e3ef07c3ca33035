// criminowl::bound::Interval: what every conforming GLSL implementation may return for a mirror's
// float computation, as an interval of floats computed in double.
//
// A mirror instantiated on Interval, with exact float inputs, gives for each result an envelope
// [lo, hi] that holds every value a GPU conforming to GLSL 4.60 section 4.7.1 can return for the
// same float inputs, when the GLSL does what the mirror does, operation by operation. The model:
//
//   + - *                   correctly rounded; the rounding mode is undefined in GLSL, so the
//                           result is anywhere in [round down, round up] of the exact value
//   a * b + c               rounded once or twice (FMA contraction): both lie in the interval
//                           of the product rounded, then the sum rounded, so nothing is added
//   / (and 1 / b)           2.5 ULP (for |b| in [2^-126, 2^126]; past 2^126 the result may
//                           also flush to 0, as 1 / b is a denormal)
//   exp, exp2               (3 + 2 |x|) ULP
//   log, log2               3 ULP outside [0.5, 2], 2^-21 absolute inside
//   pow(x, y)               inherited from exp2(y * log2(x))
//   inversesqrt             2 ULP; sqrt inherited from 1 / inversesqrt(x)
//   conversions             int to float correctly rounded (either direction); a literal is the
//                           nearest float (the compiler rounds it on the host: assumed)
//   sin, cos                undefined in GLSL. Assumed: the Vulkan environment's 2^-11 absolute
//                           error in [-pi, pi]; outside it, 2^-11 + |x| 2^-22 (a float 2 pi in
//                           the argument reduction)
//   tan                     sin / cos (Vulkan); atan and atan2 4096 ULP (Vulkan); asin and acos
//                           inherited from atan2 (Vulkan)
//   equations               length, normalize, distance, dot, cross, mix, smoothstep, clamp,
//                           fract, mod, step: from the equation the GLSL specification gives
//                           (normalize is x / length(x), mix is x (1 - a) + y a)
//   denormals               may flush to zero: an interval that reaches a denormal reaches 0
//
// Reassociation is outside the model (GLSL leaves it to `precise`; no driver here does it).
//
// Decisions. A comparison, floor, int conversion (and so step, fract, mod, sign...) on an interval
// that straddles the decision has two outcomes. Each such decision is one bit of a path through
// the mirror; bound::enclose runs the mirror once per path (up to kMaxPaths) and returns the hull
// of every path's result, and marks the sample "undecided". min, max, clamp and abs are continuous
// and answer with the hull directly.
//
// The float bound (Interval) is plain interval arithmetic; Affine (below) is the same model as a
// first-order error form, and docs/derived.md measures one against the other.
//
// Attribution. Each allowance belongs to a class (Allowance); an ExactScope makes the classes it
// names exact while it lives, so that the width left without a class says how much of an envelope
// that class makes. An explanation, not a bound: the harness uses it to name what makes an
// envelope wide.
//
// use: Interval x(0.1f);  Interval y = x * x + Interval(1.0);  y.lo() <= exact <= y.hi()
//      bound::enclose(n, [&](Interval* out) { out[0] = f(Interval(in)); }, lo, hi);
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>

namespace criminowl::bound {

namespace detail {

constexpr double kFltMax = 3.4028234663852886e38;
constexpr double kFltMin = 0x1p-126;
constexpr double kFltTrueMin = 0x1p-149;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Relative slack for a double endpoint of a transcendental function: libm's double results are
// within 1 double ULP (2^-52 relative); 2^-50 leaves room for the argument's own rounding.
constexpr double kDoubleSlack = 0x1p-50;

// The next float above and below f (f finite or infinite, not NaN), by its bits.
inline float float_next_up(float f) {
  if (f == std::numeric_limits<float>::infinity()) return f;
  if (f == 0.0f) return std::numeric_limits<float>::denorm_min();
  uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  u = f > 0.0f ? u + 1u : u - 1u;
  std::memcpy(&f, &u, sizeof f);
  return f;
}
inline float float_next_down(float f) { return -float_next_up(-f); }

// The largest float <= s + e and the smallest float >= s + e, for a double s and the sign of the
// error e that s carries (s + e is the exact value; e = 0 when s is exact). Past float's range:
// round down of a value above FLT_MAX is FLT_MAX, round up is infinity.
inline double float_down(double s, double e = 0) {
  if (std::isnan(s)) return s;
  if (s > kFltMax) return s == kInf ? kInf : kFltMax;
  if (s < -kFltMax) return -kInf;
  float f = float(s);
  const double d = double(f);
  if (d > s || (d == s && e < 0)) f = float_next_down(f);
  return double(f);
}
inline double float_up(double s, double e = 0) {
  if (std::isnan(s)) return s;
  if (s < -kFltMax) return s == -kInf ? -kInf : -kFltMax;
  if (s > kFltMax) return kInf;
  float f = float(s);
  const double d = double(f);
  if (d < s || (d == s && e > 0)) f = float_next_up(f);
  return double(f);
}

// Knuth's TwoSum: s + e == a + b exactly (finite a, b).
inline void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  if (!std::isfinite(s)) {
    e = 0;
    return;
  }
  const double bb = s - a;
  e = (a - (s - bb)) + (b - bb);
}

// Float's spacing at |x|: 2^-149 below FLT_MIN, else 2^(exponent - 23) of x's binade.
inline double float_ulp(double x) {
  const double a = std::fabs(x);
  if (a < kFltMin) return kFltTrueMin;
  if (!(a <= kFltMax)) return std::ldexp(1.0, 104);  // FLT_MAX's spacing, for infinite or NaN
  // 2^exponent of a (a normal double here), by its bits: the sign and mantissa cleared.
  uint64_t bits;
  std::memcpy(&bits, &a, sizeof bits);
  bits &= 0x7ff0000000000000ull;
  double binade;
  std::memcpy(&binade, &bits, sizeof binade);
  return binade * 0x1p-23;
}

}  // namespace detail

// The classes of the model's allowances, as bits.
enum Allowance : unsigned {
  kRounding = 1,    // + - * and int-to-float conversions: either rounding direction (1 ULP)
  kDivision = 2,    // / : 2.5 ULP
  kExpLog = 4,      // exp, exp2, log, log2 (and pow, through them)
  kSqrt = 8,        // inversesqrt: 2 ULP (and sqrt, through it)
  kSine = 16,       // sin, cos: the assumed 2^-11 absolute
  kAtan = 32,       // atan, atan2 (and asin, acos): 4096 ULP
  kAllowances = 6,  // how many classes
};
inline const char* allowance_name(unsigned bit) {
  switch (bit) {
    case kRounding: return "rounding of + - * (either direction)";
    case kDivision: return "division's 2.5 ULP";
    case kExpLog: return "exp/log's ULP allowance";
    case kSqrt: return "inversesqrt's 2 ULP";
    case kSine: return "sin/cos's assumed 2^-11";
    case kAtan: return "atan's 4096 ULP";
    default: return "?";
  }
}
inline thread_local unsigned tls_exact = 0;
// While it lives, the allowances of the classes in `mask` are 0 on this thread.
class ExactScope {
 public:
  explicit ExactScope(unsigned mask) : saved_(tls_exact) { tls_exact = saved_ | mask; }
  ~ExactScope() { tls_exact = saved_; }
  ExactScope(const ExactScope&) = delete;
  ExactScope& operator=(const ExactScope&) = delete;

 private:
  unsigned saved_;
};
namespace detail {
// 1, or 0 while an ExactScope names the class.
inline double kept(unsigned cls) { return (tls_exact & cls) ? 0.0 : 1.0; }
inline bool rounds() { return (tls_exact & kRounding) == 0; }
}  // namespace detail

class Interval;

// What the decisions of one run of a mirror took, and whether its result can be followed at all.
constexpr size_t kMaxDecisions = 24;
constexpr size_t kMaxPaths = 64;
struct Trace {
  const uint8_t* forced = nullptr;  // the outcomes to take at the first forced_size decisions
  size_t forced_size = 0;
  uint8_t taken[kMaxDecisions] = {};
  size_t decisions = 0;  // decisions met on this run (straddling comparisons, floors, conversions)
  size_t hulls = 0;      // discontinuities on a straddling interval answered by a hull instead
  bool lost = false;     // too many decisions, or a conversion of an interval holding 3+ integers
};
inline thread_local Trace* tls_trace = nullptr;

// The outcome of a decision whose interval straddles it: the forced one on a forced prefix, else
// `fallback` (the outcome at the interval's midpoints), recorded for enclose().
inline bool decide(bool fallback) {
  Trace* t = tls_trace;
  if (!t) return fallback;
  const size_t i = t->decisions++;
  const bool outcome = i < t->forced_size ? t->forced[i] != 0 : fallback;
  if (i < kMaxDecisions) {
    t->taken[i] = uint8_t(outcome);
  } else {
    t->lost = true;
  }
  return outcome;
}
inline void note_hull() {
  if (tls_trace) ++tls_trace->hulls;
}
inline void note_lost() {
  if (tls_trace) tls_trace->lost = true;
}

class Interval {
 public:
  Interval() = default;
  // A literal or an input: the nearest float (exact for a float), widened to 0 where it is a
  // denormal (which a GPU may flush).
  Interval(double d) {  // NOLINT: implicit, as float's from double is
    if (std::isnan(d)) {
      set_flushed(-detail::kInf, detail::kInf);
    } else if (std::fabs(d) > detail::kFltMax && std::isfinite(d)) {
      // past FLT_MAX: FLT_MAX, or infinity from FLT_MAX + half an ULP on
      set_flushed(d > 0 ? detail::kFltMax : -detail::kInf, d > 0 ? detail::kInf : -detail::kFltMax);
    } else {
      const double f = std::isinf(d) ? d : double(float(d));
      set_flushed(f, f);
    }
  }
  Interval(float f) : Interval(double(f)) {}  // NOLINT
  // A run-time conversion from an integer: correctly rounded in an undefined direction.
  Interval(int i) { set_converted(double(i)); }       // NOLINT
  Interval(unsigned u) { set_converted(double(u)); }  // NOLINT

  // [lo, hi] as they are (both floats or infinite), flushed to reach 0 where they reach a denormal.
  static Interval hull(double lo, double hi) {
    Interval r;
    r.set_flushed(lo, hi);
    return r;
  }
  static Interval everything() { return raw(-detail::kInf, detail::kInf); }

  double lo() const { return lo_; }
  double hi() const { return hi_; }
  double mid() const { return lo_ == hi_ ? lo_ : 0.5 * lo_ + 0.5 * hi_; }
  double width() const { return hi_ - lo_; }
  bool is_point() const { return lo_ == hi_; }
  bool is_everything() const { return lo_ == -detail::kInf && hi_ == detail::kInf; }
  bool contains(double v) const { return v >= lo_ && v <= hi_; }

  // To an integer as GLSL converts (truncation): a decision between two candidates, and lost
  // (the midpoint's) with three or more. Saturating, NaN to 0, as criminowl::half converts.
  explicit operator int() const { return int(convert(-2147483648.0, 2147483647.0)); }
  explicit operator unsigned() const { return unsigned(convert(0.0, 4294967295.0)); }

  Interval operator-() const { return raw(-hi_, -lo_); }
  Interval operator+() const { return *this; }
  Interval& operator+=(const Interval& o) { return *this = *this + o; }
  Interval& operator-=(const Interval& o) { return *this = *this - o; }
  Interval& operator*=(const Interval& o) { return *this = *this * o; }
  Interval& operator/=(const Interval& o) { return *this = *this / o; }

  friend Interval operator+(const Interval& a, const Interval& b) {
    if (!detail::rounds()) {
      const double lo = a.lo_ + b.lo_, hi = a.hi_ + b.hi_;
      return std::isnan(lo) || std::isnan(hi) ? everything() : hull(lo, hi);
    }
    double s, e;
    detail::two_sum(a.lo_, b.lo_, s, e);
    const double lo = detail::float_down(s, e);
    detail::two_sum(a.hi_, b.hi_, s, e);
    const double hi = detail::float_up(s, e);
    if (std::isnan(lo) || std::isnan(hi)) return everything();  // inf - inf
    return hull(lo, hi);
  }
  friend Interval operator-(const Interval& a, const Interval& b) { return a + (-b); }
  // A product of two floats is exact in double (48 of 53 bits; no overflow or underflow).
  friend Interval operator*(const Interval& a, const Interval& b) {
    if (a.is_point() && b.is_point()) {
      const double p = a.lo_ * b.lo_;
      if (std::isnan(p)) return everything();  // 0 x inf
      if (!detail::rounds()) return hull(p, p);
      return hull(detail::float_down(p), detail::float_up(p));
    }
    const double p[4] = {a.lo_ * b.lo_, a.lo_ * b.hi_, a.hi_ * b.lo_, a.hi_ * b.hi_};
    double lo = p[0], hi = p[0];
    for (double v : p) {
      if (std::isnan(v)) return everything();
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    if (!detail::rounds()) return hull(lo, hi);
    return hull(detail::float_down(lo), detail::float_up(hi));
  }
  friend Interval operator/(const Interval& a, const Interval& b);

  // Comparisons: decided where the intervals do not overlap (or are equal points), else a
  // decision, taken at the midpoints unless forced.
  friend bool operator<(const Interval& a, const Interval& b) {
    if (a.hi_ < b.lo_) return true;
    if (a.lo_ >= b.hi_) return false;
    return decide(a.mid() < b.mid());
  }
  friend bool operator>(const Interval& a, const Interval& b) { return b < a; }
  friend bool operator<=(const Interval& a, const Interval& b) {
    if (a.hi_ <= b.lo_) return true;
    if (a.lo_ > b.hi_) return false;
    return decide(a.mid() <= b.mid());
  }
  friend bool operator>=(const Interval& a, const Interval& b) { return b <= a; }
  friend bool operator==(const Interval& a, const Interval& b) {
    if (a.is_point() && b.is_point()) return a.lo_ == b.lo_;
    if (a.hi_ < b.lo_ || b.hi_ < a.lo_) return false;
    return decide(a.mid() == b.mid());
  }
  friend bool operator!=(const Interval& a, const Interval& b) { return !(a == b); }

  // [lo, hi] exactly as given (no flush): for the results of exact operations.
  static Interval raw(double lo, double hi) {
    Interval r;
    r.lo_ = lo;
    r.hi_ = hi;
    return r;
  }

 private:
  void set_converted(double d) {
    if (detail::rounds()) {
      set_flushed(detail::float_down(d), detail::float_up(d));
    } else {
      set_flushed(d, d);
    }
  }
  void set_flushed(double lo, double hi) {
    if (std::isnan(lo) || std::isnan(hi)) {
      lo = -detail::kInf;
      hi = detail::kInf;
    } else if (lo > 0 && lo < detail::kFltMin) {
      lo = 0;
    } else if (hi < 0 && hi > -detail::kFltMin) {
      hi = 0;
    }
    lo_ = lo;
    hi_ = hi;
  }
  double convert(double min, double max) const {
    auto one = [&](double v) { return std::isnan(v) ? 0.0 : std::trunc(std::clamp(v, min, max)); };
    const double a = one(lo_), b = one(hi_);
    if (a == b) return a;
    if (b - a > 1 || std::isnan(lo_) || std::isnan(hi_)) {
      note_lost();
      return one(mid());
    }
    return decide(one(mid()) == b) ? b : a;
  }
  double lo_, hi_;  // floats or infinities, lo_ <= hi_ (uninitialised by default, as a float)
};

namespace detail {

// The exact image [lo, hi] of a function computed in double (within kDoubleSlack), widened by
// `ulps` of float's spacing and by `absolute`, then to floats. The spacing is each end's own: a
// value v inside is off by at most ulps ulp(v), and v - ulps ulp(v) is smallest at the low end, or
// just past it where the end is a few ULP below a power of 2 (so the spacing is taken at
// lo (1 + ulps 2^-22)); the same at the high end.
inline Interval allow(double lo, double hi, double ulps, double absolute = 0) {
  if (std::isnan(lo) || std::isnan(hi)) return Interval::everything();
  const double reach = 1 + ulps * 0x1p-22;
  const double low_spacing = ulps > 0 ? float_ulp(lo >= 0 ? lo * reach : lo) * ulps : 0;
  const double high_spacing = ulps > 0 ? float_ulp(hi <= 0 ? hi * reach : hi) * ulps : 0;
  // An infinite end stays as it is (inf - inf would be NaN).
  const double l = std::isinf(lo) ? lo : lo - low_spacing - absolute - std::fabs(lo) * kDoubleSlack;
  const double h = std::isinf(hi) ? hi : hi + high_spacing + absolute + std::fabs(hi) * kDoubleSlack;
  // Every conforming result is a float within the allowance: the smallest float >= l, the largest <= h.
  // (With rounding made exact the ends need not be floats: kept as they are.)
  // Where no float lies within it (an allowance made exact by an ExactScope), the exact value
  // rounded either way.
  if (!rounds()) return Interval::hull(l, h);
  const double up = float_up(l), down = float_down(h);
  return up <= down ? Interval::hull(up, down) : Interval::hull(float_down(l), float_up(h));
}

// x * x for one value x in the interval: [0, max^2] where it straddles 0, rounded outward.
inline Interval square(const Interval& x) {
  const double a = x.lo() * x.lo(), b = x.hi() * x.hi();
  if (std::isnan(a) || std::isnan(b)) return Interval::everything();
  const double lo = (x.lo() <= 0 && x.hi() >= 0) ? 0.0 : std::min(a, b), hi = std::max(a, b);
  if (!rounds()) return Interval::hull(lo, hi);
  return Interval::hull(float_down(lo), float_up(hi));
}

}  // namespace detail

inline Interval operator/(const Interval& a, const Interval& b) {
  if (b.lo() <= 0 && b.hi() >= 0) return Interval::everything();  // may divide by 0 (or a flushed denormal)
  // 0 / b is 0 however the quotient is formed (a times a reciprocal, or with Newton steps): 2.5 ULP
  // of 0 would be a signed denormal, and sqrt of the negative one undefined.
  if (a.is_point() && a.lo() == 0 && std::isfinite(b.lo()) && std::isfinite(b.hi())) return Interval::raw(0, 0);
  const double q[4] = {a.lo() / b.lo(), a.lo() / b.hi(), a.hi() / b.lo(), a.hi() / b.hi()};
  double lo = q[0], hi = q[0];
  for (double v : q) {
    if (std::isnan(v)) return Interval::everything();  // inf / inf
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  Interval r = detail::allow(lo, hi, 2.5 * detail::kept(kDivision));
  // Past 2^126 the reciprocal is a denormal, which may flush: the quotient may be 0.
  if (std::max(std::fabs(b.lo()), std::fabs(b.hi())) > 0x1p126)
    return Interval::hull(std::min(r.lo(), 0.0), std::max(r.hi(), 0.0));
  return r;
}

// ---- the scalar functions (found by argument-dependent lookup, and from glm:: below) -------------

inline Interval min(const Interval& a, const Interval& b) {
  return Interval::raw(std::min(a.lo(), b.lo()), std::min(a.hi(), b.hi()));
}
inline Interval max(const Interval& a, const Interval& b) {
  return Interval::raw(std::max(a.lo(), b.lo()), std::max(a.hi(), b.hi()));
}
inline Interval clamp(const Interval& x, const Interval& lo, const Interval& hi) { return min(max(x, lo), hi); }
inline Interval abs(const Interval& x) {
  if (x.lo() >= 0) return x;
  if (x.hi() <= 0) return -x;
  return Interval::raw(0, std::max(-x.lo(), x.hi()));
}
inline Interval fabs(const Interval& x) { return abs(x); }

namespace detail {
// An exact integer-valued step function g (floor, ceil, trunc, round) of x: one integer where both
// ends agree, a decision between two neighbours, a hull across more.
template <class G>
Interval integer_step(const Interval& x, G g) {
  const double a = g(x.lo()), b = g(x.hi());
  if (a == b || std::isnan(a) || std::isnan(b)) return Interval::raw(a, b);
  if (b - a > 1 || std::isinf(a) || std::isinf(b)) {
    note_hull();
    return Interval::raw(a, b);
  }
  const double m = g(x.mid());
  return decide(m == b) ? Interval::raw(b, b) : Interval::raw(a, a);
}
}  // namespace detail

inline Interval floor(const Interval& x) {
  return detail::integer_step(x, [](double v) { return std::floor(v); });
}
inline Interval ceil(const Interval& x) {
  return detail::integer_step(x, [](double v) { return std::ceil(v); });
}
inline Interval trunc(const Interval& x) {
  return detail::integer_step(x, [](double v) { return std::trunc(v); });
}
// GLSL's round: a fraction of 0.5 rounds either way, so an exact half is itself a decision.
inline Interval round(const Interval& x) {
  const double a = std::ceil(x.lo() - 0.5), b = std::floor(x.hi() + 0.5);
  if (a == b) return Interval::raw(a, a);
  if (b - a > 1) {
    note_hull();
    return Interval::raw(a, b);
  }
  return decide(std::round(x.mid()) == b) ? Interval::raw(b, b) : Interval::raw(a, a);
}
inline Interval fract(const Interval& x) { return x - floor(x); }
inline Interval mod(const Interval& x, const Interval& y) { return x - y * floor(x / y); }
inline Interval sign(const Interval& x) {
  if (x.lo() > 0) return Interval(1.0);
  if (x.hi() < 0) return Interval(-1.0);
  if (x.lo() == 0 && x.hi() == 0) return Interval(0.0);
  note_hull();
  return Interval::raw(x.lo() < 0 ? -1.0 : 0.0, x.hi() > 0 ? 1.0 : 0.0);
}
inline Interval step(const Interval& edge, const Interval& x) { return x < edge ? Interval(0.0) : Interval(1.0); }
inline Interval mix(const Interval& x, const Interval& y, const Interval& a) { return x * (Interval(1.0) - a) + y * a; }
inline Interval smoothstep(const Interval& e0, const Interval& e1, const Interval& x) {
  const Interval t = clamp((x - e0) / (e1 - e0), Interval(0.0), Interval(1.0));
  return t * t * (Interval(3.0) - Interval(2.0) * t);
}
inline Interval fma(const Interval& a, const Interval& b, const Interval& c) { return a * b + c; }

inline Interval exp2(const Interval& x) {
  const double m = std::max(std::fabs(x.lo()), std::fabs(x.hi()));
  return detail::allow(std::exp2(x.lo()), std::exp2(x.hi()), (3 + 2 * m) * detail::kept(kExpLog));
}
inline Interval exp(const Interval& x) {
  const double m = std::max(std::fabs(x.lo()), std::fabs(x.hi()));
  return detail::allow(std::exp(x.lo()), std::exp(x.hi()), (3 + 2 * m) * detail::kept(kExpLog));
}
namespace detail {
template <class F>
Interval log_model(const Interval& x, F f) {
  if (!(x.lo() > 0)) return Interval::everything();  // undefined at x <= 0 (and a flushed 0)
  const bool inside = x.hi() >= 0.5 && x.lo() <= 2.0;
  const bool outside = x.lo() < 0.5 || x.hi() > 2.0;
  const double k = kept(kExpLog);
  return allow(f(x.lo()), f(x.hi()), outside ? 3.0 * k : 0.0, inside ? 0x1p-21 * k : 0.0);
}
}  // namespace detail
inline Interval log2(const Interval& x) {
  return detail::log_model(x, [](double v) { return std::log2(v); });
}
inline Interval log(const Interval& x) {
  return detail::log_model(x, [](double v) { return std::log(v); });
}
// GLSL defines pow(0, y) for y > 0 (it is 0; undefined only at x < 0, and at x = 0 with y <= 0),
// and exp2(y log2(0)) = exp2(-inf) is 0: an x reaching 0 gives the hull of 0 and its positive part.
inline Interval pow(const Interval& x, const Interval& y) {
  if (x.lo() == 0 && y.lo() > 0) {
    if (x.hi() == 0) return Interval::raw(0, 0);
    const Interval positive = exp2(y * log2(Interval::raw(detail::kFltTrueMin, x.hi())));  // no flush back to 0
    return Interval::raw(0, positive.hi());
  }
  return exp2(y * log2(x));
}
inline Interval inversesqrt(const Interval& x) {
  if (!(x.lo() >= 0)) return Interval::everything();  // undefined at x < 0
  return detail::allow(1.0 / std::sqrt(x.hi()), x.lo() == 0 ? detail::kInf : 1.0 / std::sqrt(x.lo()),
                       2.0 * detail::kept(kSqrt));
}
inline Interval sqrt(const Interval& x) { return Interval(1.0) / inversesqrt(x); }

namespace detail {
// The image of sin(x + phase) over x's interval: the endpoints, and +-1 where a crest or trough
// lies inside; then the assumed absolute error.
inline Interval sine_model(const Interval& x, double phase) {
  constexpr double kPi = 3.14159265358979323846;
  const double k = kept(kSine);
  if (!std::isfinite(x.lo()) || !std::isfinite(x.hi())) return Interval::raw(-1.0 - 0x1p-11 * k, 1.0 + 0x1p-11 * k);
  double lo = std::sin(x.lo() + phase), hi = std::sin(x.hi() + phase);
  if (lo > hi) std::swap(lo, hi);
  if (x.width() >= 2 * kPi) {
    lo = -1;
    hi = 1;
  } else {
    // crests at pi/2 + 2 pi k, troughs at -pi/2 + 2 pi k (of x + phase)
    const double a = x.lo() + phase, b = x.hi() + phase;
    if (std::floor((b - kPi / 2) / (2 * kPi)) >= std::ceil((a - kPi / 2) / (2 * kPi))) hi = 1;
    if (std::floor((b + kPi / 2) / (2 * kPi)) >= std::ceil((a + kPi / 2) / (2 * kPi))) lo = -1;
  }
  const double m = std::max(std::fabs(x.lo()), std::fabs(x.hi()));
  const double absolute = (0x1p-11 + (m > kPi ? m * 0x1p-22 : 0.0)) * k;
  return allow(lo, hi, 0, absolute + 0x1p-40);
}
// atan2 over a box: the corners' angles, unless the box holds the origin (anything) or meets the
// branch cut on the negative x axis (the whole circle); then 4096 ULP.
inline Interval atan2_model(const Interval& y, const Interval& x) {
  constexpr double kPi = 3.14159265358979323846;
  if (y.lo() <= 0 && y.hi() >= 0 && x.lo() <= 0) {
    if (x.hi() >= 0) return Interval::everything();  // the origin: undefined
    return allow(-kPi, kPi, 4096 * kept(kAtan));
  }
  const double c[4] = {std::atan2(y.lo(), x.lo()), std::atan2(y.lo(), x.hi()), std::atan2(y.hi(), x.lo()),
                       std::atan2(y.hi(), x.hi())};
  return allow(*std::min_element(c, c + 4), *std::max_element(c, c + 4), 4096 * kept(kAtan));
}
}  // namespace detail
inline Interval sin(const Interval& x) { return detail::sine_model(x, 0.0); }
inline Interval cos(const Interval& x) { return detail::sine_model(x, 3.14159265358979323846 / 2); }
inline Interval tan(const Interval& x) { return sin(x) / cos(x); }
inline Interval atan(const Interval& y, const Interval& x) { return detail::atan2_model(y, x); }
inline Interval atan(const Interval& x) { return detail::atan2_model(x, Interval(1.0)); }
inline Interval asin(const Interval& x) { return atan(x, sqrt(Interval(1.0) - x * x)); }
inline Interval acos(const Interval& x) { return atan(sqrt(Interval(1.0) - x * x), x); }

// ---- Affine: the same model as a first-order (affine) error form --------------------------------
//
// Affine arithmetic (Comba and Stolfi 1993; de Figueiredo and Stolfi 2004): a value is
// x0 + sum a_i e_i, each e_i in [-1, 1] a symbol shared by every value that depends on it. Where a
// quantity enters an expression twice (a lerp's a + t (b - a), a smoothstep's t t (3 - 2 t)),
// plain intervals add its uncertainty twice and affine forms cancel it. Each operation adds one
// new symbol for its rounding (1 ULP: the rounding direction is undefined) or its GLSL allowance,
// and one for the nonlinear remainder (products of radii, the mean-value term of exp2, 1 / y, ...).
// A value keeps at most kAffineTerms symbols; smaller ones are folded into a new one. Every
// Affine also carries the plain Interval of the same operations, and its range is the
// intersection of the two: never looser than Interval, and every decision is taken on it.
constexpr int kAffineTerms = 24;
inline thread_local uint32_t tls_symbol = 0;

// Trivial (GLM's vectors hold their components in unions), so a default Affine is uninitialised,
// as a float is, and a copy copies the whole arrays. Only the first n_ terms are ever read, which
// GCC's -Wmaybe-uninitialized cannot see through the copies.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
class Affine {
 public:
  Affine() = default;
  Affine(double d) { from_interval(Interval(d)); }    // NOLINT: implicit, as Interval's
  Affine(float f) { from_interval(Interval(f)); }     // NOLINT
  Affine(int i) { from_interval(Interval(i)); }       // NOLINT
  Affine(unsigned u) { from_interval(Interval(u)); }  // NOLINT
  // An interval with no known dependence: centred, on a symbol of its own.
  explicit Affine(const Interval& r) { from_interval(r); }

  const Interval& range() const { return range_; }
  double lo() const { return range_.lo(); }
  double hi() const { return range_.hi(); }
  double mid() const { return range_.mid(); }
  double width() const { return range_.width(); }
  bool is_point() const { return range_.is_point(); }
  bool is_everything() const { return range_.is_everything(); }
  bool contains(double v) const { return range_.contains(v); }
  explicit operator int() const { return int(range_); }
  explicit operator unsigned() const { return unsigned(range_); }

  Affine operator-() const {
    Affine r;
    r.c_ = -c_;
    r.n_ = n_;
    r.rad_ = rad_;
    r.affine_ = affine_;
    for (int i = 0; i < n_; ++i) {
      r.id_[i] = id_[i];
      r.a_[i] = -a_[i];
    }
    r.range_ = -range_;
    return r;
  }
  Affine operator+() const { return *this; }
  Affine& operator+=(const Affine& o) { return *this = *this + o; }
  Affine& operator-=(const Affine& o) { return *this = *this - o; }
  Affine& operator*=(const Affine& o) { return *this = *this * o; }
  Affine& operator/=(const Affine& o) { return *this = *this / o; }

  friend Affine operator+(const Affine& a, const Affine& b) {
    return combine(a.c_ + b.c_, 1, a, 1, &b, 0, a.range_ + b.range_, 1);
  }
  friend Affine operator-(const Affine& a, const Affine& b) {
    return combine(a.c_ - b.c_, 1, a, -1, &b, 0, a.range_ - b.range_, 1);
  }
  // (x0 + X)(y0 + Y) = x0 y0 + y0 X + x0 Y + X Y, with |X Y| <= rad(X) rad(Y) on a new symbol.
  // A value times itself (the same form: the same symbols, so the same value) is a square, never
  // negative: a dot(d, d) whose d straddles 0 stays >= 0, where two plain intervals would dip below
  // and the length after it be undefined.
  friend Affine operator*(const Affine& a, const Affine& b) {
    const Interval model = a.same_value(b) ? detail::square(a.range_) : a.range_ * b.range_;
    return combine(a.c_ * b.c_, b.c_, a, a.c_, &b, a.radius() * b.radius(), model, 1);
  }
  friend Affine operator/(const Affine& a, const Affine& b) {
    const Interval model = a.range_ / b.range_;
    if (model.is_point() || !a.affine_ || !b.affine_ || model.is_everything()) return Affine(model);
    // 1 / y exactly, linearised at y0: the mean-value remainder |1/xi^2 - 1/y0^2| rad(Y); then the
    // exact product, and the division's 2.5 ULP.
    const double y0 = b.c_, d0 = 1.0 / (y0 * y0);
    const double dev = std::max(std::fabs(1.0 / (b.lo() * b.lo()) - d0), std::fabs(1.0 / (b.hi() * b.hi()) - d0));
    const Affine recip = combine(1.0 / y0, -d0, b, 0, nullptr, dev * b.radius(), Interval::everything(), 0);
    return (a.exact_product(recip)).allowance(model, 2.5 * detail::kept(kDivision), 0);
  }

  friend bool operator<(const Affine& a, const Affine& b) { return a.range_ < b.range_; }
  friend bool operator>(const Affine& a, const Affine& b) { return a.range_ > b.range_; }
  friend bool operator<=(const Affine& a, const Affine& b) { return a.range_ <= b.range_; }
  friend bool operator>=(const Affine& a, const Affine& b) { return a.range_ >= b.range_; }
  friend bool operator==(const Affine& a, const Affine& b) { return a.range_ == b.range_; }
  friend bool operator!=(const Affine& a, const Affine& b) { return a.range_ != b.range_; }

  // f(x) linearised at x0 for a function with f(x0) = f0, f'(x0) = d0 and |f'(xi) - d0| <= dev over
  // the range, with the GLSL allowance (ulps, absolute) of the result; `model` is the same
  // function on the plain Interval (allowance included).
  Affine unary(double f0, double d0, double dev, const Interval& model, double ulps, double absolute) const {
    if (!affine_ || model.is_everything() || model.is_point() || !std::isfinite(f0) || !std::isfinite(d0) ||
        !std::isfinite(dev))
      return Affine(model);
    return combine(f0, d0, *this, 0, nullptr, dev * radius(), Interval::everything(), 0)
        .allowance(model, ulps, absolute);
  }

 private:
  // Whether two forms are one value: the same finite form, symbol for symbol.
  bool same_value(const Affine& o) const {
    if (this == &o) return affine_;
    if (!affine_ || !o.affine_ || n_ != o.n_ || c_ != o.c_) return false;
    for (int i = 0; i < n_; ++i)
      if (id_[i] != o.id_[i] || a_[i] != o.a_[i]) return false;
    return true;
  }
  // The sum of the coefficients' magnitudes, kept as they are pushed (in their order).
  double radius() const { return rad_; }
  void from_interval(const Interval& r) {
    range_ = r;
    n_ = 0;
    rad_ = 0;
    affine_ = std::isfinite(r.lo()) && std::isfinite(r.hi());
    c_ = affine_ ? r.mid() : 0;
    if (affine_ && !r.is_point()) {
      // the midpoint's own rounding is inside the slack of 2^-50 of the larger end
      const double rad = std::max(r.hi() - c_, c_ - r.lo()) + std::max(std::fabs(r.lo()), std::fabs(r.hi())) * 0x1p-50;
      push(++tls_symbol, rad);
    }
  }
  void push(uint32_t id, double coef) {
    id_[n_] = id;
    a_[n_] = coef;
    ++n_;
    rad_ += std::fabs(coef);
  }

  // alpha x + beta y around `centre` (which the caller formed from the centres), plus `fresh` on
  // a new symbol, plus the double arithmetic's own error; `round`: add float's 1 ULP rounding of
  // the result (1) or not (0, an intermediate of one GLSL operation). The range is the affine
  // form's, intersected with `model`.
  static Affine combine(double centre, double alpha, const Affine& x, double beta, const Affine* y, double fresh,
                        const Interval& model, int round) {
    if (!x.affine_ || (y && !y->affine_) || !std::isfinite(centre)) return Affine(model);
    if (round && x.n_ == 0 && (!y || y->n_ == 0)) return Affine(model);  // points: the interval is exact
    Affine r;
    r.affine_ = true;
    r.n_ = 0;
    r.rad_ = 0;
    r.c_ = centre;
    // The double error of every coefficient and of the centre: 2^-52 of each magnitude.
    double slack = std::fabs(centre);
    uint32_t ids[2 * kAffineTerms];
    double coefs[2 * kAffineTerms];
    int n = 0, i = 0, j = 0;
    const int nx = x.n_, ny = y ? y->n_ : 0;
    while (i < nx || j < ny) {
      uint32_t id;
      double v;
      if (j >= ny || (i < nx && x.id_[i] < y->id_[j])) {
        id = x.id_[i];
        v = alpha * x.a_[i++];
      } else if (i >= nx || y->id_[j] < x.id_[i]) {
        id = y->id_[j];
        v = beta * y->a_[j++];
      } else {
        id = x.id_[i];
        v = alpha * x.a_[i++] + beta * y->a_[j++];
      }
      slack += std::fabs(v);
      if (v != 0) {
        ids[n] = id;
        coefs[n] = v;
        ++n;
      }
    }
    fresh += (slack + std::fabs(alpha * x.c_) + (y ? std::fabs(beta * y->c_) : 0.0)) * 0x1p-51;
    // Fold the smallest terms into the fresh one until they fit (keeping one slot for it): the
    // drop-th smallest magnitude by selection, then one pass.
    if (n > kAffineTerms - 1) {
      const int drop = n - (kAffineTerms - 1);
      double mags[2 * kAffineTerms];
      for (int m = 0; m < n; ++m) mags[m] = std::fabs(coefs[m]);
      std::nth_element(mags, mags + (drop - 1), mags + n);
      const double threshold = mags[drop - 1];
      int below = 0;
      for (int m = 0; m < n; ++m) below += std::fabs(coefs[m]) < threshold;
      int ties = drop - below;  // terms equal to the threshold that go too
      int kept = 0;
      for (int m = 0; m < n; ++m) {
        const double a = std::fabs(coefs[m]);
        if (a < threshold || (a == threshold && ties-- > 0)) {
          fresh += a;
        } else {
          ids[kept] = ids[m];
          coefs[kept] = coefs[m];
          ++kept;
        }
      }
      n = kept;
    }
    for (int m = 0; m < n; ++m) r.push(ids[m], coefs[m]);
    double rad = r.radius() + fresh;
    if (round && detail::rounds()) {
      const double big = std::fabs(centre) + rad;
      const double rounding = detail::float_ulp(big);
      fresh += rounding;
      rad += rounding;
    }
    if (fresh > 0) r.push(++tls_symbol, fresh);
    r.range_ = r.enclosure(model);
    return r;
  }
  // x * y exactly (an intermediate of one GLSL operation).
  Affine exact_product(const Affine& y) const {
    return combine(c_ * y.c_, y.c_, *this, c_, &y, radius() * y.radius(), Interval::everything(), 0);
  }
  // The GLSL allowance of an operation whose exact value this is: ulps of the largest result and
  // an absolute part, on a new symbol.
  Affine allowance(const Interval& model, double ulps, double absolute) const {
    Affine r = *this;
    if (!r.affine_) return Affine(model);
    const double big = std::fabs(c_) + radius();
    const double extra = ulps * detail::float_ulp(big) + absolute + big * detail::kDoubleSlack;
    if (r.n_ == kAffineTerms) {
      r = combine(c_, 1, *this, 0, nullptr, extra, model, 0);  // folds to make room
    } else {
      r.push(++tls_symbol, extra);
      r.range_ = r.enclosure(model);
    }
    return r;
  }
  // [c - rad, c + rad] outward to floats (every float within it), denormals reaching 0, and
  // intersected with the plain interval.
  Interval enclosure(const Interval& model) const {
    const double rad = radius();
    const double slack = (std::fabs(c_) + rad) * 0x1p-50;
    Interval own = Interval::hull(detail::float_up(c_ - rad - slack), detail::float_down(c_ + rad + slack));
    if (own.lo() > own.hi())
      own = Interval::hull(detail::float_down(c_ - rad - slack), detail::float_up(c_ + rad + slack));
    const double lo = std::max(own.lo(), model.lo()), hi = std::min(own.hi(), model.hi());
    return lo <= hi ? Interval::raw(lo, hi) : model;
  }

  double c_;
  double rad_;  // radius(): sum |a_i|
  int n_;
  bool affine_;  // false where the range is infinite: the value is its range alone
  uint32_t id_[kAffineTerms];
  double a_[kAffineTerms];
  Interval range_;
};

// The Affine functions: the linearisable ones by unary(), the rest by their Interval model (a
// fresh symbol), the composite ones by their equations.
inline Affine min(const Affine& a, const Affine& b) {
  if (a.hi() <= b.lo()) return a;
  if (b.hi() <= a.lo()) return b;
  return Affine(min(a.range(), b.range()));
}
inline Affine max(const Affine& a, const Affine& b) {
  if (a.lo() >= b.hi()) return a;
  if (b.lo() >= a.hi()) return b;
  return Affine(max(a.range(), b.range()));
}
inline Affine clamp(const Affine& x, const Affine& lo, const Affine& hi) { return min(max(x, lo), hi); }
inline Affine abs(const Affine& x) {
  if (x.lo() >= 0) return x;
  if (x.hi() <= 0) return -x;
  return Affine(abs(x.range()));
}
inline Affine fabs(const Affine& x) { return abs(x); }
inline Affine floor(const Affine& x) { return Affine(floor(x.range())); }
inline Affine ceil(const Affine& x) { return Affine(ceil(x.range())); }
inline Affine trunc(const Affine& x) { return Affine(trunc(x.range())); }
inline Affine round(const Affine& x) { return Affine(round(x.range())); }
inline Affine fract(const Affine& x) { return x - floor(x); }
inline Affine mod(const Affine& x, const Affine& y) { return x - y * floor(x / y); }
inline Affine sign(const Affine& x) { return Affine(sign(x.range())); }
inline Affine step(const Affine& edge, const Affine& x) { return x < edge ? Affine(0.0) : Affine(1.0); }
inline Affine mix(const Affine& x, const Affine& y, const Affine& a) { return x * (Affine(1.0) - a) + y * a; }
inline Affine smoothstep(const Affine& e0, const Affine& e1, const Affine& x) {
  const Affine t = clamp((x - e0) / (e1 - e0), Affine(0.0), Affine(1.0));
  return t * t * (Affine(3.0) - Affine(2.0) * t);
}
inline Affine fma(const Affine& a, const Affine& b, const Affine& c) { return a * b + c; }

namespace detail {
// |f'(xi) - f'(x0)| over [lo, hi] for a monotone f'.
template <class D>
double monotone_dev(D d, double lo, double hi, double x0) {
  const double d0 = d(x0);
  return std::max(std::fabs(d(lo) - d0), std::fabs(d(hi) - d0));
}
}  // namespace detail

inline Affine exp2(const Affine& x) {
  const Interval model = exp2(x.range());
  const double x0 = x.mid(), k = std::log(2.0);
  const auto d = [k](double v) { return k * std::exp2(v); };
  const double m = std::max(std::fabs(x.lo()), std::fabs(x.hi()));
  return x.unary(std::exp2(x0), d(x0), detail::monotone_dev(d, x.lo(), x.hi(), x0), model,
                 (3 + 2 * m) * detail::kept(kExpLog), 0);
}
inline Affine exp(const Affine& x) {
  const Interval model = exp(x.range());
  const double x0 = x.mid();
  const auto d = [](double v) { return std::exp(v); };
  const double m = std::max(std::fabs(x.lo()), std::fabs(x.hi()));
  return x.unary(std::exp(x0), d(x0), detail::monotone_dev(d, x.lo(), x.hi(), x0), model,
                 (3 + 2 * m) * detail::kept(kExpLog), 0);
}
namespace detail {
inline Affine log_affine(const Affine& x, const Interval& model, double scale, double f0) {
  if (!(x.lo() > 0)) return Affine(model);
  const double x0 = x.mid();
  const auto d = [scale](double v) { return scale / v; };
  const bool inside = x.hi() >= 0.5 && x.lo() <= 2.0, outside = x.lo() < 0.5 || x.hi() > 2.0;
  const double k = kept(kExpLog);
  return x.unary(f0, d(x0), monotone_dev(d, x.lo(), x.hi(), x0), model, outside ? 3.0 * k : 0.0,
                 inside ? 0x1p-21 * k : 0.0);
}
}  // namespace detail
inline Affine log2(const Affine& x) {
  return detail::log_affine(x, log2(x.range()), 1.0 / std::log(2.0), std::log2(x.mid()));
}
inline Affine log(const Affine& x) { return detail::log_affine(x, log(x.range()), 1.0, std::log(x.mid())); }
inline Affine pow(const Affine& x, const Affine& y) {
  if (x.lo() <= 0) return Affine(pow(x.range(), y.range()));  // reaching 0: Interval's hull
  return exp2(y * log2(x));
}
inline Affine inversesqrt(const Affine& x) {
  const Interval model = inversesqrt(x.range());
  if (!(x.lo() > 0)) return Affine(model);
  const double x0 = x.mid();
  const auto d = [](double v) { return -0.5 / (v * std::sqrt(v)); };
  return x.unary(1.0 / std::sqrt(x0), d(x0), detail::monotone_dev(d, x.lo(), x.hi(), x0), model,
                 2.0 * detail::kept(kSqrt), 0);
}
inline Affine sqrt(const Affine& x) { return Affine(1.0) / inversesqrt(x); }
namespace detail {
// sin(x + phase): |f''| <= 1, so |f'(xi) - f'(x0)| <= rad; the assumed absolute error as Interval's.
inline Affine sine_affine(const Affine& x, double phase) {
  constexpr double kPi = 3.14159265358979323846;
  const Interval model = sine_model(x.range(), phase);
  const double x0 = x.mid();
  const double m = std::max(std::fabs(x.lo()), std::fabs(x.hi()));
  const double absolute = (0x1p-11 + (m > kPi ? m * 0x1p-22 : 0.0)) * kept(kSine) + 0x1p-40;
  return x.unary(std::sin(x0 + phase), std::cos(x0 + phase), 0.5 * x.width(), model, 0, absolute);
}
}  // namespace detail
inline Affine sin(const Affine& x) { return detail::sine_affine(x, 0.0); }
inline Affine cos(const Affine& x) { return detail::sine_affine(x, 3.14159265358979323846 / 2); }
inline Affine tan(const Affine& x) { return sin(x) / cos(x); }
// atan's 4096 ULP dwarf any dependence: their Interval models.
inline Affine atan(const Affine& y, const Affine& x) { return Affine(atan(y.range(), x.range())); }
inline Affine atan(const Affine& x) { return Affine(atan(x.range())); }
inline Affine asin(const Affine& x) { return atan(x, sqrt(Affine(1.0) - x * x)); }
inline Affine acos(const Affine& x) { return atan(sqrt(Affine(1.0) - x * x), x); }

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

// ---- enclose: every path's result, hulled ------------------------------------------------------

struct Enclosure {
  size_t paths = 0;        // runs of the mirror (1 where no decision straddled)
  bool undecided = false;  // some decision straddled: the envelope is the hull of its outcomes
  bool lost = false;       // the envelope could not be followed: [-inf, inf]
};

// Runs `run(out)` (which fills n values of B, Interval or Affine) once per path of straddling decisions, depth first,
// and writes the hull of the results to lo[0..n) and hi[0..n).
template <class B = Interval, class Run>
Enclosure enclose(int n, Run&& run, double* lo, double* hi) {
  Enclosure result;
  constexpr int kMaxOut = 16;
  B out[kMaxOut];
  for (int c = 0; c < n; ++c) {
    lo[c] = detail::kInf;
    hi[c] = -detail::kInf;
  }
  Trace* const outer = tls_trace;
  std::vector<std::vector<uint8_t>> pending;
  std::vector<uint8_t> prefix;
  bool more = true;
  while (more) {
    Trace trace;
    trace.forced = prefix.data();
    trace.forced_size = prefix.size();
    tls_trace = &trace;
    run(out);
    tls_trace = outer;
    ++result.paths;
    result.undecided |= trace.decisions > 0 || trace.hulls > 0;
    result.lost |= trace.lost;
    for (int c = 0; c < n && c < kMaxOut; ++c) {
      lo[c] = std::min(lo[c], out[c].lo());
      hi[c] = std::max(hi[c], out[c].hi());
    }
    const size_t taken = std::min(trace.decisions, kMaxDecisions);
    for (size_t j = prefix.size(); j < taken; ++j) {
      std::vector<uint8_t> next(trace.taken, trace.taken + j);
      next.push_back(uint8_t(1 - trace.taken[j]));
      pending.push_back(std::move(next));
    }
    if (result.lost || pending.empty()) break;
    if (result.paths >= kMaxPaths) {
      result.lost = true;
      break;
    }
    prefix = std::move(pending.back());
    pending.pop_back();
  }
  if (result.lost)
    for (int c = 0; c < n; ++c) {
      lo[c] = -detail::kInf;
      hi[c] = detail::kInf;
    }
  return result;
}

}  // namespace criminowl::bound

namespace criminowl::bound {
// The form criminowl's harness derives envelopes with (Tolerance::derived()).
using Derived = Affine;
}  // namespace criminowl::bound

namespace criminowl {
template <class T>
inline constexpr bool kIsBound = std::is_same_v<T, bound::Interval> || std::is_same_v<T, bound::Affine>;
}  // namespace criminowl

namespace criminowl::bound::detail {
// float's limits in a bound type B: GLM asks numeric_limits whether a type is IEEE floating point.
template <class B>
struct FloatLimits {
  static constexpr bool is_specialized = true;
  static constexpr bool is_signed = true;
  static constexpr bool is_integer = false;
  static constexpr bool is_exact = false;
  static constexpr bool has_infinity = true;
  static constexpr bool has_quiet_NaN = true;
  static constexpr bool is_iec559 = true;
  static constexpr int digits = 24;
  static constexpr int radix = 2;
  static B epsilon() { return B(0x1p-23); }
  static B min() { return B(0x1p-126); }
  static B max() { return B(kFltMax); }
  static B lowest() { return B(-kFltMax); }
  static B infinity() { return B(kInf); }
  static B quiet_NaN() { return B(Interval::everything()); }  // NaN: anything
};
}  // namespace criminowl::bound::detail

template <>
class std::numeric_limits<criminowl::bound::Interval>
    : public criminowl::bound::detail::FloatLimits<criminowl::bound::Interval> {};
template <>
class std::numeric_limits<criminowl::bound::Affine>
    : public criminowl::bound::detail::FloatLimits<criminowl::bound::Affine> {};

// GLM on Interval and Affine: the scalar functions above, and each one component-wise on vectors
// (GLM's own vector functions call its scalar templates by pointer, which would compare and decide
// where the model has a hull). Declared before any mirror: the mirrors include them through
// scalar.hpp.
namespace glm {
using criminowl::bound::abs;
using criminowl::bound::acos;
using criminowl::bound::asin;
using criminowl::bound::atan;
using criminowl::bound::ceil;
using criminowl::bound::clamp;
using criminowl::bound::cos;
using criminowl::bound::exp;
using criminowl::bound::exp2;
using criminowl::bound::floor;
using criminowl::bound::fma;
using criminowl::bound::fract;
using criminowl::bound::inversesqrt;
using criminowl::bound::log;
using criminowl::bound::log2;
using criminowl::bound::max;
using criminowl::bound::min;
using criminowl::bound::mix;
using criminowl::bound::mod;
using criminowl::bound::pow;
using criminowl::bound::round;
using criminowl::bound::sign;
using criminowl::bound::sin;
using criminowl::bound::smoothstep;
using criminowl::bound::sqrt;
using criminowl::bound::step;
using criminowl::bound::tan;
using criminowl::bound::trunc;
}  // namespace glm

#define CRIMINOWL_BOUND_T criminowl::bound::Interval
#include "criminowl/detail/bound_glm.inl"
#undef CRIMINOWL_BOUND_T
#define CRIMINOWL_BOUND_T criminowl::bound::Affine
#include "criminowl/detail/bound_glm.inl"
#undef CRIMINOWL_BOUND_T
