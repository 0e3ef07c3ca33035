// criminowl harness: the image-based-lighting pipeline on the GPU (split-sum, Karis 2013).
//
//   equirect (RGB float, row 0 = +Y)  --render each face through a framebuffer-->  environment
//   cube (RGBA32F, full mip chain)  --convolution-->  irradiance cube (E / pi)
//                                   --SH9 projection (compute, double sums)-->  9 coefficients
//                                       --Ramamoorthi & Hanrahan Eq. 13-->  SH irradiance cube
//                                   --GGX importance sampling, filtered IS-->  prefiltered mips
//   split-sum BRDF LUT (RG32F: R = scale, G = bias; NoV along x, roughness along y)
//
// The passes are glsl/owl/ibl_*; the math they call is the library (glsl/criminowl/ibl/). Every
// output is read back into IblMaps, so tests and the CLI work on plain arrays; the GL objects live
// only inside run_ibl. cpu_reference/ibl.hpp computes the same integrals in double.
#pragma once

#include <array>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace criminowl::harness {

class GlContext;
class ShaderLibrary;

// Sizes and sample counts. validate() names the field that is out of range.
struct IblParams {
  int face_size = 128;              // environment cube and prefiltered mip 0: texels per face edge
  int prefilter_mips = 6;           // mip m has roughness m / (mips - 1); at most log2(face) + 1
  int prefilter_samples = 512;      // GGX samples per prefiltered texel (roughness > 0)
  int irradiance_size = 32;         // irradiance and SH irradiance cubes
  int irradiance_source_size = 32;  // the environment level the convolution and SH9 sum over
  int lut_size = 128;               // the LUT is lut_size x lut_size
  int lut_samples = 32768;          // GGX samples per LUT texel (Karis's estimator converges slowly at
                                    // grazing NoV: 32768 keep a 128 x 128 LUT's first column, NoV =
                                    // 1/256, within 1.5e-3 of the integral; 16384 leave 2.1e-3)
  bool filtered = true;             // prefilter by filtered importance sampling (each sample reads the
                                    // mip its pdf picks, Krivanek & Colbert 2008); false: plain
                                    // importance sampling of level 0 (the benchmark's baseline)

  // Throws std::invalid_argument naming the field, its value and the allowed range. max_cube and
  // max_texture are the context's GL_MAX_CUBE_MAP_TEXTURE_SIZE and GL_MAX_TEXTURE_SIZE.
  void validate(int max_cube = 16384, int max_texture = 16384) const;
  // The roughness prefiltered mip m is integrated for.
  float mip_roughness(int mip) const;
};

// The largest sizes validate() accepts whatever the GL limits: beyond them one RGBA32F cube or LUT
// needs more than 400 MB and llvmpipe takes minutes.
constexpr int kIblMaxFaceSize = 2048;
constexpr int kIblMaxLutSize = 4096;

// A cube map read back: six faces in GL order (+X, -X, +Y, -Y, +Z, -Z), RGB floats, row j of a
// face at t = (j + 0.5) / size (the order GL uploads and reads back).
struct CubeImage {
  int size = 0;
  std::array<std::vector<float>, 6> faces;

  glm::vec3 texel(int face, int i, int j) const;
  // The unit direction through the centre of texel (i, j) of face (GL's convention, Table 8.19).
  glm::dvec3 direction(int face, int i, int j) const;
};

// Wall-clock milliseconds per stage, each bracketed by glFinish (timer queries read 0 on llvmpipe).
struct IblTimes {
  double upload = 0, cube = 0, irradiance = 0, sh9 = 0, prefilter = 0, lut = 0, readback = 0;
  double total() const { return upload + cube + irradiance + sh9 + prefilter + lut + readback; }
};

struct IblMaps {
  IblParams params;
  CubeImage environment;               // level 0 of the environment cube
  CubeImage irradiance;                // E / pi by convolution
  CubeImage sh_irradiance;             // E / pi from the SH9 coefficients
  std::array<glm::vec3, 9> sh9{};      // RGB coefficients in shBasis's order
  std::vector<CubeImage> prefiltered;  // mip m: face_size >> m, roughness mip_roughness(m)
  int lut_size = 0;
  std::vector<float> lut;  // RG per texel, row j = roughness (j + 0.5) / size
  IblTimes times;
  std::string renderer;  // GL_RENDERER of the context that ran it

  glm::vec2 lut_texel(int i, int j) const;
};

// Runs the pipeline on an equirect image (width x height RGB floats, row 0 at the top; finite,
// non-negative: what harness/environment.hpp's loader delivers) in the current context of ctx.
// Throws std::invalid_argument for bad parameters or image sizes, ShaderError for a shader that
// fails to build, std::runtime_error naming the stage for a GL error.
IblMaps run_ibl(GlContext& ctx, const ShaderLibrary& library, int width, int height, const std::vector<float>& rgb,
                const IblParams& params = {});

// An equirect image of width x height from a radiance function of the unit direction, with the
// pipeline's convention (texel (x, y) centred on equirectToDir((x + 0.5) / width, (y + 0.5) / height)).
template <class F>
std::vector<float> make_equirect(int width, int height, F radiance);

}  // namespace criminowl::harness

#include "criminowl/ibl/equirect.hpp"

namespace criminowl::harness {

template <class F>
std::vector<float> make_equirect(int width, int height, F radiance) {
  std::vector<float> rgb(size_t(width) * size_t(height) * 3);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const glm::dvec3 d = criminowl::equirectToDir(glm::dvec2((x + 0.5) / width, (y + 0.5) / height));
      const glm::dvec3 l = radiance(d);
      for (int c = 0; c < 3; ++c) rgb[(size_t(y) * size_t(width) + size_t(x)) * 3 + size_t(c)] = float(l[c]);
    }
  }
  return rgb;
}

}  // namespace criminowl::harness
