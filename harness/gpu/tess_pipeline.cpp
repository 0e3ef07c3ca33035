#include "harness/gpu/tess_pipeline.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "criminowl/geometry/morphLayout.hpp"
#include "harness/core/gl_error.hpp"

namespace criminowl::harness {

namespace {

const char* const kWhat = "owl tessellation pipeline";

// The geometry stage's outputs, in TessVertex's order, interleaved.
const TransformFeedbackVaryings kTessVaryings = {
    {"owlRestPosition", "owlRestNormal", "owlPosition", "owlNormal", "owlTessCoord", "owlFaceNormal", "owlPatch"},
    GL_INTERLEAVED_ATTRIBS};
// The vertex stage's outputs (block members are named by the block's name), in MorphedVertex's
// order, interleaved.
const TransformFeedbackVaryings kVertexVaryings = {
    {"OwlVertex.restPosition", "OwlVertex.restNormal", "OwlVertex.position", "OwlVertex.normal"},
    GL_INTERLEAVED_ATTRIBS};

GLuint compile(const ShaderLibrary& library, GLenum stage, const char* path) {
  return compile_shader(stage, library.load(path), std::string(kWhat) + " (" + path + ")");
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string vec_text(const glm::vec3& v) {
  return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + ")";
}

// A scoped GL_RASTERIZER_DISCARD, drawing into `framebuffer` (a complete framebuffer is needed even
// though nothing is rasterised, and a surfaceless context has no default one); restores the
// previous draw framebuffer.
struct DiscardRasterizer {
  explicit DiscardRasterizer(GLuint framebuffer) {
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    glEnable(GL_RASTERIZER_DISCARD);
  }
  ~DiscardRasterizer() {
    glDisable(GL_RASTERIZER_DISCARD);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(previous));
  }
  GLint previous = 0;
  DiscardRasterizer(const DiscardRasterizer&) = delete;
  DiscardRasterizer& operator=(const DiscardRasterizer&) = delete;
};

}  // namespace

TessPipeline::TessPipeline(const ShaderLibrary& library, const std::string& fragment_stage,
                           const std::string& fragment_define)
    : library_(library), fragment_stage_(fragment_stage), current_define_(fragment_define) {
  GLint max_level = 0;
  glGetIntegerv(GL_MAX_TESS_GEN_LEVEL, &max_level);
  if (glGetError() != GL_NO_ERROR || max_level < 1)
    throw TessPipelineError(std::string(kWhat) + ": the GL context has no tessellation stages (GL 4.0 needed)");
  current_ = &linked_.emplace(fragment_define, link(fragment_define)).first->second;
  vertex_program_ = Program(link_program({compile(library, GL_VERTEX_SHADER, "programs/owl/owl.vert")},
                                         std::string(kWhat) + " (vertex stage capture)", kVertexVaryings));
  glCreateVertexArrays(1, &vao_);
  glCreateBuffers(1, &indices_);
  glCreateBuffers(1, &morph_);
  glCreateBuffers(1, &feedback_);
  glGenQueries(1, &query_);
  glGenQueries(1, &written_query_);
  glVertexArrayElementBuffer(vao_, indices_);
  // A framebuffer without attachments, complete through its default size (GL 4.3).
  glCreateFramebuffers(1, &framebuffer_);
  glNamedFramebufferParameteri(framebuffer_, GL_FRAMEBUFFER_DEFAULT_WIDTH, 1);
  glNamedFramebufferParameteri(framebuffer_, GL_FRAMEBUFFER_DEFAULT_HEIGHT, 1);
  check_gl(std::string(kWhat) + ": creating the buffers");
}

TessPipeline::Linked TessPipeline::link(const std::string& define) const {
  std::vector<GLuint> stages = {compile(library_, GL_VERTEX_SHADER, "programs/owl/owl.vert"),
                                compile(library_, GL_TESS_CONTROL_SHADER, "programs/owl/owl.tesc"),
                                compile(library_, GL_TESS_EVALUATION_SHADER, "programs/owl/owl.tese"),
                                compile(library_, GL_GEOMETRY_SHADER, "programs/owl/owl.geom")};
  if (!fragment_stage_.empty()) {
    ShaderSource source = library_.load(fragment_stage_);
    if (!define.empty()) {
      // After the #version line, and #line 2 so that the file's own lines keep their numbers.
      const size_t eol = source.text.find('\n');
      if (eol == std::string::npos)
        throw TessPipelineError(std::string(kWhat) + ": " + fragment_stage_ + " is one line");
      source.text.insert(eol + 1, "#define " + define + "\n#line 2 0\n");
    }
    stages.push_back(
        compile_shader(GL_FRAGMENT_SHADER, source,
                       std::string(kWhat) + " (" + fragment_stage_ + (define.empty() ? "" : ", " + define) + ")"));
  }
  Linked l;
  l.program = Program(link_program(stages, kWhat, kTessVaryings));
  const char* const names[] = {"owlFlatTessellation", "owlPhongTessellation", "owlBlendTessellation"};
  for (size_t i = 0; i < l.subroutines.size(); ++i) {
    l.subroutines[i] = glGetSubroutineIndex(l.program.id(), GL_TESS_EVALUATION_SHADER, names[i]);
    if (l.subroutines[i] == GL_INVALID_INDEX)
      throw TessPipelineError(std::string(kWhat) + ": programs/owl/owl.tese has no subroutine " + names[i]);
  }
  // glUniformSubroutinesuiv sets every active subroutine uniform location of the stage at once.
  GLint locations = 0;
  glGetProgramStageiv(l.program.id(), GL_TESS_EVALUATION_SHADER, GL_ACTIVE_SUBROUTINE_UNIFORM_LOCATIONS, &locations);
  const GLint location = glGetSubroutineUniformLocation(l.program.id(), GL_TESS_EVALUATION_SHADER, "uTessellation");
  if (location < 0 || location >= locations)
    throw TessPipelineError(std::string(kWhat) + ": programs/owl/owl.tese has no subroutine uniform uTessellation");
  l.subroutine_uniforms = std::vector<GLuint>(size_t(locations), l.subroutines[0]);
  l.subroutine_location = size_t(location);
  return l;
}

void TessPipeline::select_fragment_define(const std::string& name) {
  if (name == current_define_) return;
  auto it = linked_.find(name);
  if (it == linked_.end()) it = linked_.emplace(name, link(name)).first;
  current_ = &it->second;
  current_define_ = name;
}

TessPipeline::~TessPipeline() {
  glDeleteFramebuffers(1, &framebuffer_);
  glDeleteQueries(1, &written_query_);
  glDeleteQueries(1, &query_);
  glDeleteBuffers(1, &feedback_);
  glDeleteBuffers(1, &morph_);
  glDeleteBuffers(1, &indices_);
  glDeleteVertexArrays(1, &vao_);
}

void TessPipeline::upload(const MorphMesh& mesh) {
  const std::string what = std::string(kWhat) + ": mesh: ";
  const size_t targets = mesh.target_count(), vertices = mesh.vertex_count();
  if (targets == 0) throw TessPipelineError(what + "no morph targets (target 0, the rest pose, is required)");
  if (vertices == 0) throw TessPipelineError(what + "no vertices");
  if (mesh.triangles.empty()) throw TessPipelineError(what + "no triangles");
  if (mesh.normals.size() != targets)
    throw TessPipelineError(what + std::to_string(targets) + " position targets but " +
                            std::to_string(mesh.normals.size()) + " normal targets");
  for (size_t t = 0; t < targets; ++t) {
    if (mesh.positions[t].size() != vertices || mesh.normals[t].size() != vertices)
      throw TessPipelineError(what + "target " + std::to_string(t) + " has " +
                              std::to_string(mesh.positions[t].size()) + " positions and " +
                              std::to_string(mesh.normals[t].size()) + " normals, expected " +
                              std::to_string(vertices) + " of each (target 0's vertex count)");
  }
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    const glm::uvec3 t = mesh.triangles[i];
    if (t.x >= vertices || t.y >= vertices || t.z >= vertices)
      throw TessPipelineError(what + "triangle " + std::to_string(i) + " (" + std::to_string(t.x) + ", " +
                              std::to_string(t.y) + ", " + std::to_string(t.z) + ") indexes past the " +
                              std::to_string(vertices) + " vertices");
  }
  // Every index the shaders compute is an int (morphLayout.hpp) and the draw counts are GLsizei.
  const uint64_t elements = uint64_t(kMorphVec4PerVertex) * targets * vertices;
  if (elements > uint64_t(INT32_MAX) || 3 * uint64_t(mesh.triangles.size()) > uint64_t(INT32_MAX))
    throw TessPipelineError(what + std::to_string(targets) + " targets of " + std::to_string(vertices) +
                            " vertices and " + std::to_string(mesh.triangles.size()) +
                            " triangles overflow the shaders' int indices");
  const uint64_t bytes = elements * sizeof(glm::vec4);
  GLint64 max_block = 0;
  glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &max_block);
  if (bytes > uint64_t(max_block))
    throw TessPipelineError(what + std::to_string(targets) + " targets of " + std::to_string(vertices) +
                            " vertices need " + std::to_string(bytes) +
                            " bytes of morph-target storage (32 per "
                            "vertex and target), more than this GL's GL_MAX_SHADER_STORAGE_BLOCK_SIZE of " +
                            std::to_string(max_block) + " bytes: use fewer targets or vertices");

  for (size_t t = 0; t < targets; ++t)
    for (size_t v = 0; v < vertices; ++v) {
      if (!finite(mesh.positions[t][v]) || !finite(mesh.normals[t][v]))
        throw TessPipelineError(what + "target " + std::to_string(t) + " vertex " + std::to_string(v) +
                                " is not finite: position " + vec_text(mesh.positions[t][v]) + " normal " +
                                vec_text(mesh.normals[t][v]));
    }

  std::vector<glm::vec4> data(static_cast<size_t>(elements));
  for (size_t t = 0; t < targets; ++t)
    for (size_t v = 0; v < vertices; ++v) {
      data[size_t(morphPositionIndex(int(t), int(v), int(vertices)))] = glm::vec4(mesh.positions[t][v], 1.0f);
      data[size_t(morphNormalIndex(int(t), int(v), int(vertices)))] = glm::vec4(mesh.normals[t][v], 0.0f);
    }
  glNamedBufferData(morph_, GLsizeiptr(bytes), data.data(), GL_STATIC_DRAW);
  glNamedBufferData(indices_, GLsizeiptr(mesh.triangles.size() * sizeof(glm::uvec3)), mesh.triangles.data(),
                    GL_STATIC_DRAW);
  check_gl(std::string(kWhat) + ": uploading the mesh");
  triangles_ = mesh.triangles.size();
  vertices_ = vertices;
  targets_ = targets;
}

