#include "cpu_reference/shade.hpp"

#include <algorithm>
#include <cmath>

#include "cpu_reference/bake.hpp"
#include "criminowl/color/tonemapACES.hpp"
#include "criminowl/wood/woodd.hpp"
#include "criminowl/geometry/eyeDisplacement.hpp"
#include "criminowl/ibl/cubeFaceToDir.hpp"
#include "criminowl/math/safenormalize.hpp"
#include "criminowl/owl/owl_shade.hpp"
#include "criminowl/owl/owl_wood.hpp"

namespace criminowl::cpu_reference {

namespace {

// The direction through face coordinates (sc, tc) in [-1, 1] or beyond (the face's plane extended):
// GL 4.5 Table 8.19 inverted.
glm::dvec3 face_plane_direction(int face, double sc, double tc) {
  switch (face) {
    case 0: return {1, -tc, -sc};
    case 1: return {-1, -tc, sc};
    case 2: return {sc, 1, tc};
    case 3: return {sc, -1, -tc};
    case 4: return {sc, -tc, 1};
    default: return {-sc, -tc, -1};
  }
}

// Texel (i, j) of a face, or, past its edge, the texel of the neighbouring face that the extended
// plane's texel centre projects onto (seamless filtering reads across the edge).
glm::dvec3 fetch(const owl::CubeImage& cube, int face, int i, int j) {
  const int n = cube.size;
  if (i < 0 || j < 0 || i >= n || j >= n) {
    const double sc = 2.0 * (i + 0.5) / n - 1.0, tc = 2.0 * (j + 0.5) / n - 1.0;
    const glm::dvec3 fst = dirToCubeFace(face_plane_direction(face, sc, tc));
    face = int(fst.x);
    i = std::clamp(int(std::floor(fst.y * n)), 0, n - 1);
    j = std::clamp(int(std::floor(fst.z * n)), 0, n - 1);
  }
  return glm::dvec3(cube.texel(face, i, j));
}

}  // namespace

glm::dvec3 sample_cube(const owl::CubeImage& cube, const glm::dvec3& dir) {
  const glm::dvec3 fst = dirToCubeFace(dir);
  const int face = int(fst.x);
  const double u = fst.y * cube.size - 0.5, v = fst.z * cube.size - 0.5;
  const int i = int(std::floor(u)), j = int(std::floor(v));
  const double a = u - i, b = v - j;
  return glm::mix(glm::mix(fetch(cube, face, i, j), fetch(cube, face, i + 1, j), a),
                  glm::mix(fetch(cube, face, i, j + 1), fetch(cube, face, i + 1, j + 1), a), b);
}

glm::dvec3 sample_cube_lod(const std::vector<owl::CubeImage>& mips, const glm::dvec3& dir, double lod) {
  const double l = std::clamp(lod, 0.0, double(mips.size() - 1));
  const int l0 = int(std::floor(l));
  const int l1 = std::min(l0 + 1, int(mips.size()) - 1);
  const double f = l - l0;
  const glm::dvec3 c0 = sample_cube(mips[size_t(l0)], dir);
  return f > 0 ? glm::mix(c0, sample_cube(mips[size_t(l1)], dir), f) : c0;
}

glm::dvec2 sample_lut(const owl::IblMaps& ibl, double nov, double roughness) {
  const int n = ibl.lut_size;
  const double u = std::clamp(nov, 0.0, 1.0) * n - 0.5, v = std::clamp(roughness, 0.0, 1.0) * n - 0.5;
  const int i = int(std::floor(u)), j = int(std::floor(v));
  const double a = u - i, b = v - j;
  const auto at = [&](int x, int y) {
    return glm::dvec2(ibl.lut_texel(std::clamp(x, 0, n - 1), std::clamp(y, 0, n - 1)));
  };
  return glm::mix(glm::mix(at(i, j), at(i + 1, j), a), glm::mix(at(i, j + 1), at(i + 1, j + 1), a), b);
}

glm::dvec4 sample_dense(const std::vector<float>& texels, const owl::BakeSettings& s, const glm::vec3& p) {
  const glm::ivec3 r = s.resolution;
  const glm::dvec3 uvw =
      glm::clamp((glm::dvec3(p) - glm::dvec3(s.bounds.lo)) / glm::dvec3(s.bounds.hi - s.bounds.lo), 0.0, 1.0);
  const glm::dvec3 x = uvw * glm::dvec3(r) - 0.5;
  const glm::ivec3 i0(glm::floor(x));
  const glm::dvec3 f = x - glm::dvec3(i0);
  const auto at = [&](int a, int b, int c) {
    a = std::clamp(a, 0, r.x - 1);
    b = std::clamp(b, 0, r.y - 1);
    c = std::clamp(c, 0, r.z - 1);
    const size_t k = ((size_t(c) * size_t(r.y) + size_t(b)) * size_t(r.x) + size_t(a)) * 4;
    return glm::dvec4(texels[k], texels[k + 1], texels[k + 2], texels[k + 3]);
  };
  glm::dvec4 result(0);
  for (int dz = 0; dz < 2; ++dz)
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx) {
        const double w = (dx ? f.x : 1 - f.x) * (dy ? f.y : 1 - f.y) * (dz ? f.z : 1 - f.z);
        result += w * at(i0.x + dx, i0.y + dy, i0.z + dz);
      }
  return result;
}

