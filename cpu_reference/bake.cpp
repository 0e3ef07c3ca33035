#include "cpu_reference/bake.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "criminowl/wood/wood.hpp"
#include "criminowl/wood/woodd.hpp"

namespace criminowl::cpu_reference {

glm::vec3 voxel_position(const owl::BakeSettings& s, glm::ivec3 voxel) {
  // uBoundsLo + (voxel + 0.5) / vec3(uResolution) * (uBoundsHi - uBoundsLo), in float, in that order.
  const glm::vec3 t = (glm::vec3(voxel) + 0.5f) / glm::vec3(s.resolution);
  return s.bounds.lo + t * (s.bounds.hi - s.bounds.lo);
}

glm::dvec3 live_gradient(const WoodParams& wood, glm::dvec3 p, const owl::ChipEyeBias& chips) {
  const glm::dvec4 hd = woodd(p, owl::owl_wood_params(wood, p, chips));
  return {hd.y, hd.z, hd.w};
}

glm::dvec4 albedo_height_texel(const WoodParams& wood, glm::vec3 p, const owl::ChipEyeBias& chips) {
  const glm::dvec4 w = owl::owl_wood(glm::dvec3(p), wood, chips);
  return {w.x, w.y, w.z, 0.5 + 0.5 * w.w};
}

glm::dvec4 gradient_texel(const WoodParams& wood, glm::vec3 p, const owl::ChipEyeBias& chips) {
  const glm::dvec3 g = live_gradient(wood, glm::dvec3(p), chips);
  const double magnitude = glm::length(g);
  const glm::dvec3 direction = magnitude > 0 ? g / magnitude : glm::dvec3(0);
  return {0.5 + 0.5 * direction.x, 0.5 + 0.5 * direction.y, 0.5 + 0.5 * direction.z,
          magnitude / (magnitude + kBakeGradientScale)};
}

glm::dvec3 decode_gradient(const glm::dvec4& texel) {
  const glm::dvec3 direction = glm::dvec3(texel) * 2.0 - 1.0;
  const double length = glm::length(direction);
  const double w = std::clamp(texel.w, 0.0, 0.999);  // as bakeDecodeGradient: w = 1 would be an infinite gradient
  const double magnitude = kBakeGradientScale * w / (1.0 - w);
  return length > 0 ? direction / length * magnitude : glm::dvec3(0);
}

CpuVolume bake_wood(const owl::BakeSettings& s, unsigned threads) {
  CpuVolume volume;
  volume.resolution = s.resolution;
  const size_t count = size_t(s.resolution.x) * size_t(s.resolution.y) * size_t(s.resolution.z);
  volume.albedo_height.resize(count);
  if (s.gradient) volume.gradient.resize(count);
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  volume.threads = threads;

  const auto start = std::chrono::steady_clock::now();
  std::atomic<int> next_slice{0};
  const auto worker = [&] {
    for (int z; (z = next_slice.fetch_add(1)) < s.resolution.z;) {
      for (int y = 0; y < s.resolution.y; ++y) {
        for (int x = 0; x < s.resolution.x; ++x) {
          const glm::vec3 p = voxel_position(s, {x, y, z});
          const size_t i = volume.index(x, y, z);
          volume.albedo_height[i] = albedo_height_texel(s.wood, p, s.chips);
          if (s.gradient) volume.gradient[i] = gradient_texel(s.wood, p, s.chips);
        }
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& thread : pool) thread.join();
  volume.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return volume;
}

}  // namespace criminowl::cpu_reference
