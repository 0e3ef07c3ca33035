#include "harness/gpu/bake.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "harness/core/codegen.hpp"
#include "harness/core/gl_error.hpp"
#include "harness/core/shader.hpp"

namespace criminowl::harness {

namespace {

GLenum internal_format(BakeFormat format) {
  switch (format) {
    case BakeFormat::Rgba8: return GL_RGBA8;
    case BakeFormat::Rgba16f: return GL_RGBA16F;
    case BakeFormat::Rgba32f: return GL_RGBA32F;
  }
  return GL_RGBA32F;
}

void make_volume(GlTexture& texture, BakeFormat format, glm::ivec3 size) {
  glBindTexture(GL_TEXTURE_3D, texture);
  glTexStorage3D(GL_TEXTURE_3D, 1, internal_format(format), size.x, size.y, size.z);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  for (const GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
    glTexParameteri(GL_TEXTURE_3D, wrap, GL_CLAMP_TO_EDGE);
  check_gl("allocating a bake volume");
}

void set_common_uniforms(const Program& program, const BakeSettings& settings) {
  glUniform3fv(program.uniform("uBoundsLo"), 1, &settings.bounds.lo.x);
  glUniform3fv(program.uniform("uBoundsHi"), 1, &settings.bounds.hi.x);
  glUniform3i(program.uniform("uResolution"), settings.resolution.x, settings.resolution.y, settings.resolution.z);
  glUniform1i(program.uniform("uWithGradient"), settings.gradient ? 1 : 0);
  // glsl/criminowl/owl/owl_wood.glsl's chip bias and the eyes it reads (glsl/criminowl/owl/owl_eyes.glsl).
  const auto& chips = settings.chips;
  const int eyes = int(std::min<size_t>(chips.eyes.size(), 4));
  glUniform1i(program.uniform("uEyeCount"), eyes);
  for (int i = 0; i < eyes; ++i) {
    const EyeFrame& e = chips.eyes[size_t(i)];
    const std::string index = "[" + std::to_string(i) + "]";
    glUniform3fv(program.uniform(("uEyeCentre" + index).c_str()), 1, &e.centre.x);
    glUniform3fv(program.uniform(("uEyeAxis" + index).c_str()), 1, &e.axis.x);
    glUniform3fv(program.uniform(("uEyeUp" + index).c_str()), 1, &e.up.x);
    glUniform1f(program.uniform(("uEyeRadius" + index).c_str()), e.radius);
  }
  glUniform1f(program.uniform("uChipEyeBias"), chips.bias);
  glUniform1f(program.uniform("uChipEyeReach"), chips.reach);
}

void set_layout_uniforms(const Program& program, const BakedVolume& volume) {
  glUniform1i(program.uniform("uSparse"), volume.sparse ? 1 : 0);
  glUniform3i(program.uniform("uAtlasSlots"), volume.plan.atlas_slots.x, volume.plan.atlas_slots.y,
              volume.plan.atlas_slots.z);
  glUniform1i(program.uniform("uSlotCount"), int(volume.plan.slots()));
}

Program slice_program(const ShaderLibrary& library) {
  const auto vs = library.expand(fullscreen_vertex_shader(), "<full-screen triangle>");
  const auto fs = library.load("programs/bake/bake_wood_slice.frag");
  return Program(link_program(
      {compile_shader(GL_VERTEX_SHADER, vs, "bake (slices)"), compile_shader(GL_FRAGMENT_SHADER, fs, "bake (slices)")},
      "bake (slices)"));
}

Program compute_program(const ShaderLibrary& library, BakeFormat format) {
  const std::string root =
      "#version 450 core\n#define BAKE_FORMAT " + format_name(format) + "\n#include \"programs/bake/bake_wood.comp\"\n";
  const auto cs = library.expand(root, "<bake compute, " + format_name(format) + ">");
  return Program(link_program({compile_shader(GL_COMPUTE_SHADER, cs, "bake (compute)")}, "bake (compute)"));
}

void bake_slices(BakedVolume& volume, const BakeProgress& progress) {
  const auto& s = volume.settings;
  const ShaderLibrary library;
  const Program program = slice_program(library);
  GlFramebuffer fbo;
  GlVertexArray vao;
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glUseProgram(program.id());
  set_common_uniforms(program, s);
  set_layout_uniforms(program, volume);
  glBindVertexArray(vao);
  const glm::ivec3 size = volume.texture_size();
  glViewport(0, 0, size.x, size.y);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  const GLenum both[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(s.gradient ? 2 : 1, both);
  const GLint slice = program.uniform("uSlice");
  for (int k = 0; k < size.z; ++k) {
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, volume.albedo_height, 0, k);
    if (s.gradient) glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, volume.gradient, 0, k);
    if (k == 0 && glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw BakeError("the " + format_name(s.format) + " bake volume cannot be a framebuffer attachment here");
    glUniform1i(slice, k);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    if (progress) {
      glFinish();  // so that progress reports slices done, not slices queued
      progress(k + 1, size.z);
    }
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  check_gl("the slice bake");
}

void bake_compute(BakedVolume& volume, const BakeProgress& progress) {
  const auto& s = volume.settings;
  const ShaderLibrary library;
  const Program program = compute_program(library, s.format);
  glUseProgram(program.id());
  set_common_uniforms(program, s);
  set_layout_uniforms(program, volume);
  const glm::ivec3 size = volume.texture_size();
  const GLenum format = internal_format(s.format);
  glBindImageTexture(0, volume.albedo_height, 0, GL_TRUE, 0, GL_WRITE_ONLY, format);
  if (s.gradient) glBindImageTexture(1, volume.gradient, 0, GL_TRUE, 0, GL_WRITE_ONLY, format);
  // A few slabs of z at a time, so that progress means something on a slow device.
  constexpr int kGroup = 4;
  const int groups_z = (size.z + kGroup - 1) / kGroup;
  const int slabs = std::max(1, std::min(16, groups_z));
  const GLint first = program.uniform("uFirstGroupZ");
  for (int slab = 0; slab < slabs; ++slab) {
    const int z0 = groups_z * slab / slabs, z1 = groups_z * (slab + 1) / slabs;
    if (z1 == z0) continue;
    glUniform1i(first, z0);
    glDispatchCompute(GLuint((size.x + kGroup - 1) / kGroup), GLuint((size.y + kGroup - 1) / kGroup), GLuint(z1 - z0));
    if (progress) {
      glFinish();
      progress(std::min(size.z, z1 * kGroup), size.z);
    }
  }
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
  check_gl("the compute bake");
}

}  // namespace

void validate_bake(const BakeSettings& s) {
  const auto& r = s.resolution;
  if (r.x < 2 || r.y < 2 || r.z < 2)
    throw BakeError("bake resolution " + std::to_string(r.x) + "x" + std::to_string(r.y) + "x" + std::to_string(r.z) +
                    ": expected at least 2 in each axis");
  for (int axis = 0; axis < 3; ++axis) {
    if (!(s.bounds.hi[axis] > s.bounds.lo[axis]) || !std::isfinite(s.bounds.lo[axis]) ||
        !std::isfinite(s.bounds.hi[axis]))
      throw BakeError("bake bounds are empty or not finite along axis " + std::to_string(axis));
  }
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max_size);
  const int largest = std::max({r.x, r.y, r.z});
  if (largest > max_size)
    throw BakeError("bake resolution " + std::to_string(largest) + " exceeds GL_MAX_3D_TEXTURE_SIZE " +
                    std::to_string(max_size) + " of this device");
  const double bytes =
      double(r.x) * double(r.y) * double(r.z) * double(bytes_per_texel(s.format)) * (s.gradient ? 2 : 1);
  // Textures of a software renderer live in system memory; a GPU's are not queryable in core GL, so
  // the bound is the same conservative 4 GiB per bake everywhere.
  constexpr double kMaxBakeBytes = 4.0 * 1024 * 1024 * 1024;
  if (bytes > kMaxBakeBytes)
    throw BakeError("a " + std::to_string(largest) + "^3 " + format_name(s.format) + " bake needs " +
                    std::to_string(int(bytes / (1024 * 1024))) + " MiB, more than the 4096 MiB limit");
}

size_t BakedVolume::bytes() const { return sparse ? sparse_bytes(settings, plan) : dense_bytes(settings); }

namespace {

// Does triangle (a, b, c) overlap the axis-aligned box centred at the origin with half extents h?
// The separating-axis test of Akenine-Moller 2001, "Fast 3D Triangle-Box Overlap Testing": the
// three box normals, the triangle's normal and the nine cross products of box and triangle edges.
bool triangle_overlaps_box(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 h) {
  const glm::vec3 v[3] = {a, b, c};
  const glm::vec3 e[3] = {b - a, c - b, a - c};
  const auto separated = [&](glm::vec3 axis) {
    const float p0 = glm::dot(v[0], axis), p1 = glm::dot(v[1], axis), p2 = glm::dot(v[2], axis);
    const float r = h.x * std::abs(axis.x) + h.y * std::abs(axis.y) + h.z * std::abs(axis.z);
    return std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r;
  };
  for (int i = 0; i < 3; ++i) {
    glm::vec3 axis(0);
    axis[i] = 1;
    if (separated(axis)) return false;
    for (const auto& edge : e)
      if (separated(glm::cross(axis, edge))) return false;
  }
  return !separated(glm::cross(e[0], e[1]));
}

// The lookup's voxel coordinate x = clamp((p - lo) / (hi - lo), 0, 1) N is rounded in float on the
// GPU (a subtraction, a division and a multiplication, each by at most half an ULP of a value
// below N, and the plan's own float box as much again): a surface point that close to a brick's
// border may be looked up in the neighbour. Each brick's region is grown by this many ULPs of N so
// that the plan bakes that neighbour too (2.4e-4 voxels at 256^3).
constexpr float kLookupRoundingUlps = 8.0f;

// Brick i's lookup region along one axis, in voxels: [i B + offset, (i + 1) B + offset), where
// offset is 1/2 with the shared apron (the lookup takes the brick of floor(x - 1/2)) and 0 with the
// two-sided one; the first brick starts at the volume's face and the last ends at the other.
glm::vec2 brick_region(int i, int bricks, int n, const BrickLayout& layout) {
  const float offset = layout.shared_apron() ? 0.5f : 0.0f;
  const float lo = i == 0 ? 0.0f : float(i * layout.brick) + offset;
  const float hi = i == bricks - 1 ? float(n) : float((i + 1) * layout.brick) + offset;
  return {lo, hi};
}

}  // namespace

BrickPlan plan_bricks(const BakeSettings& s, const std::vector<glm::vec3>& positions,
                      const std::vector<glm::uvec3>& triangles, float radius, const BrickLayout& layout) {
  return plan_bricks(s, positions, triangles, std::vector<float>(triangles.size(), radius), layout);
}

BrickPlan plan_bricks(const BakeSettings& s, const std::vector<glm::vec3>& positions,
                      const std::vector<glm::uvec3>& triangles, const std::vector<float>& radii,
                      const BrickLayout& layout) {
  if (radii.size() != triangles.size())
    throw BakeError("brick radii: " + std::to_string(radii.size()) + " for " + std::to_string(triangles.size()) +
                    " triangles");
  for (const float radius : radii)
    if (!(radius >= 0) || !std::isfinite(radius)) throw BakeError("brick radius must be finite and >= 0");
  if (layout.brick < 1 || (layout.slot != layout.brick + 1 && layout.slot != layout.brick + 2))
    throw BakeError("brick layout " + std::to_string(layout.brick) + " in slots of " + std::to_string(layout.slot) +
                    ": expected a brick of at least 1 voxel in slots of brick + 1 or brick + 2");
  BrickPlan plan;
  plan.layout = layout;
  const int B = layout.brick;
  plan.bricks = (s.resolution + B - 1) / B;
  plan.brick_slot.assign(plan.total_bricks(), -1);
  std::vector<char> needed(plan.total_bricks(), 0);
  const glm::vec3 to_voxels = glm::vec3(s.resolution) / s.bounds.extent();
  const glm::vec3 slack = kLookupRoundingUlps * glm::vec3(s.resolution) * std::numeric_limits<float>::epsilon();
  const float offset = layout.shared_apron() ? 0.5f : 0.0f;
  for (size_t k = 0; k < triangles.size(); ++k) {
    const glm::uvec3 t = triangles[k];
    const float radius = radii[k];
    if (t.x >= positions.size() || t.y >= positions.size() || t.z >= positions.size())
      throw BakeError("a triangle indexes vertex " + std::to_string(std::max({t.x, t.y, t.z})) + " of " +
                      std::to_string(positions.size()));
    const glm::vec3 a = positions[t.x], b = positions[t.y], c = positions[t.z];
    const glm::vec3 lo = (glm::min(a, glm::min(b, c)) - radius - s.bounds.lo) * to_voxels - offset - slack;
    const glm::vec3 hi = (glm::max(a, glm::max(b, c)) + radius - s.bounds.lo) * to_voxels - offset + slack;
    const glm::ivec3 b0 = glm::clamp(glm::ivec3(glm::floor(lo / float(B))), glm::ivec3(0), plan.bricks - 1);
    const glm::ivec3 b1 = glm::clamp(glm::ivec3(glm::floor(hi / float(B))), glm::ivec3(0), plan.bricks - 1);
    // Each candidate brick of the triangle's grown bounding box: its region grown by radius (a
    // superset of the points within radius of it) against the triangle.
    for (int z = b0.z; z <= b1.z; ++z)
      for (int y = b0.y; y <= b1.y; ++y)
        for (int x = b0.x; x <= b1.x; ++x) {
          const size_t i = (size_t(z) * size_t(plan.bricks.y) + size_t(y)) * size_t(plan.bricks.x) + size_t(x);
          if (needed[i]) continue;
          const glm::ivec3 brick(x, y, z);
          glm::vec3 centre, half;
          for (int axis = 0; axis < 3; ++axis) {
            const glm::vec2 r = brick_region(brick[axis], plan.bricks[axis], s.resolution[axis], layout);
            centre[axis] = s.bounds.lo[axis] + 0.5f * (r.x + r.y) / to_voxels[axis];
            half[axis] = (0.5f * (r.y - r.x) + slack[axis]) / to_voxels[axis] + radius;
          }
          if (triangle_overlaps_box(a - centre, b - centre, c - centre, half)) needed[i] = 1;
        }
  }
  for (int z = 0; z < plan.bricks.z; ++z)
    for (int y = 0; y < plan.bricks.y; ++y)
      for (int x = 0; x < plan.bricks.x; ++x) {
        const size_t i = (size_t(z) * size_t(plan.bricks.y) + size_t(y)) * size_t(plan.bricks.x) + size_t(x);
        if (!needed[i]) continue;
        plan.brick_slot[i] = int(plan.slot_brick.size());
        plan.slot_brick.emplace_back(x, y, z);
      }
  // A near-cubic atlas: A_x = A_y = ceil(cbrt(slots)), A_z what the rest needs.
  const int slots = int(std::max<size_t>(1, plan.slots()));
  const int side = int(std::ceil(std::cbrt(double(slots)) - 1e-9));
  plan.atlas_slots = {side, side, (slots + side * side - 1) / (side * side)};
  return plan;
}

BakedVolume bake_volume(const BakeSettings& settings, BakeMethod method, const BakeProgress& progress,
                        const BrickPlan* sparse) {
  validate_bake(settings);
  BakedVolume volume;
  volume.settings = settings;
  if (sparse) {
    if (sparse->layout != BrickLayout{})
      throw BakeError("the brick plan's layout (" + std::to_string(sparse->layout.brick) + "^3 bricks in " +
                      std::to_string(sparse->layout.slot) + "^3 slots) is not the one bake_sample.glsl reads (" +
                      std::to_string(kBakeBrick) + " in " + std::to_string(kBakeSlot) + ")");
    if (sparse->bricks != (settings.resolution + kBakeBrick - 1) / kBakeBrick)
      throw BakeError("the brick plan was made for another resolution");
    volume.sparse = true;
    volume.plan = *sparse;
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max_size);
    const glm::ivec3 atlas = volume.plan.atlas_size();
    if (std::max({atlas.x, atlas.y, atlas.z}) > max_size)
      throw BakeError("the brick atlas (" + std::to_string(atlas.x) + "x" + std::to_string(atlas.y) + "x" +
                      std::to_string(atlas.z) + ") exceeds GL_MAX_3D_TEXTURE_SIZE " + std::to_string(max_size));
  }
  clear_gl_errors();
  make_volume(volume.albedo_height, settings.format, volume.texture_size());
  if (settings.gradient) make_volume(volume.gradient, settings.format, volume.texture_size());

