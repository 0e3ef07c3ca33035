// criminowl harness: the owl's tessellation pipeline (glsl/programs/owl/owl.vert, owl.tesc, owl.tese,
// owl.geom) as one object: builds the program through ShaderLibrary, uploads a MorphMesh into the
// morph-target SSBO (criminowl/geometry/morphLayout.hpp), draws it as GL_PATCHES with the
// settings as uniforms, counts the primitives it emits (GL_PRIMITIVES_GENERATED) and captures them
// through transform feedback. The CPU mirrors of the stages below compute the same vertices, so
// a test (or a user) can compare the GPU's output vertex by vertex
// (criminowl/owl/owl_stages.hpp).
//
//   TessPipeline owl(library);          // a GL 4.5 context must be current
//   owl.upload(mesh);
//   TessSettings s; s.eyes = mesh.eyes; s.morph_blend = frame;
//   owl.draw(s);                        // into the bound framebuffer
// A renderer passes its fragment stage to the constructor: TessPipeline owl(library, "programs/owl/owl.frag").
#pragma once

#include <epoxy/gl.h>

#include <algorithm>
#include <array>
#include <map>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "criminowl/owl/owl_stages.hpp"
#include "harness/io/mesh.hpp"
#include "harness/core/shader.hpp"

namespace criminowl::harness {

using namespace criminowl::owl;  // TessSettings, TessVertex, the CPU stages (criminowl/owl/owl_stages.hpp)

// Thrown for a mesh or settings the pipeline cannot take; the message says what and why.
struct TessPipelineError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class TessPipeline {
 public:
  // Compiles and links the four stages, and the fragment stage at the include path
  // `fragment_stage` when one is named (the renderer's; it reads the geometry stage's outputs,
  // owl.geom lists them; set its uniforms through program()). Also links the vertex stage alone,
  // for capture_vertex_stage. Throws ShaderError with the mapped log, TessPipelineError without
  // tessellation support.
  // `fragment_define`: the first variant linked (see select_fragment_define).
  explicit TessPipeline(const ShaderLibrary& library, const std::string& fragment_stage = {},
                        const std::string& fragment_define = {});
  ~TessPipeline();
  TessPipeline(const TessPipeline&) = delete;
  TessPipeline& operator=(const TessPipeline&) = delete;

  // Validates the mesh (targets, sizes, indices, finite values, the buffer against
  // GL_MAX_SHADER_STORAGE_BLOCK_SIZE) and uploads it; throws TessPipelineError naming the problem,
  // leaving the previous mesh in place.
  void upload(const MorphMesh& mesh);
  size_t triangle_count() const { return triangles_; }
  size_t vertex_count() const { return vertices_; }
  size_t target_count() const { return targets_; }

  // Draws every patch into the bound framebuffer with the current viewport and depth state.
  void draw(const TessSettings& settings) const;
  // Triangles the geometry stage emits for these settings (rasterizer discarded).
  uint64_t count_primitives(const TessSettings& settings) const;
  // Every emitted vertex, three per triangle, in emission order (rasterizer discarded).
  std::vector<TessVertex> capture(const TessSettings& settings) const;
  // The vertex stage's output for every vertex at this blend (rasterizer discarded).
  std::vector<MorphedVertex> capture_vertex_stage(float morph_blend) const;

  GLuint program() const { return current_->program.id(); }

  // The fragment stage compiled with `#define NAME` after its #version line (empty: as written),
  // linked on first use and kept: a renderer picks one path of its fragment stage at compile time
  // (llvmpipe inlines every branch, and a fragment stage holding every path runs its cheapest one
  // up to 1.8 times slower). Set the uniforms again after a switch: they are per program.
  void select_fragment_define(const std::string& name);
  const std::string& fragment_define() const { return current_define_; }

 private:
  void use(const TessSettings& settings) const;
  void draw_patches() const;

  struct Linked {
    Program program;
    std::array<GLuint, 3> subroutines{};      // by TessMode
    std::vector<GLuint> subroutine_uniforms;  // one per active subroutine uniform location
    size_t subroutine_location = 0;           // uTessellation's
  };
  Linked link(const std::string& define) const;

  const ShaderLibrary& library_;
  std::string fragment_stage_;
  std::map<std::string, Linked> linked_;  // by fragment define
  const Linked* current_ = nullptr;
  std::string current_define_;
  Program vertex_program_;
  GLuint vao_ = 0, indices_ = 0, morph_ = 0, feedback_ = 0, query_ = 0, written_query_ = 0, framebuffer_ = 0;
  size_t triangles_ = 0, vertices_ = 0, targets_ = 0;
};

}  // namespace criminowl::harness