void TessPipeline::use(const TessSettings& s) const {
  if (triangles_ == 0) throw TessPipelineError(std::string(kWhat) + ": no mesh uploaded");
  if (s.eyes.size() > size_t(kOwlMaxEyes))
    throw TessPipelineError(std::string(kWhat) + ": " + std::to_string(s.eyes.size()) + " eyes, at most " +
                            std::to_string(kOwlMaxEyes) + " are supported");
  const Program& program = current_->program;
  const GLuint p = program.id();
  glUseProgram(p);
  glProgramUniform1i(p, program.uniform("uVertexCount"), GLint(vertices_));
  glProgramUniform1i(p, program.uniform("uTargetCount"), GLint(targets_));
  glProgramUniform1f(p, program.uniform("uMorphBlend"), s.morph_blend);
  glProgramUniform1f(p, program.uniform("uMaxLevel"), s.max_level);
  glProgramUniform1f(p, program.uniform("uEyeExpand"), s.eye_expand);
  glProgramUniform1i(p, program.uniform("uEyeMaskRule"), s.eye_mask_rule ? 1 : 0);
  glProgramUniform1f(p, program.uniform("uPhongAlpha"), s.phong_alpha);
  glProgramUniform1f(p, program.uniform("uTessBlend"), s.tess_blend);
  glProgramUniform1f(p, program.uniform("uEyeFuzz"), s.pattern.fuzz);
  glProgramUniform1f(p, program.uniform("uEyeGap"), s.pattern.gap);
  glProgramUniform1f(p, program.uniform("uEyeThickness"), s.pattern.thickness);
  glProgramUniform1f(p, program.uniform("uEyeWarp"), s.pattern.warp);
  glProgramUniform1f(p, program.uniform("uEyeExponent"), s.pattern.exponent);
  glProgramUniform1f(p, program.uniform("uEyeDepth"), s.pattern.depth);
  glProgramUniformMatrix4fv(p, program.uniform("uObjectToClip"), 1, GL_FALSE, &s.object_to_clip[0][0]);
  glProgramUniform1i(p, program.uniform("uEyeCount"), GLint(s.eyes.size()));
  for (size_t i = 0; i < s.eyes.size(); ++i) {
    const EyeFrame& e = s.eyes[i];
    const std::string index = "[" + std::to_string(i) + "]";
    glProgramUniform3fv(p, program.uniform(("uEyeCentre" + index).c_str()), 1, &e.centre[0]);
    glProgramUniform3fv(p, program.uniform(("uEyeAxis" + index).c_str()), 1, &e.axis[0]);
    glProgramUniform3fv(p, program.uniform(("uEyeUp" + index).c_str()), 1, &e.up[0]);
    glProgramUniform1f(p, program.uniform(("uEyeRadius" + index).c_str()), e.radius);
  }
  // Subroutine uniforms are not program state: they are set after every glUseProgram.
  std::vector<GLuint> selection = current_->subroutine_uniforms;
  selection[current_->subroutine_location] = current_->subroutines[size_t(s.mode)];
  glUniformSubroutinesuiv(GL_TESS_EVALUATION_SHADER, GLsizei(selection.size()), selection.data());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, GLuint(kMorphTargetsBinding), morph_);
  glBindVertexArray(vao_);
  glPatchParameteri(GL_PATCH_VERTICES, 3);
  check_gl(std::string(kWhat) + ": setting the uniforms");
}

