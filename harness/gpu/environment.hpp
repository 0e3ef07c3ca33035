// Environments for image-based lighting: an equirectangular RGB radiance image from a file, the
// built-in procedural studio, or a uniform colour; sanitised on load.
//
// Equirectangular convention (shared with glsl/criminowl/ibl and the CPU reference): texel (x, y)
// of a W x H image (W = 2H) covers u = (x + 0.5) / W, v = (y + 0.5) / H with row 0 at the top;
// the direction is  theta = pi v (0 = +y, up), phi = 2 pi u - pi,
//   d = (sin theta sin phi, cos theta, -sin theta cos phi),
// so the image centre (u = 0.5) looks down -z, u = 0.75 looks down +x, and the left and right
// edges meet at +z.
//
// Sanitising: real HDRIs carry texels no radiance can have: negative values (ringing of lossy
// compression around bright sources: the shared DWAB files reach -149) and NaN or Inf. Each bad
// channel becomes 0; the counts (per texel: a texel is counted once whatever the number of its bad
// channels) and the energy before and after are reported, so a user sees what the clean-up changed.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "harness/io/image_io.hpp"

namespace criminowl::harness {

// An RGB float image, channels interleaved, row 0 at the top; an environment when width = 2 height.
struct ImageRGB {
  int width = 0, height = 0;
  std::vector<float> texels;

  glm::vec3 at(int x, int y) const {
    const size_t i = (size_t(y) * size_t(width) + size_t(x)) * 3;
    return {texels[i], texels[i + 1], texels[i + 2]};
  }
};

struct SanitizeStats {
  size_t texels = 0;    // texels inspected
  size_t negative = 0;  // texels with a finite negative channel
  size_t nan = 0;       // texels with a NaN channel
  size_t inf = 0;       // texels with an infinite channel
  // Solid-angle-weighted mean Rec. 709 luminance of the environment (the irradiance a uniform
  // environment of this luminance would give, over pi). Before: over the finite channels as read,
  // negatives included; after: the sanitised image.
  double energy_before = 0, energy_after = 0;

  size_t changed() const { return negative + nan + inf; }
};

struct Environment {
  ImageRGB image;
  SanitizeStats stats;
  std::string description;  // "FILE (W x H)", "builtin studio (W x H)", "uniform 1,1,1"
};

// spec: a file path (EXR, HDR, anything OpenImageIO reads; it must be equirectangular, twice as
// wide as high), "builtin" (the procedural studio, builtin_width wide) or "uniform:R,G,B" (finite,
// non-negative). Throws ImageError naming the file or the spec and what was wrong.
Environment load_environment(const std::string& spec, int builtin_width = 1024);

// What load_environment makes of a decoded file (read_image's Image: width, height and channels
// >= 1, width x height x channels values): RGB, grey (1 or 2 channels) replicated, alpha and any
// further channels dropped; not yet sanitised. Throws ImageError naming `path` unless the image is
// twice as wide as high.
ImageRGB environment_rgb(const Image& image, const std::string& path);

// Replaces negative, NaN and Inf channels by 0; returns what it found and the energy change.
SanitizeStats sanitize(ImageRGB& image);

// Solid-angle-weighted mean luminance of an equirectangular image (finite channels only).
double equirect_mean_luminance(const ImageRGB& image);

// The built-in studio: a soft grey cyclorama with a warm key softbox (front left, high), a cool fill
// (front right, low), a rim light behind and a floor bounce. Smooth (no texel-sized features), peak
// radiance about 12, so small sample counts converge; width must be even and >= 16.
ImageRGB builtin_studio(int width);

// The studio's radiance in direction d (unit), the function builtin_studio() samples at texel
// centres: tests and the CPU reference can evaluate it exactly.
glm::dvec3 builtin_studio_radiance(const glm::dvec3& d);

// Equirect texel centre <-> direction, the convention above (double, for the CPU side).
glm::dvec3 equirect_direction(double u, double v);

}  // namespace criminowl::harness
