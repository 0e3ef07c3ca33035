// The wood bake's shared part (included by bake_wood_slice.frag and bake_wood.comp): which point
// a voxel stands for, and the two texels it stores.
//
// Dense layout: the output texture is the volume, output voxel = volume voxel.
// Sparse layout (criminowl/owl/bake_sample.glsl explains the lookup): the output texture is a brick atlas of
// slots, each slot (kBrick + 1)^3 texels: brick b's voxels b kBrick ... b kBrick + kBrick (clamped
// to the volume), its own and the next brick's first layer as a one-voxel apron on the high side
// (neighbouring bricks share that layer), so the trilinear footprint of a lookup, which picks the
// brick of its low corner, never reads another slot. Slot s sits at atlas slot coordinates
// (s mod A_x, s / A_x mod A_y, s / (A_x A_y)); the SSBO bakeSlotBrick[s] names the brick it holds.
//
// Voxel (i, j, k) of an N_x x N_y x N_z volume over the box [uBoundsLo, uBoundsHi] is the point at
// its centre, lo + (ijk + 0.5) / N (hi - lo): the texel centre a trilinear lookup at that point
// returns exactly.
//
// Texel 0, albedo + height: the wood's albedo in .rgb and its height h in [-1, 1] stored as
// 0.5 + 0.5 h in .a, so that one encoding fits every format (RGBA8 is unsigned normalised).
// Texel 1, height gradient: h's analytic gradient at the voxel's point (woodd, the live wood's
//   default, so that baked and live normals are the same function sampled), g = grad h,
// stored as direction and magnitude, both bounded whatever the noise's frequency:
//   .xyz = 0.5 + 0.5 g / |g|  (0.5 when |g| = 0: no direction),  .w = |g| / (|g| + kBakeGradientScale)
// decoded by bakeDecodeGradient in criminowl/owl/bake_sample.glsl (|g| = s w / (1 - w)). kBakeGradientScale puts |g| = 8, typical
// of the default wood's veins, at w = 0.5, where RGBA8 resolves the magnitude to about 1.6%.
#ifndef OWL_BAKE_WOOD
#define OWL_BAKE_WOOD

#include "criminowl/owl/owl_wood.glsl"
#include "criminowl/wood/woodd.glsl"

const float kBakeGradientScale = 8.0;

uniform vec3 uBoundsLo;
uniform vec3 uBoundsHi;
uniform ivec3 uResolution;

layout(std430, binding = 0) readonly buffer BakeWoodParams { WoodParams bakeWood; };

const int kBrick = 4;  // criminowl/owl/bake_sample.glsl's kBakeBrick
uniform int uSparse;          // 0: dense, 1: brick atlas
uniform ivec3 uAtlasSlots;    // A_x, A_y, A_z
uniform int uSlotCount;
layout(std430, binding = 1) readonly buffer BakeSlots { ivec4 bakeSlotBrick[]; };

// The volume voxel an output texel holds; false for the atlas' unused tail slots.
bool bakeVolumeVoxel(ivec3 texel, out ivec3 voxel) {
  voxel = texel;
  if (uSparse == 0) return true;
  ivec3 slot = texel / (kBrick + 1);
  int s = slot.x + uAtlasSlots.x * (slot.y + uAtlasSlots.y * slot.z);
  if (s >= uSlotCount) return false;
  voxel = clamp(bakeSlotBrick[s].xyz * kBrick + (texel - slot * (kBrick + 1)), ivec3(0), uResolution - 1);
  return true;
}

vec3 bakeVoxelPosition(vec3 voxel) {
  return uBoundsLo + (voxel + 0.5) / vec3(uResolution) * (uBoundsHi - uBoundsLo);
}

// The wood at the voxel and, when uWithGradient is 1, its analytic height gradient (woodd, with the
// chip cap biased at the voxel as owlWood does): texel 0 (albedo + encoded height) in
// albedoHeight, texel 1 (encoded gradient) in gradient. One woodd pass gives both.
uniform int uWithGradient;  // 0: no gradient, 1: the analytic gradient

void bakeTexels(vec3 p, out vec4 albedoHeight, out vec4 gradient) {
  WoodParams w = owlWoodParams(bakeWood, p);
  vec3 albedo;
  vec4 heightGradient = woodd(p, w, albedo);
  vec3 g = heightGradient.yzw;
  albedoHeight = vec4(albedo, 0.5 + 0.5 * heightGradient.x);
  gradient = vec4(0.0);
  if (uWithGradient == 0) return;
  float magnitude = length(g);
  vec3 direction = magnitude > 0.0 ? g / magnitude : vec3(0.0);
  gradient = vec4(0.5 + 0.5 * direction, magnitude / (magnitude + kBakeGradientScale));
}

#endif
