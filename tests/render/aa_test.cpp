// The owl's shading antialiasing on llvmpipe: --ssaa's supersampling converges, and the analytic
// filters (--aa analytic: the footprint through the wood, the eye's rings, the roughness) bring a
// one-sample frame closer to a supersampled reference than point sampling does.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tests/render/render_support.hpp"

using namespace criminowl;
using namespace criminowl::test;

namespace {

// Mean abs display (sRGB) difference over the pixels either image covers, RGB.
double display_mean_abs(const harness::Image& a, const harness::Image& b) {
  const auto da = harness::display_encode(a), db = harness::display_encode(b);
  double sum = 0;
  size_t n = 0;
  for (size_t i = 0, pixels = size_t(a.width) * size_t(a.height); i < pixels; ++i) {
    if (a.texels[i * 4 + 3] <= 0 && b.texels[i * 4 + 3] <= 0) continue;
    for (size_t c = 0; c < 3; ++c) sum += std::abs(double(da[i * 3 + c]) - double(db[i * 3 + c]));
    n += 3;
  }
  return sum / double(std::max<size_t>(1, n));
}

harness::Image shot(RenderFixture& f, harness::RenderOptions options, const harness::RenderParams& params,
                    harness::ShadingAa aa, int ssaa) {
  options.aa = aa;
  options.ssaa = ssaa;
  f.owl.prepare(options, params);
  return f.owl.render(params, 0.0f, 160, 90, 4);
}

// How much closer the analytic frame must be than the point-sampled one at 160 x 90: measured
// 0.93 (default camera) and 0.96 (far); the filters take out the chips' and the rings' aliasing,
// not the silhouettes' nor the bump's sub-pixel highlights (the bench's aa section has the whole
// table, docs/filtering.md reads it). Lower than 0.97 would call a real gain a failure; 1 would
// let a filter that does nothing pass.
constexpr double kAnalyticGain = 0.97;

}  // namespace

TEST_CASE("aa: supersampling converges and keeps the coverage", "[render][aa][gpu]") {
  RenderFixture* f = render_fixture();
  if (!f) return;
  harness::RenderParams params;
  params.camera.distance = 2.0f;
  const auto options = small_options();
  const auto one = shot(*f, options, params, harness::ShadingAa::None, 1);
  const auto four = shot(*f, options, params, harness::ShadingAa::None, 2);
  const auto reference = shot(*f, options, params, harness::ShadingAa::None, 4);
  const double e1 = display_mean_abs(one, reference), e4 = display_mean_abs(four, reference);
  std::printf("aa: point-sampled 1 and 4 samples against 16: mean abs %.4g, %.4g\n", e1, e4);
  INFO("1 sample " << e1 << ", 4 samples " << e4);
  CHECK(e1 > 0);
  CHECK(e4 < e1);
  // The mean of sub-pixel shifted frames: the covered fraction stays what one frame covers, up to
  // the silhouette's pixels (MSAA resolves edges in each).
  CHECK(std::abs(coverage(reference) - coverage(one)) <= 0.01 * coverage(one));
  // An N x N render's draw time is the sum of its N^2 draws.
  CHECK(f->owl.times().draw > 0);
}

TEST_CASE("aa: analytic filtering at one sample is closer to the supersampled reference than point sampling",
          "[render][aa][gpu]") {
  RenderFixture* f = render_fixture();
  if (!f) return;
  const auto options = small_options();
  for (float distance : {1.0f, 3.0f}) {
    harness::RenderParams params;
    params.camera.distance = distance;
    const auto reference = shot(*f, options, params, harness::ShadingAa::None, 4);
    const auto point = shot(*f, options, params, harness::ShadingAa::None, 1);
    const auto analytic = shot(*f, options, params, harness::ShadingAa::Analytic, 1);
    const double ep = display_mean_abs(point, reference), ea = display_mean_abs(analytic, reference);
    std::printf("aa: distance %.1f: point %.4g, analytic %.4g against 16 samples\n", double(distance), ep, ea);
    INFO("distance " << distance << ": point-sampled " << ep << ", analytic " << ea);
    CHECK(ea <= kAnalyticGain * ep);
  }
}

TEST_CASE("aa: the G-buffer is point-sampled whatever the options", "[render][aa][gpu]") {
  // cpu_reference/shade.hpp shades a point: the G-buffer's colour must not depend on --aa.
  RenderFixture* f = render_fixture();
  if (!f) return;
  harness::RenderParams params;
  auto options = small_options();
  options.aa = harness::ShadingAa::Analytic;
  f->owl.prepare(options, params);
  const auto analytic = f->owl.render_gbuffer(params, 0.0f, 96, 54);
  options.aa = harness::ShadingAa::None;
  f->owl.prepare(options, params);
  const auto none = f->owl.render_gbuffer(params, 0.0f, 96, 54);
  REQUIRE(analytic.color.size() == none.color.size());
  size_t covered = 0;
  for (size_t i = 0; i < none.color.size(); ++i) {
    if (none.covered(i)) ++covered;
    REQUIRE(analytic.color[i] == none.color[i]);
  }
  CHECK(covered > 100);
}
