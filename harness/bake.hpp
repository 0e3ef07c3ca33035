// Baking the owl's wood into 3D textures on the GPU: albedo RGB + height (texel 0) and the height's
// gradient (texel 1) over a box, two ways: the paper's slice-by-slice draws into a framebuffer, and
// a compute shader writing image3D. The texel layout and encodings are documented in
// glsl/owl/bake_wood.glsl; cpu_reference/bake.hpp computes the same texels on the CPU.
#pragma once

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "criminowl/wood/woodparams.hpp"
#include "harness/gl_objects.hpp"
#include "harness/owl_wood.hpp"

namespace criminowl::harness {

struct BakeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class BakeFormat { Rgba8, Rgba16f, Rgba32f };
enum class BakeMethod { Slices, Compute };

std::string format_name(BakeFormat format);      // "rgba8", "rgba16f", "rgba32f"
BakeFormat parse_bake_format(const std::string&); // throws BakeError naming the choices
size_t bytes_per_texel(BakeFormat format);        // 4, 8, 16
// Half the quantisation step of the format near 1 (the largest rounding error of a stored value
// in [0, 1]): 0.5/255 for RGBA8, 2^-12 for RGBA16F (11-bit significand), 2^-25 for RGBA32F.
double format_half_step(BakeFormat format);

struct Box {
  glm::vec3 lo{0}, hi{0};
  glm::vec3 extent() const { return hi - lo; }
};

// The bounding box of points, grown by margin_voxels voxels of a resolution^3 grid on every side
// (trilinear filtering reads one voxel beyond a point, the gradient's differences one more).
Box bake_bounds(const std::vector<glm::vec3>& points, int resolution, float margin_voxels = 2.0f);

struct BakeSettings {
  glm::ivec3 resolution{64};
  BakeFormat format = BakeFormat::Rgba16f;
  Box bounds{glm::vec3(-1), glm::vec3(1)};
  WoodParams wood = woodDefaults();
  bool gradient = true;  // also bake texel 1 (six more wood evaluations per voxel)
  ChipEyeBias chips;     // the owl's chips biased around its eyes (glsl/owl/owl_wood.glsl); none by default
};

// Checks a bake request against the GL limits (GL_MAX_3D_TEXTURE_SIZE) and the memory the two
// volumes need, before anything is allocated; throws BakeError naming the limit.
void validate_bake(const BakeSettings& settings);

// The sparse layout: which bricks of kBakeBrick^3 voxels are baked and where each sits in the
// atlas (glsl/owl/bake_wood.glsl and bake_sample.glsl describe the layout and the lookup).
constexpr int kBakeBrick = 8;
constexpr int kBakeSlot = kBakeBrick + 2;  // a brick and its one-voxel apron

struct BrickPlan {
  glm::ivec3 bricks{0};                // brick grid: ceil(resolution / kBakeBrick)
  std::vector<glm::ivec3> slot_brick;  // the brick each atlas slot holds
  std::vector<int> brick_slot;         // slot of each brick (x fastest), -1 when not baked
  glm::ivec3 atlas_slots{0};           // the atlas' slot grid

  size_t slots() const { return slot_brick.size(); }
  size_t total_bricks() const { return size_t(bricks.x) * size_t(bricks.y) * size_t(bricks.z); }
  glm::ivec3 atlas_size() const { return atlas_slots * kBakeSlot; }
  // Slot s's coordinates in the atlas' slot grid: (s mod A_x, s / A_x mod A_y, s / (A_x A_y)).
  glm::ivec3 slot_coords(size_t slot) const {
    const int s = int(slot);
    return {s % atlas_slots.x, (s / atlas_slots.x) % atlas_slots.y, s / (atlas_slots.x * atlas_slots.y)};
  }
  // The indirection texture's texels: RGBA8UI per brick, x fastest: slot coordinates, 1 when baked.
  std::vector<unsigned char> indirection_table() const;
  int slot_of(glm::ivec3 b) const { return brick_slot[(size_t(b.z) * size_t(bricks.y) + size_t(b.y)) * size_t(bricks.x) + size_t(b.x)]; }
};

// Marks every brick that a triangle of the surface comes within `radius` (object units) of: the
// separating-axis triangle-box test against the brick grown by radius (conservative by at most the
// grown box's corners: no brick the surface touches is missed).
BrickPlan plan_bricks(const BakeSettings& settings, const std::vector<glm::vec3>& positions,
                      const std::vector<glm::uvec3>& triangles, float radius);
// The same with a radius per triangle (a renderer that displaces only some triangles).
BrickPlan plan_bricks(const BakeSettings& settings, const std::vector<glm::vec3>& positions,
                      const std::vector<glm::uvec3>& triangles, const std::vector<float>& radii);

// The baked textures, GL_LINEAR filtered, clamped to the edge; texture 1 is unused when
// settings.gradient is false. Dense: the textures are the volume. Sparse: they are the brick
// atlas, and `indirection` (RGBA8UI, one texel per brick: slot coordinates, .w = 1 when baked)
// maps bricks to slots.
struct BakedVolume {
  BakeSettings settings;
  bool sparse = false;
  BrickPlan plan;  // sparse only
  GlTexture albedo_height, gradient, indirection;
  double seconds = 0;  // GPU time, glFinish-bracketed wall clock
  glm::ivec3 texture_size() const { return sparse ? plan.atlas_size() : settings.resolution; }
  size_t bytes() const;  // GPU memory of all its textures
};

// The memory a dense or sparse bake of these settings takes, without baking it.
size_t dense_bytes(const BakeSettings& settings);
size_t sparse_bytes(const BakeSettings& settings, const BrickPlan& plan);

// Called after each slice (slices done, slices in all); may be empty.
using BakeProgress = std::function<void(int done, int total)>;

// Needs a current GL 4.5 context. Throws BakeError (limits) or ShaderError. With a plan, bakes the
// sparse layout (the plan must come from plan_bricks for the same settings).
BakedVolume bake_volume(const BakeSettings& settings, BakeMethod method, const BakeProgress& progress = {},
                        const BrickPlan* sparse = nullptr);

// Reads a baked texture back as RGBA floats, x fastest then y then z (texture 0 or 1); for a
// sparse bake, the atlas.
std::vector<float> read_volume(const BakedVolume& volume, int texture);

// Samples the bake at object-space points through owl/bake_sample.glsl (dense or sparse, as the
// renderer does), decoded: albedo + height in [-1, 1] (texture 0) or the height gradient in .xyz
// (texture 1). Needs a current GL 4.5 context.
std::vector<glm::vec4> sample_volume(const BakedVolume& volume, int texture, const std::vector<glm::vec3>& points);

}  // namespace criminowl::harness
