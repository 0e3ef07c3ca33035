// The CPU reference bake: the texels of harness/gpu/bake.hpp (layout and encodings in
// glsl/criminowl/owl/bake_wood.glsl) computed by the C++ mirror in double on every core. Voxel positions and
// the gradient's steps are formed in float exactly as the shader forms them, so the reference is
// the exact value for the GPU's inputs, as cpu64 is for `criminowl check`.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "criminowl/owl/bake_layout.hpp"

namespace criminowl::cpu_reference {

struct CpuVolume {
  glm::ivec3 resolution{0};
  std::vector<glm::dvec4> albedo_height;  // x fastest, then y, then z
  std::vector<glm::dvec4> gradient;       // empty when the settings ask for no gradient
  double seconds = 0;
  unsigned threads = 0;

  size_t index(int x, int y, int z) const {
    return (size_t(z) * size_t(resolution.y) + size_t(y)) * size_t(resolution.x) + size_t(x);
  }
};

// threads 0: one per hardware thread.
CpuVolume bake_wood(const owl::BakeSettings& settings, unsigned threads = 0);

// The point voxel (i, j, k) stands for, in float as bakeVoxelPosition computes it.
glm::vec3 voxel_position(const owl::BakeSettings& settings, glm::ivec3 voxel);

// The two texels at p (float inputs, double evaluation), as the shader computes them.
glm::dvec4 albedo_height_texel(const WoodParams& wood, glm::vec3 p, const owl::ChipEyeBias& chips = {});
glm::dvec4 gradient_texel(const WoodParams& wood, glm::vec3 p, const owl::ChipEyeBias& chips = {});

// The gradient a texel 1 encodes: direction (0.5 + 0.5 g/|g|) and magnitude |g| / (|g| + 8).
glm::dvec3 decode_gradient(const glm::dvec4& texel);

// The live height's gradient at p, what the live fragment stage shades with by default and the
// reference the baked gradient is measured against: woodd's analytic gradient in double, the chip
// cap biased at p (tests/wood/woodd_test.cpp checks it against central differences).
glm::dvec3 live_gradient(const WoodParams& wood, glm::dvec3 p, const owl::ChipEyeBias& chips = {});

// glsl/criminowl/owl/bake_wood.glsl's kBakeGradientScale.
constexpr double kBakeGradientScale = 8.0;

}  // namespace criminowl::cpu_reference
