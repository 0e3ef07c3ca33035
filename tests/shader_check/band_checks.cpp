// The in-tree use of criminowl_add_shader_check: a user's GLSL function (glsl/shader_check/band.glsl,
// which includes criminowl's safesmoothstep) registered against its C++ mirror
// (include/shader_check/band.hpp). criminowl::check_main supplies main().
#include <criminowl/harness.hpp>

#include "shader_check/band.hpp"

namespace {

// Each ramp is safesmoothstep's own 1.5e-6 (glsl/criminowl/math/safesmoothstep.glsl) plus the
// rounding of its float edge center -/+ width: 0.5 ULP of a value <= 1 (6e-8) moves t by at most
// 6e-8 / width <= 1.2e-6 for width >= 0.05, times the ramp's slope 1.5: 1.8e-6. Two ramps: 6.6e-6.
constexpr double kBandAbs = 1e-5;

}  // namespace

void criminowl_register_checks(criminowl::harness::Registry& registry) {
  using namespace criminowl::harness;
  registry.add(define<float(float, float, float)>(
                   "band", "shader_check/band.glsl", {"x", "center", "width"},
                   [](auto x, auto center, auto width) { return shader_check::band(x, center, width); })
                   .domain({{0, 1}, {0.25, 0.75}, {0.05, 0.25}})
                   .generic_extremes(false)  // a width <= 0 or at FLT_MAX is outside the domain
                   .result_range(0, 1)
                   .tolerance(Tolerance::absolute(kBandAbs, "two ramps, each 1.5e-6 + 1.8e-6 for its rounded edge")));
}