glm::dvec3 shade_pixel(const ShadeScene& scene, const owl::RenderParams& params, const ShadeInput& in) {
  using glm::dvec3;
  const owl::ShadeParams& sh = params.shade;
  const dvec3 rest_position(in.rest_position), rest_normal(in.rest_normal), normal(in.normal), view(in.view);

  glm::dvec4 albedo_height;
  dvec3 gradient;
  if (scene.baked()) {
    const glm::dvec4 t0 = sample_dense(scene.bake_albedo_height, scene.bake, in.rest_position);
    albedo_height = {t0.x, t0.y, t0.z, 2.0 * t0.w - 1.0};
    gradient = decode_gradient(sample_dense(scene.bake_gradient, scene.bake, in.rest_position));
  } else {
    owl::ChipEyeBias chips{scene.eyes, sh.chip_eye_bias, sh.chip_eye_reach};
    if (scene.analytic_gradient) {
      dvec3 albedo;
      const glm::dvec4 hd = woodd(rest_position, owl::owl_wood_params(params.wood, rest_position, chips), albedo);
      albedo_height = glm::dvec4(albedo, hd.x);
      gradient = dvec3(hd.y, hd.z, hd.w);
    } else {
      albedo_height = owl::owl_wood(rest_position, params.wood, chips);
      gradient = owl::owl_wood_gradient<double>(in.rest_position, glm::vec3(scene.live_step), params.wood, chips);
    }
  }

  double displacement = 0;
  for (size_t i = 0; i < std::min<size_t>(scene.eyes.size(), 4); ++i) {
    const EyeFrame& e = scene.eyes[i];
    const owl::EyePattern& ep = params.eyes;
    displacement +=
        eyeDisplacement(rest_position, dvec3(e.centre), dvec3(e.axis), dvec3(e.up), double(e.radius), double(ep.fuzz),
                        double(ep.gap), double(ep.thickness), double(ep.warp), double(ep.exponent), double(ep.depth));
  }
  const dvec3 albedo = dvec3(albedo_height) * (1.0 - std::clamp(double(sh.groove_darkening), 0.0, 1.0) *
                                                         owl::owlGroove(displacement, double(params.eyes.depth)));

  const dvec3 n = owl::owlBumpedNormal(rest_normal, normal, gradient, double(sh.bump));
  const double roughness = owl::owlRoughness(double(sh.roughness), double(sh.chip_roughness), albedo_height.w);
  const double nov = std::clamp(glm::dot(n, view), 0.0, 1.0);
  const dvec3 r = glm::reflect(-view, n);
  const double rotation = double(glm::radians(std::isfinite(sh.env_rotation) ? sh.env_rotation : 0.0f));
  const owl::IblMaps& ibl = *scene.ibl;
  const dvec3 irradiance = sample_cube(ibl.irradiance, owl::owlEnvDirection(n, rotation));
  const dvec3 prefiltered = sample_cube_lod(ibl.prefiltered, owl::owlEnvDirection(r, rotation),
                                            owl::owlSpecularLod(roughness, double(ibl.prefiltered.size())));
  const glm::dvec2 brdf = sample_lut(ibl, nov, roughness);
  const dvec3 radiance = double(sh.env_intensity) *
                         owl::owlShade(albedo, double(sh.metallic), double(sh.specular), irradiance, prefiltered, brdf,
                                       owl::owlAmbientOcclusion(double(in.ao), double(sh.ao_strength)));
  return exposeEV(radiance, double(sh.exposure));
}

}  // namespace criminowl::cpu_reference
