// criminowl CPU reference: the box filter of a function of one variable, by numerical integration in
// double, written independently of the filtered patterns' closed forms. The filtered patterns
// (glsl/criminowl/pattern/filtered*.glsl) claim f_w(x) = (1/w) * integral of f over
// [x - w/2, x + w/2]; tests compare them with box_mean(f, x, w), where f is the unfiltered mirror.
//
// The integrator is adaptive Gauss-Kronrod (7-point Gauss inside 15-point Kronrod; Piessens et al.,
// "QUADPACK", 1983, the QK15 rule): an interval is split in two while the two rules differ by more
// than its share of the tolerance. The patterns are piecewise polynomials with kinks (the ends of a
// smoothstep ramp) and, at fuzz 0, jumps: the rule is exact on every polynomial piece up to degree
// 29, so only the intervals that hold a kink or a jump are split, and a jump is pinned to within
// 2^-kMaxDepth of the window in kMaxDepth halvings.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace criminowl::reference {

namespace detail {

// Nodes on [-1, 1] (non-negative half; the rule is symmetric) and weights of Kronrod's 15-point
// extension of the 7-point Gauss rule (QUADPACK's qk15 table).
constexpr std::array<double, 8> kKronrodNodes = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
    0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
    0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.0};
constexpr std::array<double, 8> kKronrodWeights = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204, 0.104790010322250183839876322541518,
    0.140653259715525918745189590510238, 0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
// The 7-point Gauss weights, at the Kronrod nodes 1, 3, 5 and 7 (0-based).
constexpr std::array<double, 4> kGaussWeights = {
    0.129484966168869693270611432679082, 0.279705391489276667901467771423780, 0.381830050505118944950369775488975,
    0.417959183673469387755102040816327};

// Halvings of an interval at most: 2^-48 of the window, past any feature a float input can place.
constexpr int kMaxDepth = 48;

template <class F>
void kronrod(F& f, double a, double b, double& kronrod_sum, double& gauss_sum) {
  const double centre = 0.5 * (a + b), half = 0.5 * (b - a);
  const double fc = f(centre);
  double k = fc * kKronrodWeights[7], g = fc * kGaussWeights[3];
  for (int i = 0; i < 7; ++i) {
    const double dx = half * kKronrodNodes[size_t(i)];
    const double pair = f(centre - dx) + f(centre + dx);
    k += pair * kKronrodWeights[size_t(i)];
    if (i % 2 == 1) g += pair * kGaussWeights[size_t(i / 2)];
  }
  kronrod_sum = k * half;
  gauss_sum = g * half;
}

// An interval is accepted when its 15-point sum, its 7-point sum and the 15-point sums of its two
// halves all agree within its tolerance: one rule alone can agree with itself by coincidence when a
// jump falls between its nodes.
template <class F>
double adapt(F& f, double a, double b, double tolerance, int depth) {
  const double m = 0.5 * (a + b);
  double k, g, kl, gl, kr, gr;
  kronrod(f, a, b, k, g);
  kronrod(f, a, m, kl, gl);
  kronrod(f, m, b, kr, gr);
  const double halves = kl + kr;
  if ((std::fabs(k - g) <= tolerance && std::fabs(k - halves) <= tolerance) || depth >= kMaxDepth) return halves;
  return adapt(f, a, m, 0.5 * tolerance, depth + 1) + adapt(f, m, b, 0.5 * tolerance, depth + 1);
}

}  // namespace detail

// Panels at most in one window (box_mean's finest / window ratio).
constexpr double kMaxPanels = 1 << 20;

// The mean of f over [x - w/2, x + w/2] (w > 0, finite), to within about `tolerance` absolute for a
// bounded f. f: double -> double. `finest` is the narrowest feature of f the caller knows of (a ramp,
// a pulse, a period): the window starts as panels of at most half of it, so that no feature can fall
// between the nodes of the first rule unseen. `breaks` are the points where f jumps (a step at
// fuzz 0, a pulse train's wrap): the panels are cut there too, since a jump close to a panel's end
// can hide between that end and the outermost node (Gauss nodes never sit on an end).
template <class F>
double box_mean(F f, double x, double w, double finest, std::vector<double> breaks = {}, double tolerance = 1e-13) {
  if (!(w > 0) || !std::isfinite(w) || !std::isfinite(x))
    throw std::invalid_argument("box_mean: the window needs a finite centre and a positive finite width");
  if (!(finest > 0)) throw std::invalid_argument("box_mean: the finest feature must be positive");
  const double panels = std::ceil(2 * w / finest);
  if (panels > kMaxPanels) throw std::invalid_argument("box_mean: the window holds too many features to integrate");
  const int n = std::max(1, int(panels));
  const double lo = x - 0.5 * w, hi = x + 0.5 * w, step = w / n;
  std::vector<double> cuts;
  cuts.reserve(size_t(n) + 1 + breaks.size());
  for (int i = 0; i <= n; ++i) cuts.push_back(i == n ? hi : lo + step * i);
  for (double b : breaks)
    if (b > lo && b < hi) cuts.push_back(b);
  std::sort(cuts.begin(), cuts.end());
  double sum = 0;
  for (size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double a = cuts[i], b = cuts[i + 1];
    if (b > a) sum += detail::adapt(f, a, b, tolerance * (b - a), 0);
  }
  return sum / w;
}

}  // namespace criminowl::reference
