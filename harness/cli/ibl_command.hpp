// criminowl CLI: `criminowl ibl`, the image-based-lighting maps of an environment.
//
//   criminowl ibl --env FILE|builtin|uniform:R,G,B --out DIR [--size N] [--samples N]
//                 [--lut-size N] [--lut-samples N] [--mips N] [--irradiance-size N]
//
// Runs the GPU pipeline (harness/gpu/ibl.hpp) and writes, once everything is computed, into DIR
// (created if missing; each file written atomically):
//   environment.exr        the environment cube, level 0
//   irradiance.exr         irradiance / pi by convolution (a uniform environment of 1 gives 1)
//   sh_irradiance.exr      the same from the 9 SH coefficients (Ramamoorthi & Hanrahan 2001)
//   prefiltered_mip<M>.exr prefiltered specular mip M (faces of size N >> M, roughness M / (mips-1))
//   brdf_lut.exr           the split-sum LUT: R = scale, G = bias, B = 0; column i is NoV =
//                          (i + 0.5) / size, row j (from the top) roughness (j + 0.5) / size
//   sh9.csv                the 9 SH coefficients (index, r, g, b) in shBasis's order
// Each cube file is a horizontal strip of its six faces in GL order +X, -X, +Y, -Y, +Z, -Z
// (6 size x size); a face's row j (from the top) is GL's t = (j + 0.5) / size, its column i s.
// Prints the environment, the sanitised texels and the energy change, the renderer, the time per
// stage and the SH9 irradiance's error against the convolution. Bad options or input exit 2 with
// a message naming the option or the file, and nothing is written.
#pragma once

#include <iosfwd>
#include <string>

namespace criminowl::cli {

struct IblArgs {
  std::string env;
  std::string out;
  int size = 128;     // environment and prefiltered faces, a power of two
  int samples = 512;  // GGX samples per prefiltered texel
  int lut_size = 128;
  int lut_samples = 32768;   // GGX samples per LUT texel: a 128 LUT within 2e-3 of the integral
  int mips = 0;              // prefiltered mips; 0: min(6, log2(size) + 1)
  int irradiance_size = 32;  // irradiance cubes, at most --size
};

// Runs `ibl`; returns the exit code, throws on errors (main reports them, exit 2).
int ibl(const IblArgs& args, std::ostream& out);

}  // namespace criminowl::cli
