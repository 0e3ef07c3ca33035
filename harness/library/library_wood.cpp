// Registers the wood layers (glsl/criminowl/wood/). The registry passes float and vecN arguments
// only, so what is registered are the wrappers with the paper's look, woodDefaults(): the
// composite woodDefault(p) and one per layer, woodBaseDefault(p) ... woodChipsDefault(p), and their
// analytic-gradient twins wooddDefault(p), woodBasedDefault(p) ... woodChipsdDefault(p), over the
// box the owl's rest positions fill. The WoodParams themselves are checked through an SSBO by
// tests/wood/WoodParams_test.cpp, and arbitrary parameters by tests/wood/wood_test.cpp.
#include "criminowl/wood/wood.hpp"
#include "criminowl/wood/woodBase.hpp"
#include "criminowl/wood/woodBrush.hpp"
#include "criminowl/wood/woodChips.hpp"
#include "criminowl/wood/woodScratches.hpp"
#include "criminowl/wood/woodVeins.hpp"
#include "criminowl/wood/woodd.hpp"
#include "harness/core/registry.hpp"
#include "harness/library/tolerances_wood.hpp"
#include "harness/library/widening_wood.hpp"

namespace criminowl::harness {

namespace {

constexpr double kHuge = 1e30;
constexpr double kTiny = 1e-30;
constexpr double kFltMaxD = 3.4028234663852886e38;
constexpr double kBox = tol::kWoodBox;

// The position extremes every wood function shares (the generic set adds each value of docs/design.md's
// extreme list on each component and on all three).
FunctionSpec& extremes(FunctionSpec& spec) {
  return spec.extreme("origin", {0, 0, 0})
      .extreme("tiny", {kTiny, -kTiny, kTiny})
      .extreme("huge", {kHuge, -kHuge, kHuge})
      .extreme("huge and tiny", {kHuge, kTiny, -kHuge})
      .extreme("FLT_MAX corner", {kFltMaxD, kFltMaxD, kFltMaxD})
      .extreme("-FLT_MAX corner", {-kFltMaxD, -kFltMaxD, -kFltMaxD})
      .extreme("FLT_MAX, -FLT_MAX and 0", {kFltMaxD, -kFltMaxD, 0})
      .extreme("one noise period out at the scratch frequency", {65536.0 / 24, 0.5, -65536.0 / 24});
}

// With the sweep of precision at large coordinates.
FunctionSpec& position_extremes(FunctionSpec& spec) { return extremes(spec).magnitude_sweep(); }

// A layer's float over the owl's box: in [0, 1] for every finite p.
FunctionSpec layer(FunctionSpec spec, const char* summary, double abs, const char* reason) {
  spec.describe(summary)
      .domain({{-kBox, kBox}, {-kBox, kBox}, {-kBox, kBox}})
      .result_range(0, 1)
      .tolerance(Tolerance::absolute(abs, reason));
  return position_extremes(spec);
}

// A layer's (or the height's) vec4(value, gradient) over the owl's box: the value's bound and the
// gradient's, per axis, and the widening at its decisions where it has any. No magnitude sweep (fbmd
// and turbulenced have none either): the values' registrations above sweep the same noise.
FunctionSpec gradient_layer(FunctionSpec spec, const char* summary, double value_abs, tol::wood_detail::Axes gradient,
                            const char* reason, Widening widening = {}) {
  Tolerance t = Tolerance::absolute_each({value_abs, gradient.x, gradient.y, gradient.z}, reason);
  if (widening) t.widened(std::move(widening));
  spec.describe(summary).domain({{-kBox, kBox}, {-kBox, kBox}, {-kBox, kBox}}).tolerance(std::move(t));
  return extremes(spec);
}

// woodd's registrations: the height and each layer, with their gradients.
void register_wood_gradients(Registry& registry) {
  using glm::vec3;
  using glm::vec4;
  registry.add(gradient_layer(define<vec4(vec3)>("woodBasedDefault", "criminowl/wood/woodd.glsl", {"p"},
                                                 [](auto p) { return criminowl::woodBasedDefault(p); }),
                              "woodBaseDefault with its gradient: (lightness, d/dx, d/dy, d/dz)", tol::kWoodBaseAbs,
                              tol::kWoodBasedGradientAbs, "woodBase's; fbmd's gradient through the ramp"));
  registry.add(gradient_layer(define<vec4(vec3)>("woodBrushdDefault", "criminowl/wood/woodd.glsl", {"p"},
                                                 [](auto p) { return criminowl::woodBrushdDefault(p); }),
                              "woodBrushDefault with its gradient (turbulenced through the warp; 0 where clamped)",
                              tol::kWoodBrushAbs, tol::kWoodBrushdGradientAbs,
                              "woodBrush's; turbulenced's gradient through the warp, the jumps at its decisions",
                              widening::wood_brushd_widening));
  registry.add(gradient_layer(define<vec4(vec3)>("woodScratchesdDefault", "criminowl/wood/woodd.glsl", {"p"},
                                                 [](auto p) { return criminowl::woodScratchesdDefault(p); }),
                              "woodScratchesDefault with its gradient", tol::kWoodScratchesAbs,
                              tol::kWoodScratchesdGradientAbs, "woodScratches'; fbmd's gradient through the ramp"));
  registry.add(gradient_layer(define<vec4(vec3)>("woodVeinsdDefault", "criminowl/wood/woodd.glsl", {"p"},
                                                 [](auto p) { return criminowl::woodVeinsdDefault(p); }),
                              "woodVeinsDefault with its gradient", tol::kWoodVeinsAbs, tol::kWoodVeinsdGradientAbs,
                              "woodVeins'; fbmd's gradient through the ramp"));
  registry.add(gradient_layer(define<vec4(vec3)>("woodChipsdDefault", "criminowl/wood/woodd.glsl", {"p"},
                                                 [](auto p) { return criminowl::woodChipsdDefault(p); }),
                              "woodChipsDefault with its gradient", tol::kWoodChipsAbs, tol::kWoodChipsdGradientAbs,
                              "woodChips'; fbmd's gradient through the ramp"));
  registry.add(gradient_layer(define<vec4(vec3)>("wooddDefault", "criminowl/wood/woodd.glsl", {"p"},
                                                 [](auto p) { return criminowl::wooddDefault(p); }),
                              "the owl's wood height with its analytic gradient: (height, dh/dx, dh/dy, dh/dz)",
                              tol::kWoodHeightAbs, tol::kWooddGradientAbs,
                              "wood's height; the layers' gradient bounds by their weights, the brush's jumps",
                              widening::woodd_widening));
}

}  // namespace

void register_wood(Registry& registry) {
  registry.add(layer(define<float(glm::vec3)>("woodBaseDefault", "criminowl/wood/woodBase.glsl", {"p"},
                                              [](auto p) { return criminowl::woodBaseDefault(p); }),
                     "wood base lightness, smoothstep(-1, 1, 2.5 fbm(1.5 p, 4)): dark 0 to light 1", tol::kWoodBaseAbs,
                     "fbm 8.4e-5 (4 octaves, |q| <= 3) times the ramp's slope 1.875"));

  registry.add(layer(define<float(glm::vec3)>("woodBrushDefault", "criminowl/wood/woodBrush.glsl", {"p"},
                                              [](auto p) { return criminowl::woodBrushDefault(p); }),
                     "wood brush marks, min(2 * lightness * turbulence of a y-stretched, warped 4 p, 1)",
                     tol::kWoodBrushAbs,
                     "turbulence 3.4e-4 with the warp's error in q.x, plus the lightness, times the gain 2"));

  registry.add(layer(define<float(glm::vec3)>("woodScratchesDefault", "criminowl/wood/woodScratches.glsl", {"p"},
                                              [](auto p) { return criminowl::woodScratchesDefault(p); }),
                     "wood small scratches, 0.5 * slicednoise(24 p, 4, cap 0.35, fuzz 0.1): [0, 1]",
                     tol::kWoodScratchesAbs, "fbm 3.2e-4 (|q| <= 48) times the ramp's slope 15, times 0.5"));

  registry.add(layer(define<float(glm::vec3)>("woodVeinsDefault", "criminowl/wood/woodVeins.glsl", {"p"},
                                              [](auto p) { return criminowl::woodVeinsDefault(p); }),
                     "wood veins, 0.8 * (1 - strands(4 p, yScale 0.08, 5, cap 0.33, fuzz 0.05)): [0, 1]",
                     tol::kWoodVeinsAbs, "fbm 1.13e-4 (|q| <= 8) times the ramp's slope 30, times 0.8"));

  registry.add(layer(define<float(glm::vec3)>("woodChipsDefault", "criminowl/wood/woodChips.glsl", {"p"},
                                              [](auto p) { return criminowl::woodChipsDefault(p); }),
                     "wood paint chips, slicednoise(2.5 p, 6, cap 0.3, fuzz 0.05): 1 on a chip", tol::kWoodChipsAbs,
                     "fbm 1.2e-4 (|q| <= 5) times the ramp's slope 30"));

  // One range for all four components: the height's [-1, 1]; the albedo's [0, 1] is held by
  // tests/wood/wood_test.cpp.
  FunctionSpec composite = define<glm::vec4(glm::vec3)>("woodDefault", "criminowl/wood/wood.glsl", {"p"},
                                                        [](auto p) { return criminowl::woodDefault(p); })
                               .describe("the owl's wood with the paper's look: albedo in .rgb, summed height in .w")
                               .domain({{-kBox, kBox}, {-kBox, kBox}, {-kBox, kBox}})
                               .result_range(-1, 1)
                               .tolerance(Tolerance::absolute(
                                   tol::kWoodAbs, "albedo: each layer's error times its colour contrast, summed"));
  registry.add(position_extremes(composite));
  register_wood_gradients(registry);
}

}  // namespace criminowl::harness
