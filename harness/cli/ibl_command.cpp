// criminowl CLI: `criminowl ibl` (see ibl_command.hpp).
#include "harness/cli/ibl_command.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "criminowl/ibl/iblConstants.hpp"
#include "harness/io/atomic_file.hpp"
#include "harness/gpu/environment.hpp"
#include "harness/core/gl_context.hpp"
#include "harness/gpu/ibl.hpp"
#include "harness/io/image_io.hpp"
#include "harness/core/shader.hpp"

namespace criminowl::cli {

namespace {

namespace fs = std::filesystem;
using harness::CubeImage;

void require(bool ok, const std::string& option, int value, const std::string& expected) {
  if (!ok) throw std::invalid_argument("ibl " + option + " " + std::to_string(value) + ": expected " + expected);
}

bool power_of_two(int v) { return v > 0 && (v & (v - 1)) == 0; }

int log2_int(int v) {
  int l = 0;
  while ((1 << (l + 1)) <= v) ++l;
  return l;
}

// The six faces side by side (GL order), RGB.
std::vector<float> strip(const CubeImage& cube) {
  const size_t s = size_t(cube.size);
  std::vector<float> out(6 * s * s * 3);
  for (size_t f = 0; f < 6; ++f)
    for (size_t j = 0; j < s; ++j)
      for (size_t i = 0; i < s; ++i)
        for (size_t c = 0; c < 3; ++c) out[(j * 6 * s + f * s + i) * 3 + c] = cube.faces[f][(j * s + i) * 3 + c];
  return out;
}

void write_cube(harness::AtomicFileSet& files, const fs::path& path, const CubeImage& cube) {
  const std::vector<float> data = strip(cube);
  harness::AtomicFile& file = files.add(path.string());
  harness::write_exr(file, 6 * cube.size, cube.size, 3, data.data());
  file.finish();
}

// SH irradiance against the convolution, relative to max(texel, the convolution's mean).
struct ShError {
  double max_relative = 0, mean_relative = 0;
};

ShError sh_error(const CubeImage& convolution, const CubeImage& sh) {
  double mean = 0;
  size_t n = 0;
  for (const auto& f : convolution.faces)
    for (float v : f) mean += v, ++n;
  mean /= double(n);
  ShError e;
  for (size_t f = 0; f < 6; ++f)
    for (size_t t = 0; t < convolution.faces[f].size(); ++t) {
      const double a = convolution.faces[f][t], b = sh.faces[f][t];
      const double r = std::abs(a - b) / std::max(std::abs(a), mean);
      e.max_relative = std::max(e.max_relative, r);
      e.mean_relative += r / double(n);
    }
  return e;
}

// Every option checked before any work; the maps' parameters from them.
harness::IblParams checked_params(const IblArgs& args) {
  require(power_of_two(args.size) && args.size >= 4 && args.size <= harness::kIblMaxFaceSize, "--size", args.size,
          "a power of two from 4 to " + std::to_string(harness::kIblMaxFaceSize));
  require(args.samples >= 1 && args.samples <= criminowl::kIblMaxSamples, "--samples", args.samples,
          "1.." + std::to_string(criminowl::kIblMaxSamples));
  require(args.lut_size >= 1 && args.lut_size <= harness::kIblMaxLutSize, "--lut-size", args.lut_size,
          "1.." + std::to_string(harness::kIblMaxLutSize));
  require(args.lut_samples >= 1 && args.lut_samples <= criminowl::kIblMaxSamples, "--lut-samples", args.lut_samples,
          "1.." + std::to_string(criminowl::kIblMaxSamples));
  const int max_mips = log2_int(args.size) + 1;
  require(args.mips >= 0 && args.mips <= max_mips, "--mips", args.mips,
          "1.." + std::to_string(max_mips) + " for --size " + std::to_string(args.size) + " (0: the default)");
  require(args.irradiance_size >= 1 && args.irradiance_size <= args.size, "--irradiance-size", args.irradiance_size,
          "1.." + std::to_string(args.size) + " (at most --size)");
  if (args.out.empty()) throw std::invalid_argument("ibl --out: expected a directory");
  const fs::path dir = args.out;
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw std::invalid_argument("ibl --out " + args.out + ": exists and is not a directory");

  harness::IblParams params;
  params.face_size = args.size;
  params.prefilter_mips = args.mips > 0 ? args.mips : std::min(6, max_mips);
  params.prefilter_samples = args.samples;
  params.irradiance_size = args.irradiance_size;
  // The convolution sums the level closest to 32 x 32 (the irradiance is smooth; 6 * 32^2 texels
  // per output texel).
  params.irradiance_source_size = std::min(args.size, 32);
  params.lut_size = args.lut_size;
  params.lut_samples = args.lut_samples;
  return params;
}

// DIR/*.exr and sh9.csv, all of them or none; returns how many.
size_t write_maps(const fs::path& dir, const harness::IblMaps& maps) {
  fs::create_directories(dir);
  harness::AtomicFileSet files;
  write_cube(files, dir / "environment.exr", maps.environment);
  write_cube(files, dir / "irradiance.exr", maps.irradiance);
  write_cube(files, dir / "sh_irradiance.exr", maps.sh_irradiance);
  for (size_t m = 0; m < maps.prefiltered.size(); ++m)
    write_cube(files, dir / ("prefiltered_mip" + std::to_string(m) + ".exr"), maps.prefiltered[m]);
  {
    std::vector<float> lut(size_t(maps.lut_size) * size_t(maps.lut_size) * 3, 0.0f);
    for (size_t t = 0; t < size_t(maps.lut_size) * size_t(maps.lut_size); ++t) {
      lut[t * 3] = maps.lut[t * 2];
      lut[t * 3 + 1] = maps.lut[t * 2 + 1];
    }
    harness::write_exr(files.add((dir / "brdf_lut.exr").string()), maps.lut_size, maps.lut_size, 3, lut.data());
  }
  {
    std::ostream& csv = files.add((dir / "sh9.csv").string()).stream();
    csv << "index,r,g,b\n" << std::setprecision(9);
    for (size_t i = 0; i < 9; ++i)
      csv << i << "," << maps.sh9[i].x << "," << maps.sh9[i].y << "," << maps.sh9[i].z << "\n";
  }
  return files.commit().size();
}

void print_report(std::ostream& out, const harness::Environment& env, const harness::IblMaps& maps,
                  const harness::IblParams& params, const fs::path& dir, size_t written) {
  const ShError sh = sh_error(maps.irradiance, maps.sh_irradiance);
  const auto& s = env.stats;
  const double change = s.energy_before != 0 ? 100.0 * (s.energy_after - s.energy_before) / s.energy_before : 0.0;
  const auto& t = maps.times;
  out << "environment: " << env.description << "\n"
      << "sanitised: " << s.changed() << " of " << s.texels << " texels (" << s.negative << " negative, " << s.nan
      << " NaN, " << s.inf << " Inf)\n"
      << "energy (mean luminance): " << s.energy_before << " -> " << s.energy_after << " (" << std::showpos << change
      << std::noshowpos << "%)\n"
      << "renderer: " << maps.renderer << "\n"
      << "maps: environment " << params.face_size << ", irradiance " << params.irradiance_size << " (from "
      << params.irradiance_source_size << "), " << params.prefilter_mips << " prefiltered mips x "
      << params.prefilter_samples << " samples, LUT " << params.lut_size << " x " << params.lut_samples << " samples\n"
      << std::fixed << std::setprecision(1) << "time (ms, glFinish-bracketed): upload " << t.upload << ", cube "
      << t.cube << ", irradiance " << t.irradiance << ", sh9 " << t.sh9 << ", prefilter " << t.prefilter << ", lut "
      << t.lut << ", read back " << t.readback << ", total " << t.total() << "\n"
      << std::defaultfloat << std::setprecision(3) << "SH9 irradiance vs convolution: max relative " << sh.max_relative
      << ", mean relative " << sh.mean_relative << "\n"
      << "wrote: " << dir.string() << " (" << written << " files)\n";
}

}  // namespace

int ibl(const IblArgs& args, std::ostream& out) {
  const harness::IblParams params = checked_params(args);
  const harness::Environment env = harness::load_environment(args.env);
  harness::GlContext& ctx = harness::shared_headless_context();
  const harness::ShaderLibrary library;
  const harness::IblMaps maps =
      harness::run_ibl(ctx, library, env.image.width, env.image.height, env.image.texels, params);
  const fs::path dir = args.out;
  print_report(out, env, maps, params, dir, write_maps(dir, maps));
  return 0;
}

}  // namespace criminowl::cli