  // The slot table (binding 1) is bound in both layouts: the dense shader declares it but never reads it.
  GlBuffer slots;
  {
    const glm::ivec4 none(0);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, slots);
    glBufferData(GL_SHADER_STORAGE_BUFFER, sizeof none, &none, GL_STATIC_DRAW);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, slots);
  }
  if (volume.sparse) {
    // The indirection: one RGBA8UI texel per brick, the slot's atlas coordinates and 1 when baked.
    const auto& plan = volume.plan;
    const std::vector<unsigned char> table = plan.indirection_table();
    std::vector<glm::ivec4> slot_table(std::max<size_t>(1, plan.slots()));
    for (size_t slot = 0; slot < plan.slots(); ++slot) slot_table[slot] = glm::ivec4(plan.slot_brick[slot], 0);
    if (std::max({plan.atlas_slots.x, plan.atlas_slots.y, plan.atlas_slots.z}) > 255)
      throw BakeError("the brick atlas has more than 255 slots along an axis");
    glBindTexture(GL_TEXTURE_3D, volume.indirection);
    glTexStorage3D(GL_TEXTURE_3D, 1, GL_RGBA8UI, plan.bricks.x, plan.bricks.y, plan.bricks.z);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, plan.bricks.x, plan.bricks.y, plan.bricks.z, GL_RGBA_INTEGER,
                    GL_UNSIGNED_BYTE, table.data());
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, slots);
    glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(slot_table.size() * sizeof(glm::ivec4)), slot_table.data(),
                 GL_STATIC_DRAW);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, slots);
    check_gl("making the brick indirection");
  }

  GlBuffer params;
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, params);
  glBufferData(GL_SHADER_STORAGE_BUFFER, sizeof(WoodParams), &settings.wood, GL_STATIC_DRAW);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, params);

  glFinish();
  const auto start = std::chrono::steady_clock::now();
  if (method == BakeMethod::Slices)
    bake_slices(volume, progress);
  else
    bake_compute(volume, progress);
  glFinish();
  volume.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return volume;
}