void TessPipeline::draw_patches() const {
  glDrawElements(GL_PATCHES, GLsizei(3 * triangles_), GL_UNSIGNED_INT, nullptr);
}

void TessPipeline::draw(const TessSettings& settings) const {
  use(settings);
  draw_patches();
  glBindVertexArray(0);
  check_gl(std::string(kWhat) + ": drawing the patches");
}

uint64_t TessPipeline::count_primitives(const TessSettings& settings) const {
  use(settings);
  DiscardRasterizer discard(framebuffer_);
  glBeginQuery(GL_PRIMITIVES_GENERATED, query_);
  draw_patches();
  glEndQuery(GL_PRIMITIVES_GENERATED);
  GLuint64 count = 0;
  glGetQueryObjectui64v(query_, GL_QUERY_RESULT, &count);
  glBindVertexArray(0);
  check_gl(std::string(kWhat) + ": counting the primitives");
  return count;
}

std::vector<TessVertex> TessPipeline::capture(const TessSettings& settings) const {
  const uint64_t triangles = count_primitives(settings);
  std::vector<TessVertex> out(static_cast<size_t>(3 * triangles));
  if (out.empty()) return out;
  glNamedBufferData(feedback_, GLsizeiptr(out.size() * sizeof(TessVertex)), nullptr, GL_STREAM_READ);
  use(settings);
  {
    DiscardRasterizer discard(framebuffer_);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, feedback_);
    glBeginQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN, written_query_);
    glBeginTransformFeedback(GL_TRIANGLES);
    draw_patches();
    glEndTransformFeedback();
    glEndQuery(GL_TRANSFORM_FEEDBACK_PRIMITIVES_WRITTEN);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
  }
  glBindVertexArray(0);
  GLuint64 written = 0;
  glGetQueryObjectui64v(written_query_, GL_QUERY_RESULT, &written);
  if (written != triangles)
    throw TessPipelineError(std::string(kWhat) + ": transform feedback wrote " + std::to_string(written) +
                            " triangles of the " + std::to_string(triangles) + " generated");
  glGetNamedBufferSubData(feedback_, 0, GLsizeiptr(out.size() * sizeof(TessVertex)), out.data());
  check_gl(std::string(kWhat) + ": capturing the tessellated vertices");
  return out;
}

