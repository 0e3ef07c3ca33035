#include "harness/gpu/environment.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "criminowl/math/constants.hpp"
#include "harness/io/parse_number.hpp"

namespace criminowl::harness {

namespace {

using criminowl::kPi;
constexpr int kUniformWidth = 64;  // a constant image needs no resolution; 64 x 32 keeps it cheap

double luminance(double r, double g, double b) { return 0.2126 * r + 0.7152 * g + 0.0722 * b; }

// Solid angle of the texels of row y, over 4 pi: (2 pi / W)(pi / H) sin(theta) / (4 pi) per texel.
double row_weight(int y, int width, int height) {
  const double theta = kPi * (y + 0.5) / height;
  return (2 * kPi / width) * (kPi / height) * std::sin(theta) / (4 * kPi);
}

// "uniform:R,G,B": three finite non-negative numbers, nothing else.
glm::vec3 parse_uniform(const std::string& spec) {
  const std::string body = spec.substr(std::string("uniform:").size());
  const auto bad = [&](const std::string& why) {
    return ImageError("bad environment \"" + spec + "\": " + why + " (expected uniform:R,G,B, e.g. uniform:1,1,1)");
  };
  glm::vec3 colour(0);
  std::stringstream fields(body);
  std::string field;
  int count = 0;
  while (std::getline(fields, field, ',')) {
    if (count == 3) throw bad("more than three values");
    if (field.empty()) throw bad("empty value " + std::to_string(count + 1));
    float value = 0;
    try {
      value = parse_number<float>(field);
    } catch (const NumberError& e) {
      if (e.kind() == NumberError::Kind::not_a_number) throw bad(e.what());
      throw bad(in_quotes(field) + " is not a finite float");
    }
    if (value < 0) throw bad(in_quotes(field) + " is negative: radiance cannot be");
    colour[count++] = value;
  }
  if (!body.empty() && body.back() == ',') throw bad("empty value " + std::to_string(count + 1));
  if (count != 3) throw bad(std::to_string(count) + " value" + (count == 1 ? "" : "s"));
  return colour;
}

}  // namespace

ImageRGB environment_rgb(const Image& image, const std::string& path) {
  if (image.width != 2 * image.height) {
    throw ImageError("cannot use " + path + " as an environment: it is " + std::to_string(image.width) + " x " +
                     std::to_string(image.height) + ", an equirectangular image is twice as wide as high");
  }
  ImageRGB rgb;
  rgb.width = image.width;
  rgb.height = image.height;
  rgb.texels.resize(size_t(image.width) * size_t(image.height) * 3);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const size_t o = (size_t(y) * size_t(image.width) + size_t(x)) * 3;
      // Grey (1 or 2 channels: luminance, alpha) replicates; RGBA drops alpha.
      for (int c = 0; c < 3; ++c) rgb.texels[o + size_t(c)] = image.at(x, y, image.channels >= 3 ? c : 0);
    }
  }
  return rgb;
}

namespace {

// One soft rectangular light: centre direction, half extents (radians) along right and up, edge
// softness (radians), radiance.
struct SoftBox {
  glm::dvec3 centre, right, up;
  double half_width, half_height, softness;
  glm::dvec3 radiance;
};

SoftBox softbox(double azimuth, double elevation, double half_width, double half_height, double softness,
                glm::dvec3 radiance) {
  // azimuth 0 looks down -z, positive toward +x; elevation positive up.
  const glm::dvec3 c(std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
                     -std::cos(elevation) * std::cos(azimuth));
  const glm::dvec3 right = glm::normalize(glm::cross(c, glm::dvec3(0, 1, 0)));
  const glm::dvec3 up = glm::cross(right, c);
  return {c, right, up, half_width, half_height, softness, radiance};
}

double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

double softbox_weight(const SoftBox& box, const glm::dvec3& d) {
  const double forward = glm::dot(d, box.centre);
  if (forward <= 0) return 0;
  const double a = std::atan2(glm::dot(d, box.right), forward);
  const double b = std::atan2(glm::dot(d, box.up), forward);
  return (1 - smoothstep(box.half_width - box.softness, box.half_width + box.softness, std::abs(a))) *
         (1 - smoothstep(box.half_height - box.softness, box.half_height + box.softness, std::abs(b)));
}

const SoftBox kStudioLights[] = {
    softbox(-0.75, 0.55, 0.30, 0.40, 0.10, {12.0, 11.2, 10.0}),  // key: front left, high, warm
    softbox(0.95, 0.20, 0.55, 0.30, 0.20, {2.2, 2.5, 2.9}),      // fill: front right, low, cool
    softbox(2.70, 0.75, 0.12, 0.35, 0.06, {8.0, 8.0, 8.0}),      // rim: behind, high, narrow
};

}  // namespace

