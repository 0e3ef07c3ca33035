// Fuzz target environment: environment loading after the decoder (harness/gpu/environment.hpp):
// a decoded image of any size and channel count made RGB (environment_rgb) and sanitised
// (sanitize), and the `uniform:R,G,B` spec (load_environment). The decoder itself is OpenImageIO's,
// fuzzed by OSS-Fuzz.
//
// Input: either a spec starting with "uniform:", or a synthetic header (width - 1 and height - 1
// as 16-bit little-endian numbers, channels - 1 in the low 3 bits of a byte: 1 to 8 channels)
// followed by the texel values as raw 32-bit floats (any bits: negative, NaN, Inf, denormal),
// repeated to fill the image (zeros when none). An image has at most kMaxValues values, so that
// each run stays fast. Documented errors: ImageError.
#pragma once

#include <cmath>
#include <cstring>
#include <string>

#include "harness/gpu/environment.hpp"
#include "harness/io/image_io.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace criminowl::fuzz {

namespace environment_detail {

constexpr size_t kMaxValues = size_t(1) << 18;

// What sanitize promises: every channel finite and >= 0 after, the counts within the texels, and
// the energy unchanged when nothing was.
inline void check_sanitized(const harness::ImageRGB& image, const harness::SanitizeStats& stats) {
  require(stats.texels == size_t(image.width) * size_t(image.height), "sanitize: texel count");
  require(stats.negative <= stats.texels && stats.nan <= stats.texels && stats.inf <= stats.texels,
          "sanitize: more bad texels than texels");
  for (const float v : image.texels)
    require(std::isfinite(v) && v >= 0, "sanitize left a negative or non-finite value");
  require(std::isfinite(stats.energy_after) && stats.energy_after >= 0, "sanitize: energy after not finite and >= 0");
  if (stats.changed() == 0) require(stats.energy_after == stats.energy_before, "sanitize changed a clean image");
}

inline void decoded(const uint8_t* data, size_t size) {
  if (size < 5) return;
  harness::Image image;
  image.width = 1 + (data[0] | data[1] << 8);
  image.height = 1 + (data[2] | data[3] << 8);
  image.channels = 1 + (data[4] & 7);
  const size_t values = size_t(image.width) * size_t(image.height) * size_t(image.channels);
  if (values > kMaxValues) return;
  image.texels.assign(values, 0.0f);
  const size_t given = (size - 5) / sizeof(float);
  for (size_t i = 0; given > 0 && i < values; ++i)
    std::memcpy(&image.texels[i], data + 5 + (i % given) * sizeof(float), sizeof(float));
  try {
    harness::ImageRGB rgb = harness::environment_rgb(image, "fuzz.exr");
    require(rgb.width == image.width && rgb.height == image.height, "environment_rgb: size changed");
    require(rgb.texels.size() == size_t(rgb.width) * size_t(rgb.height) * 3, "environment_rgb: texel count");
    check_sanitized(rgb, harness::sanitize(rgb));
  } catch (const harness::ImageError& e) {
    require_names(e.what(), "fuzz.exr");
  }
}

inline void uniform(const std::string& spec) {
  try {
    const harness::Environment env = harness::load_environment(spec);
    require(env.stats.changed() == 0, "uniform: a colour that needed sanitising");
    check_sanitized(env.image, env.stats);
  } catch (const harness::ImageError& e) {
    require_names(e.what(), "uniform:");
  }
}

}  // namespace environment_detail

inline int fuzz_environment(const uint8_t* data, size_t size) {
  const std::string_view input = as_text(data, size);
  if (input.rfind("uniform:", 0) == 0)
    environment_detail::uniform(std::string(input));
  else
    environment_detail::decoded(data, size);
  return 0;
}

}  // namespace criminowl::fuzz