std::vector<float> read_volume(const BakedVolume& volume, int texture) {
  const auto r = volume.texture_size();
  if (texture == 1 && !volume.settings.gradient) throw BakeError("the bake has no gradient volume");
  std::vector<float> texels(size_t(r.x) * size_t(r.y) * size_t(r.z) * 4);
  glBindTexture(GL_TEXTURE_3D, texture == 0 ? volume.albedo_height.id() : volume.gradient.id());
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_FLOAT, texels.data());
  check_gl("reading a bake volume back");
  return texels;
}

std::vector<glm::vec4> sample_volume(const BakedVolume& volume, int texture, const std::vector<glm::vec3>& points) {
  if (texture == 1 && !volume.settings.gradient) throw BakeError("the bake has no gradient volume");
  std::vector<glm::vec4> results(points.size());
  if (points.empty()) return results;
  const ShaderLibrary library;
  const Program program(
      link_program({compile_shader(GL_COMPUTE_SHADER, library.load("programs/bake/bake_sample.comp"), "bake sampling")},
                   "bake sampling"));
  std::vector<glm::vec4> padded(points.size());
  for (size_t i = 0; i < points.size(); ++i) padded[i] = glm::vec4(points[i], 1.0f);
  GlBuffer in, out;
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, in);
  glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(padded.size() * sizeof(glm::vec4)), padded.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, out);
  glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(results.size() * sizeof(glm::vec4)), nullptr, GL_STREAM_READ);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, in);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, out);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_3D, texture == 0 ? volume.albedo_height.id() : volume.gradient.id());
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_3D, volume.indirection.id());
  glActiveTexture(GL_TEXTURE0);
  glUseProgram(program.id());
  const auto& s = volume.settings;
  glUniform1i(program.uniform("uCount"), int(points.size()));
  glUniform1i(program.uniform("uTexture"), texture);
  glUniform3fv(program.uniform("uLo"), 1, &s.bounds.lo.x);
  glUniform3fv(program.uniform("uHi"), 1, &s.bounds.hi.x);
  const glm::vec3 atlas(volume.plan.atlas_size());
  glUniform3fv(program.uniform("uAtlasSize"), 1, &atlas.x);
  glUniform3i(program.uniform("uResolution"), s.resolution.x, s.resolution.y, s.resolution.z);
  glUniform3i(program.uniform("uBricks"), volume.plan.bricks.x, volume.plan.bricks.y, volume.plan.bricks.z);
  glUniform1i(program.uniform("uSparse"), volume.sparse ? 1 : 0);
  glDispatchCompute(GLuint((points.size() + 63) / 64), 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, out);
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(results.size() * sizeof(glm::vec4)), results.data());
  check_gl("sampling a bake");
  return results;
}

}  // namespace criminowl::harness
