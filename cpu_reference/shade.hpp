// criminowl CPU reference: shading one pixel of the owl in double, from the G-buffer the GPU read
// back (rest position, rest normal, morphed normal, view vector, interpolated AO): what "CPU-verified"
// means for the whole owl. Every step is the C++ mirror of the GPU's: the wood (criminowl/owl/owl_wood.hpp,
// the chips' eye bias included) live by the same central differences, or the baked dense volume
// sampled trilinearly from its read-back texels; the eye grooves (eyeDisplacement); the bump and the
// split-sum shading (criminowl/owl/owl_shade.hpp); the environment maps (IblMaps, read back) sampled as GL
// samples them: seamless bilinear cube filtering (GL 4.5 section 8.13.1), linear between mips, the
// LUT bilinear, clamped to the edge.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "criminowl/owl/bake_layout.hpp"
#include "criminowl/owl/cube_image.hpp"
#include "criminowl/owl/morph_mesh.hpp"
#include "criminowl/owl/render_params.hpp"

namespace criminowl::cpu_reference {

// What the fragment stage read, on the CPU.
struct ShadeScene {
  const owl::IblMaps* ibl = nullptr;
  std::vector<EyeFrame> eyes;  // the mesh's, at most 4
  float live_step = 0;         // OwlRenderer::live_step()
  // Live wood's gradient: analytic (woodd, RenderOptions::wood_gradient's default) or by central
  // differences of live_step (WoodGradient::Taps).
  bool analytic_gradient = true;
  // Baked (dense) wood: the textures as read_volume returns them; empty for live wood.
  owl::BakeSettings bake;
  std::vector<float> bake_albedo_height, bake_gradient;
  bool baked() const { return !bake_albedo_height.empty(); }
};

// One G-buffer record.
struct ShadeInput {
  glm::vec3 rest_position, rest_normal, normal, view;
  float ao = 1;
};

// Linear radiance with the exposure applied: what owl.frag writes to location 0 without uDisplay.
glm::dvec3 shade_pixel(const ShadeScene& scene, const owl::RenderParams& params, const ShadeInput& in);

// GL's seamless bilinear lookup of one cube level along a direction (not necessarily unit).
glm::dvec3 sample_cube(const owl::CubeImage& cube, const glm::dvec3& dir);
// Linear between the two mips around lod (clamped to the chain), as GL_LINEAR_MIPMAP_LINEAR.
glm::dvec3 sample_cube_lod(const std::vector<owl::CubeImage>& mips, const glm::dvec3& dir, double lod);
// The BRDF LUT, bilinear, clamped to the edge: (scale, bias) at (NoV, roughness).
glm::dvec2 sample_lut(const owl::IblMaps& ibl, double nov, double roughness);
// The dense volume (RGBA texels, x fastest), trilinear, clamped to the edge, at object point p.
glm::dvec4 sample_dense(const std::vector<float>& texels, const owl::BakeSettings& settings, const glm::vec3& p);

}  // namespace criminowl::cpu_reference
