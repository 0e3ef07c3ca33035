// The compute bake: one invocation per output texel (a voxel of the volume, or a texel of the
// sparse atlas) writes both textures through image3D. The #version
// line and BAKE_FORMAT (the image format qualifier: rgba8, rgba16f or rgba32f) are prepended by
// harness/gpu/bake.cpp.
#include "criminowl/owl/bake_wood.glsl"

layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;
layout(BAKE_FORMAT, binding = 0) writeonly uniform image3D uAlbedoHeight;
layout(BAKE_FORMAT, binding = 1) writeonly uniform image3D uGradient;
uniform int uFirstGroupZ;  // the dispatch covers z groups from here (baked a slab at a time)

void main() {
  ivec3 texel = ivec3(gl_GlobalInvocationID) + ivec3(0, 0, uFirstGroupZ * int(gl_WorkGroupSize.z));
  if (any(greaterThanEqual(texel, imageSize(uAlbedoHeight)))) return;
  ivec3 voxel;
  if (!bakeVolumeVoxel(texel, voxel)) return;
  vec3 p = bakeVoxelPosition(vec3(voxel));
  vec4 albedoHeight, gradient;
  bakeTexels(p, albedoHeight, gradient);
  imageStore(uAlbedoHeight, texel, albedoHeight);
  if (uWithGradient == 1) imageStore(uGradient, texel, gradient);
}
