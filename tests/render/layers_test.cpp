// The paper's six properties of the owl's look, each made by one layer: from the default camera,
// switching one off must change a named share of the owl's pixels by more than a named step.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <string>

#include "tests/render/render_support.hpp"

using namespace criminowl;
using namespace criminowl::test;

namespace {

// A pixel shows a layer when switching the layer off moves it by more than two 8-bit steps in
// display sRGB (one step is the quantisation every PNG of the owl has; two cannot be rounding).
constexpr double kVisibleStep = 2.0 / 255.0;
// and a property shows when at least this share of the owl's pixels does: 2%, the rarest layers'
// footprint (the veins' few streaks, the scratches' small marks and the eyes' two discs each
// cover 4% to 8% of the owl at the test's 320 x 180, measured).
constexpr double kVisibleShare = 0.02;

struct Shown {
  double share = 0;  // of the owl's pixels, moved by more than kVisibleStep
  double mean = 0;   // mean abs change over the owl's pixels
};

Shown compare(const harness::Image& a, const harness::Image& b) {
  const auto da = harness::display_encode(a), db = harness::display_encode(b);
  size_t owl = 0, moved = 0;
  double sum = 0;
  for (size_t i = 0, n = size_t(a.width) * size_t(a.height); i < n; ++i) {
    if (a.texels[i * 4 + 3] < 1.0f) continue;  // the owl's interior: its edges move with nothing here
    double m = 0;
    for (size_t c = 0; c < 3; ++c) m = std::max(m, std::abs(double(da[i * 3 + c]) - double(db[i * 3 + c])));
    ++owl;
    sum += m;
    if (m > kVisibleStep) ++moved;
  }
  return {owl ? double(moved) / double(owl) : 0.0, owl ? sum / double(owl) : 0.0};
}

}  // namespace

TEST_CASE("layers: each of the paper's six properties shows from the default camera", "[render][layers][gpu]") {
  RenderFixture* f = render_fixture();
  if (!f) return;
  const auto options = small_options();
  const harness::RenderParams paper;
  f->owl.prepare(options, paper);
  const auto all = f->owl.render(paper, 0.0f, 320, 180, 4);

  struct Property {
    std::string name;
    void (*off)(harness::RenderParams&);
  };
  const Property properties[] = {
      {"1 large carved circles for the eyes", [](harness::RenderParams& p) { p.eyes.depth = 0; }},
      {"2 base colour from dark to light brown", [](harness::RenderParams& p) { p.wood.baseEnabled = 0; }},
      {"3 brushed pattern, more in the light areas", [](harness::RenderParams& p) { p.wood.brushEnabled = 0; }},
      {"4 small, frequent, rough scratches", [](harness::RenderParams& p) { p.wood.scratchEnabled = 0; }},
      {"5 larger, rarer, vein-like scratches", [](harness::RenderParams& p) { p.wood.veinEnabled = 0; }},
      {"6 many chips in the paint", [](harness::RenderParams& p) { p.wood.chipEnabled = 0; }},
  };
  for (const Property& property : properties) {
    harness::RenderParams params = paper;
    property.off(params);
    f->owl.prepare(options, params);
    const Shown shown = compare(all, f->owl.render(params, 0.0f, 320, 180, 4));
    std::printf("layers: without \"%s\": %.1f%% of the owl's pixels move by more than 2/255 (mean %.2f/255)\n",
                property.name.c_str(), 100 * shown.share, 255 * shown.mean);
    INFO(property.name << ": share " << shown.share << ", mean " << shown.mean);
    CHECK(shown.share >= kVisibleShare);
  }
}