std::vector<MorphedVertex> TessPipeline::capture_vertex_stage(float morph_blend) const {
  if (vertices_ == 0) throw TessPipelineError(std::string(kWhat) + ": no mesh uploaded");
  std::vector<MorphedVertex> out(vertices_);
  const GLuint p = vertex_program_.id();
  glUseProgram(p);
  glProgramUniform1i(p, vertex_program_.uniform("uVertexCount"), GLint(vertices_));
  glProgramUniform1i(p, vertex_program_.uniform("uTargetCount"), GLint(targets_));
  glProgramUniform1f(p, vertex_program_.uniform("uMorphBlend"), morph_blend);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, GLuint(kMorphTargetsBinding), morph_);
  glNamedBufferData(feedback_, GLsizeiptr(out.size() * sizeof(MorphedVertex)), nullptr, GL_STREAM_READ);
  glBindVertexArray(vao_);
  {
    DiscardRasterizer discard(framebuffer_);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, feedback_);
    glBeginTransformFeedback(GL_POINTS);
    glDrawArrays(GL_POINTS, 0, GLsizei(vertices_));
    glEndTransformFeedback();
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
  }
  glBindVertexArray(0);
  glGetNamedBufferSubData(feedback_, 0, GLsizeiptr(out.size() * sizeof(MorphedVertex)), out.data());
  check_gl(std::string(kWhat) + ": capturing the vertex stage");
  return out;
}

}  // namespace criminowl::harness
