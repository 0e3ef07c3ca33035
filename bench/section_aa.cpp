// criminowl-bench aa: what the footprint filters buy. The owl rendered at three camera distances
// with its shading point-sampled (--aa none) at 1, 4 and 16 shading samples per pixel (--ssaa 1, 2,
// 4) and filtered (--aa analytic) at 1 and 4, each against a 64-sample point-sampled reference
// (--ssaa 8 --aa none); every variant keeps 4x MSAA for the geometric edges, so the comparison
// isolates shading. Error: mean abs in display sRGB over the pixels the owl covers; time: the
// draws, glFinish-bracketed, median of the repeats.
#include <algorithm>
#include <cmath>
#include <limits>

#include "bench/bench.hpp"
#include "harness/core/gl_context.hpp"
#include "harness/io/mesh.hpp"
#include "harness/owl/render.hpp"

namespace criminowl::bench {

namespace h = criminowl::harness;

namespace {

// Mean abs display difference, RGB, over the pixels the reference covers at all (alpha > 0) and
// over its interior: pixels whose 3 x 3 neighbourhood it covers wholly (alpha 1), away from the
// silhouettes, where the one shading sample MSAA takes per triangle and pixel differs from a
// supersampled edge whatever the filters do.
struct Errors {
  double covered = 0, interior = 0;
};

Errors mean_abs(const h::Image& reference_linear, const std::vector<float>& reference,
                const std::vector<float>& other) {
  const int w = reference_linear.width, hgt = reference_linear.height;
  const auto alpha = [&](int x, int y) { return reference_linear.texels[(size_t(y) * size_t(w) + size_t(x)) * 4 + 3]; };
  double covered = 0, interior = 0;
  size_t nc = 0, ni = 0;
  for (int y = 0; y < hgt; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!(alpha(x, y) > 0)) continue;
      bool inside = x > 0 && y > 0 && x + 1 < w && y + 1 < hgt;
      for (int dy = -1; inside && dy <= 1; ++dy)
        for (int dx = -1; inside && dx <= 1; ++dx) inside = alpha(x + dx, y + dy) >= 1.0f;
      const size_t p = size_t(y) * size_t(w) + size_t(x);
      double d = 0;
      for (size_t c = 0; c < 3; ++c) d += std::abs(double(reference[p * 3 + c]) - double(other[p * 3 + c]));
      covered += d;
      nc += 3;
      if (inside) {
        interior += d;
        ni += 3;
      }
    }
  }
  return {nc ? covered / double(nc) : 0.0, ni ? interior / double(ni) : 0.0};
}

struct Variant {
  std::string name;
  h::ShadingAa aa;
  int ssaa;  // N: N x N samples
};

}  // namespace