glm::dvec3 equirect_direction(double u, double v) {
  const double theta = kPi * v, phi = 2 * kPi * u - kPi;
  return {std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
}

glm::dvec3 builtin_studio_radiance(const glm::dvec3& d) {
  // Cyclorama: a grey that brightens toward the top; a darker warm floor with a soft horizon.
  const double horizon = smoothstep(-0.08, 0.08, d.y);
  const glm::dvec3 floor(0.10, 0.085, 0.07), wall(0.22, 0.22, 0.23), ceiling(0.45, 0.45, 0.47);
  glm::dvec3 radiance = floor + (wall + (ceiling - wall) * std::max(d.y, 0.0) - floor) * horizon;
  for (const auto& light : kStudioLights) radiance += light.radiance * softbox_weight(light, d);
  return radiance;
}

ImageRGB builtin_studio(int width) {
  if (width < 16 || width % 2 != 0) {
    throw ImageError("builtin environment width " + std::to_string(width) + ": expected an even number >= 16");
  }
  ImageRGB image;
  image.width = width;
  image.height = width / 2;
  image.texels.resize(size_t(image.width) * size_t(image.height) * 3);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const auto d = equirect_direction((x + 0.5) / image.width, (y + 0.5) / image.height);
      const auto radiance = builtin_studio_radiance(d);
      const size_t o = (size_t(y) * size_t(image.width) + size_t(x)) * 3;
      for (int c = 0; c < 3; ++c) image.texels[o + size_t(c)] = float(radiance[c]);
    }
  }
  return image;
}

double equirect_mean_luminance(const ImageRGB& image) {
  double sum = 0;
  for (int y = 0; y < image.height; ++y) {
    const double w = row_weight(y, image.width, image.height);
    double row = 0;
    for (int x = 0; x < image.width; ++x) {
      const size_t o = (size_t(y) * size_t(image.width) + size_t(x)) * 3;
      double rgb[3];
      for (int c = 0; c < 3; ++c) {
        const float v = image.texels[o + size_t(c)];
        rgb[c] = std::isfinite(v) ? double(v) : 0.0;
      }
      row += luminance(rgb[0], rgb[1], rgb[2]);
    }
    sum += row * w;
  }
  return sum;
}

SanitizeStats sanitize(ImageRGB& image) {
  SanitizeStats stats;
  stats.texels = size_t(image.width) * size_t(image.height);
  stats.energy_before = equirect_mean_luminance(image);
  for (size_t t = 0; t < stats.texels; ++t) {
    bool negative = false, nan = false, inf = false;
    for (size_t c = 0; c < 3; ++c) {
      float& v = image.texels[t * 3 + c];
      if (std::isnan(v)) {
        nan = true;
        v = 0;
      } else if (std::isinf(v)) {
        inf = true;
        v = 0;
      } else if (v < 0) {
        negative = true;
        v = 0;
      }
    }
    stats.negative += negative;
    stats.nan += nan;
    stats.inf += inf;
  }
  stats.energy_after = equirect_mean_luminance(image);
  return stats;
}

Environment load_environment(const std::string& spec, int builtin_width) {
  Environment env;
  if (spec.empty()) throw ImageError("empty environment (expected a file, builtin or uniform:R,G,B)");
  if (spec == "builtin") {
    env.image = builtin_studio(builtin_width);
    env.description =
        "builtin studio (" + std::to_string(env.image.width) + " x " + std::to_string(env.image.height) + ")";
  } else if (spec.rfind("uniform:", 0) == 0) {
    const auto colour = parse_uniform(spec);
    env.image.width = kUniformWidth;
    env.image.height = kUniformWidth / 2;
    env.image.texels.resize(size_t(kUniformWidth) * size_t(kUniformWidth / 2) * 3);
    for (size_t i = 0; i < env.image.texels.size(); ++i) env.image.texels[i] = colour[int(i % 3)];
    env.description = "uniform " + spec.substr(8);
  } else {
    env.image = environment_rgb(read_image(spec), spec);
    env.description = spec + " (" + std::to_string(env.image.width) + " x " + std::to_string(env.image.height) + ")";
  }
  env.stats = sanitize(env.image);
  return env;
}

}  // namespace criminowl::harness