std::vector<Table> aa_section(Context& context) {
  const bool quick = context.options.quick;
  const int width = quick ? 160 : 640, height = quick ? 90 : 360, msaa = 4;
  const int repeats = std::max(1, quick ? 1 : std::min(context.options.repeats, 3));
  // 64 samples, the ground truth; --quick (a smoke test of the section, in CI's bench test) takes
  // 16 and leaves out the unfiltered x16 variant, which would be the reference itself.
  const int reference_n = quick ? 4 : 8;
  context.gl.make_current();
  h::OwlRenderer owl(context.library);
  owl.set_mesh(owl_rest_mesh(quick));
  h::RenderParams params;
  h::RenderOptions options = owl_render_options(context.options);
  const auto say = [](const std::string& line) { progress("aa", line); };
  owl.prepare(options, params, say);

  struct Shot {
    h::Image linear;
    std::vector<float> display;
    Timing time;
  };
  const auto shoot = [&](h::ShadingAa aa, int n, int runs) {
    options.aa = aa;
    options.ssaa = n;
    owl.prepare(options, params, say);
    Shot s;
    // The first render warms up (JIT, texture residency); with runs 0 it is the only one, and timed.
    s.linear = owl.render(params, 0.0f, width, height, msaa);
    std::vector<double> times;
    if (runs == 0) times.push_back(owl.times().draw);
    for (int r = 0; r < runs; ++r) {
      s.linear = owl.render(params, 0.0f, width, height, msaa);
      times.push_back(owl.times().draw);
    }
    s.time = summarize(times, "glfinish-wall");
    s.display = h::display_encode(s.linear);
    return s;
  };

  std::vector<Variant> variants = {{"unfiltered x1", h::ShadingAa::None, 1},
                                   {"unfiltered x4", h::ShadingAa::None, 2},
                                   {"unfiltered x16", h::ShadingAa::None, 4},
                                   {"analytic x1", h::ShadingAa::Analytic, 1},
                                   {"analytic x4", h::ShadingAa::Analytic, 2}};
  if (quick) variants.erase(variants.begin() + 2);
  struct Distance {
    std::string name;
    float distance;  // the camera's, in fits of the owl's bounding sphere
  };
  const std::vector<Distance> distances = {{"near", 0.55f}, {"default", 1.0f}, {"far", 3.0f}};

  Table t;
  t.name = "aa";
  t.title = "Filtered against supersampled shading: error and draw time at three distances";
  t.note = "The owl (procedural mesh, rest pose, paper preset, " + owl.describe_scene() + ") rendered " +
           std::to_string(width) + " x " + std::to_string(height) + " with " + std::to_string(msaa) +
           "x MSAA at three camera distances (near 0.55, default 1, far 3 fits of the bounding sphere). Each variant: "
           "its shading antialiasing (unfiltered = --aa none, point samples; analytic = --aa analytic, the footprint "
           "filters) and its shading samples per pixel (--ssaa N: N x N). Error: mean abs against the reference (--aa "
           "none --ssaa " +
           std::to_string(reference_n) + ", " + std::to_string(reference_n * reference_n) +
           " samples) in display sRGB [0, 1] (ACES), over the owl's interior (pixels whose 3 x 3 neighbourhood the "
           "reference covers wholly: the shading, away from the silhouettes' MSAA edges), also in 8-bit steps; "
           "mean_abs_with_edges over every pixel the owl covers. Draw: "
           "glFinish-bracketed wall time of all the variant's draws, median of " +
           std::to_string(repeats) +
           " after a warm-up (min..max); over_unfiltered_x1: this draw / the unfiltered x1 "
           "draw at the same distance.";
  t.columns = {"distance", "variant", "aa",     "samples",           "mean_abs", "mean_abs_8bit", "mean_abs_with_edges",
               "draw_ms",  "min_ms",  "max_ms", "over_unfiltered_x1"};

  Table goals;
  goals.name = "aa_goals";
  goals.title = "Goals: analytic at 1 sample against unfiltered at 16";
  goals.note =
      "At each distance: is analytic x1 closer to the reference than unfiltered x16, and does its draw take at "
      "most 1.5 times the unfiltered x1 draw?";
  goals.columns = {"distance", "analytic_x1_mean_abs",           "unfiltered_x16_mean_abs",
                   "closer",   "analytic_x1_over_unfiltered_x1", "within_1_5x",
                   "met"};

  for (const Distance& d : distances) {
    params.camera.distance = d.distance;
    const Shot reference = shoot(h::ShadingAa::None, reference_n, 0);
    progress("aa", d.name + ": reference " + std::to_string(reference_n * reference_n) + " samples, " +
                       num(reference.time.median * 1e3, 4) + " ms");
    double unfiltered_x1_ms = 0, analytic_x1_error = 0, unfiltered_x16_error = 0, analytic_x1_ratio = 0;
    for (const Variant& v : variants) {
      const Shot s = shoot(v.aa, v.ssaa, repeats);
      const Errors errors = mean_abs(reference.linear, reference.display, s.display);
      const double error = errors.interior;
      const double ms = s.time.median * 1e3;
      if (v.name == "unfiltered x1") unfiltered_x1_ms = ms;
      const double ratio = unfiltered_x1_ms > 0 ? ms / unfiltered_x1_ms : 0;
      if (v.name == "analytic x1") {
        analytic_x1_error = error;
        analytic_x1_ratio = ratio;
      }
      if (v.name == "unfiltered x16") unfiltered_x16_error = error;
      t.add({d.name, v.name, h::shading_aa_name(v.aa), std::to_string(v.ssaa * v.ssaa), num(error, 3),
             num(error * 255.0, 3), num(errors.covered, 3), num(ms, 4), num(s.time.min * 1e3, 4),
             num(s.time.max * 1e3, 4), num(ratio, 3)});
      progress("aa", d.name + " " + v.name + ": mean abs " + num(error, 3) + " (" + num(error * 255.0, 3) +
                         "/255; with edges " + num(errors.covered * 255.0, 3) + "/255), " + num(ms, 4) + " ms");
      context.figures["aa:" + d.name + ":" + v.name + ":mean_abs"] = error;
      context.figures["aa:" + d.name + ":" + v.name + ":ms"] = ms;
    }
    const bool closer = analytic_x1_error < unfiltered_x16_error;
    const bool cheap = analytic_x1_ratio <= 1.5;
    if (quick)  // no x16 to compare with
      goals.add({d.name, num(analytic_x1_error, 3), "-", "-", num(analytic_x1_ratio, 3), cheap ? "yes" : "no",
                 "- (--quick)"});
    else
      goals.add({d.name, num(analytic_x1_error, 3), num(unfiltered_x16_error, 3), closer ? "yes" : "no",
                 num(analytic_x1_ratio, 3), cheap ? "yes" : "no", closer && cheap ? "met" : "not met"});
  }
  return {t, goals};
}

}  // namespace criminowl::bench
