// The GPU backends: `gl` runs the generated compute wrapper over SSBOs, `gl-frag` runs the
// generated fragment wrapper with GL 4.1 calls only (glTexImage2D, framebuffer objects,
// glReadPixels), so it also runs where compute shaders do not (macOS stops at 4.1), and `vk` runs
// the compute wrapper compiled to SPIR-V on a Vulkan device (storage buffers, push constants).
#include <epoxy/gl.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <map>
#include <ostream>
#include <stdexcept>
#include <tuple>

#include "harness/core/codegen.hpp"
#include "harness/core/engine.hpp"
#include "harness/core/gl_context.hpp"
#include "harness/core/gl_error.hpp"
#include "harness/core/shader.hpp"
#include "harness/core/half_glsl.hpp"
#include "harness/core/spirv.hpp"
#include "harness/core/vk_context.hpp"

namespace criminowl::harness {

namespace {

// vk-f16 needs shaderFloat16; without it, VulkanUnavailable (a usage error of --backend vk-f16).
void require_float16(const VulkanDeviceInfo& info) {
  if (!info.float16)
    throw VulkanUnavailable("the Vulkan device " + info.name +
                            " has no shaderFloat16, so float16_t arithmetic cannot run on it");
}

// Samples per dispatch or draw: keeps buffers and textures far below the limits (an SSBO of
// 2^20 samples of 16 components is 64 MiB; a 2048 x 512 texture is within any 4.1 limit).
constexpr size_t kBatch = size_t(1) << 20;
constexpr int kFragmentWidth = 2048;

uint32_t to_word(double v, ScalarKind kind) {
  uint32_t word;
  switch (kind) {
    case ScalarKind::Float: {
      const float f = float(v);
      std::memcpy(&word, &f, sizeof word);
      return word;
    }
    case ScalarKind::Int: {
      const int32_t i = int32_t(v);
      std::memcpy(&word, &i, sizeof word);
      return word;
    }
    case ScalarKind::Uint: return uint32_t(v);
  }
  return 0;
}

double from_word(uint32_t word, ScalarKind kind) {
  switch (kind) {
    case ScalarKind::Float: {
      float f;
      std::memcpy(&f, &word, sizeof f);
      return f;
    }
    case ScalarKind::Int: {
      int32_t i;
      std::memcpy(&i, &word, sizeof i);
      return i;
    }
    case ScalarKind::Uint: return word;
  }
  return 0;
}

}  // namespace

struct GpuRunner::Impl {
  GlContext* context;  // null: vk only
  const ShaderLibrary& library;
  // By GLSL file, function and argument types, so that a user's function of a library function's
  // name, and each overload, is its own.
  std::map<std::tuple<std::string, std::string, std::string, Backend>, Program> programs;
  std::map<std::tuple<std::string, std::string, std::string, Backend>, ComputeProgram> vk_programs;
  GLuint vao = 0;

  Impl(GlContext* c, const ShaderLibrary& l) : context(c), library(l) {}

  GlContext& gl(Backend backend) {
    if (!context)
      throw std::invalid_argument(backend_name(backend) + " needs a GL context: this GpuRunner was made without one");
    return *context;
  }

  const Program& program(const FunctionSpec& spec, Backend backend) {
    std::string types;
    for (const auto& arg : spec.args) types += arg.type.glsl() + ",";
    const auto key = std::make_tuple(spec.glsl_include, spec.glsl_function(), types, backend);
    auto it = programs.find(key);
    if (it != programs.end()) return it->second;
    gl(backend).make_current();
    // A user's include directories come before criminowl's library.
    std::vector<std::filesystem::path> dirs = spec.glsl_dirs;
    dirs.insert(dirs.end(), library.directories().begin(), library.directories().end());
    const ShaderLibrary search(std::move(dirs));
    GLuint id = 0;
    if (backend == Backend::Gl) {
      const ShaderSource src = search.expand(compute_wrapper(spec), "<compute wrapper of " + spec.name + ">");
      id = link_program({compile_shader(GL_COMPUTE_SHADER, src, spec.name)}, spec.name + " (gl)");
    } else {
      const ShaderSource vs = search.expand(fullscreen_vertex_shader(), "<full-screen triangle>");
      const ShaderSource fs = search.expand(fragment_wrapper(spec), "<fragment wrapper of " + spec.name + ">");
      id = link_program(
          {compile_shader(GL_VERTEX_SHADER, vs, spec.name), compile_shader(GL_FRAGMENT_SHADER, fs, spec.name)},
          spec.name + " (gl-frag)");
    }
    return programs.emplace(key, Program(id)).first->second;
  }

  static std::tuple<std::string, std::string, std::string> key_of(const FunctionSpec& spec) {
    std::string types;
    for (const auto& arg : spec.args) types += arg.type.glsl() + ",";
    return {spec.glsl_include, spec.glsl_function(), types};
  }

  const ComputeProgram& vk_program(const FunctionSpec& spec, Backend backend) {
    const auto [include, function, types] = key_of(spec);
    const auto key = std::make_tuple(include, function, types, backend);
    auto it = vk_programs.find(key);
    if (it != vk_programs.end()) return it->second;
    VulkanDevice& device = shared_vulkan_device();
    const bool half = backend == Backend::VkF16;
    const std::string what = spec.name + " (" + backend_name(backend) + ")";
    if (half) require_float16(device.info());
    std::vector<std::filesystem::path> dirs = spec.glsl_dirs;
    dirs.insert(dirs.end(), library.directories().begin(), library.directories().end());
    const ShaderLibrary search(std::move(dirs));
    ShaderSource src = search.expand(compute_wrapper(spec, half ? ComputeTarget::VulkanFloat16 : ComputeTarget::Vulkan),
                                     "<vulkan compute wrapper of " + spec.name + ">");
    if (half) {  // the library, and a user's file, in float16_t; the wrapper's own code as written
      const size_t wrapper = src.text.rfind(kHalfWrapperMarker);  // the wrapper's, after every include
      if (wrapper == std::string::npos) throw std::logic_error(what + ": the wrapper lost its marker line");
      src.text = to_float16_glsl(src.text.substr(0, wrapper)) + src.text.substr(wrapper);
    }
    const std::vector<uint32_t> spirv = compile_compute_spirv(src, half ? spec.name + " in float16_t" : spec.name);
    return vk_programs.emplace(key, device.compile(spirv, 2, 8, what)).first->second;
  }

  std::vector<double> run_vulkan(const FunctionSpec& spec, Backend backend, const InputSet& inputs) {
    const ComputeProgram& prog = vk_program(spec, backend);
    VulkanDevice& device = shared_vulkan_device();
    const int in_n = spec.input_components(), out_n = spec.output_components();
    const auto kinds = spec.input_kinds();
    std::vector<double> out(inputs.size() * size_t(out_n));
    if (inputs.size() == 0) return out;
    const size_t batch = std::min(inputs.size(), kBatch);
    std::vector<uint32_t> words, results;
    for (size_t first = 0; first < inputs.size(); first += batch) {
      const size_t count = std::min(batch, inputs.size() - first);
      words.resize(count * size_t(in_n));
      results.assign(count * size_t(out_n), 0u);
      for (size_t i = 0; i < count; ++i) {
        const double* v = inputs.sample(first + i);
        for (int k = 0; k < in_n; ++k) words[i * size_t(in_n) + size_t(k)] = to_word(v[k], kinds[size_t(k)]);
      }
      device.dispatch(prog, {&words, &results}, {0u, uint32_t(count)},
                      uint32_t((count + kComputeGroupSize - 1) / kComputeGroupSize),
                      spec.name + " (" + backend_name(backend) + ")");
      for (size_t i = 0; i < count * size_t(out_n); ++i)
        out[first * size_t(out_n) + i] = from_word(results[i], spec.result.kind);
    }
    return out;
  }

  std::vector<double> run_compute(const FunctionSpec& spec, const InputSet& inputs) {
    const Program& prog = program(spec, Backend::Gl);
    const int in_n = spec.input_components(), out_n = spec.output_components();
    const auto kinds = spec.input_kinds();
    std::vector<double> out(inputs.size() * size_t(out_n));
    if (inputs.size() == 0) return out;
    const size_t batch = std::min(inputs.size(), kBatch);
    GLuint buffers[2];
    glGenBuffers(2, buffers);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffers[0]);
    glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(batch * size_t(in_n) * 4), nullptr, GL_STREAM_DRAW);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffers[1]);
    glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(batch * size_t(out_n) * 4), nullptr, GL_STREAM_READ);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, buffers[0]);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, buffers[1]);
    glUseProgram(prog.id());
    glUniform1ui(prog.uniform("uFirst"), 0u);
    std::vector<uint32_t> words(batch * size_t(in_n));
    std::vector<uint32_t> results(batch * size_t(out_n));
    for (size_t first = 0; first < inputs.size(); first += batch) {
      const size_t count = std::min(batch, inputs.size() - first);
      for (size_t i = 0; i < count; ++i) {
        const double* v = inputs.sample(first + i);
        for (int k = 0; k < in_n; ++k) words[i * size_t(in_n) + size_t(k)] = to_word(v[k], kinds[size_t(k)]);
      }
      glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffers[0]);
      glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(count * size_t(in_n) * 4), words.data());
      glUniform1ui(prog.uniform("uCount"), GLuint(count));
      glDispatchCompute(GLuint((count + kComputeGroupSize - 1) / kComputeGroupSize), 1, 1);
      glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
      glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffers[1]);
      glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(count * size_t(out_n) * 4), results.data());
      for (size_t i = 0; i < count * size_t(out_n); ++i)
        out[first * size_t(out_n) + i] = from_word(results[i], spec.result.kind);
    }
    glDeleteBuffers(2, buffers);
    check_gl(spec.name + " (gl)");
    return out;
  }

  std::vector<double> run_fragment(const FunctionSpec& spec, const InputSet& inputs) {
    const Program& prog = program(spec, Backend::GlFrag);
    const int in_n = spec.input_components(), out_n = spec.output_components();
    const int textures = fragment_input_textures(spec);
    const auto kinds = spec.input_kinds();
    std::vector<double> out(inputs.size() * size_t(out_n));
    if (inputs.size() == 0) return out;
    if (!vao) glGenVertexArrays(1, &vao);
    const size_t batch = std::min(inputs.size(), kBatch);
    const int width = int(std::min<size_t>(batch, kFragmentWidth));
    const int max_rows = int((batch + size_t(width) - 1) / size_t(width));

    std::vector<GLuint> input_tex(static_cast<size_t>(textures));
    glGenTextures(textures, input_tex.data());
    GLuint target = 0, fbo = 0;
    glGenTextures(1, &target);
    glBindTexture(GL_TEXTURE_2D, target);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    const bool words = spec.result.kind != ScalarKind::Float;
    if (words) {
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32UI, width, max_rows, 0, GL_RGBA_INTEGER, GL_UNSIGNED_INT, nullptr);
    } else {
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, max_rows, 0, GL_RGBA, GL_FLOAT, nullptr);
    }
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target, 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error(spec.name + " (gl-frag): the " + (words ? "RGBA32UI" : "RGBA32F") +
                               " framebuffer is incomplete");

    glUseProgram(prog.id());
    for (int t = 0; t < textures; ++t) glUniform1i(prog.uniform(("uInput" + std::to_string(t)).c_str()), t);
    glBindVertexArray(vao);
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);

    std::vector<uint32_t> texels(size_t(width) * size_t(max_rows) * 4);
    std::vector<float> pixels(words ? 0 : size_t(width) * size_t(max_rows) * 4);
    std::vector<uint32_t> pixel_words(words ? size_t(width) * size_t(max_rows) * 4 : 0);
    for (size_t first = 0; first < inputs.size(); first += batch) {
      const size_t count = std::min(batch, inputs.size() - first);
      const int rows = int((count + size_t(width) - 1) / size_t(width));
      for (int t = 0; t < textures; ++t) {
        std::fill(texels.begin(), texels.end(), 0u);
        for (size_t i = 0; i < count; ++i) {
          const double* v = inputs.sample(first + i);
          for (int lane = 0; lane < 4; ++lane) {
            const int k = t * 4 + lane;
            if (k < in_n) texels[i * 4 + size_t(lane)] = to_word(v[k], kinds[size_t(k)]);
          }
        }
        glActiveTexture(GLenum(GL_TEXTURE0 + t));
        glBindTexture(GL_TEXTURE_2D, input_tex[size_t(t)]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32UI, width, rows, 0, GL_RGBA_INTEGER, GL_UNSIGNED_INT, texels.data());
      }
      glViewport(0, 0, width, rows);
      glDrawArrays(GL_TRIANGLES, 0, 3);
      if (words) {
        glReadPixels(0, 0, width, rows, GL_RGBA_INTEGER, GL_UNSIGNED_INT, pixel_words.data());
        for (size_t i = 0; i < count; ++i)
          for (int c = 0; c < out_n; ++c)
            out[(first + i) * size_t(out_n) + size_t(c)] = from_word(pixel_words[i * 4 + size_t(c)], spec.result.kind);
      } else {
        glReadPixels(0, 0, width, rows, GL_RGBA, GL_FLOAT, pixels.data());
        for (size_t i = 0; i < count; ++i)
          for (int c = 0; c < out_n; ++c) out[(first + i) * size_t(out_n) + size_t(c)] = pixels[i * 4 + size_t(c)];
      }
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(1, &target);
    glDeleteTextures(textures, input_tex.data());
    glActiveTexture(GL_TEXTURE0);
    check_gl(spec.name + " (gl-frag)");
    return out;
  }
};

GpuRunner::GpuRunner(GlContext& context, const ShaderLibrary& library)
    : impl_(std::make_unique<Impl>(&context, library)) {}

GpuRunner::GpuRunner(const ShaderLibrary& library) : impl_(std::make_unique<Impl>(nullptr, library)) {}

GpuRunner::~GpuRunner() {
  if (impl_ && impl_->vao && impl_->context) {
    impl_->context->make_current();
    glDeleteVertexArrays(1, &impl_->vao);
  }
}

void GpuRunner::prepare(const FunctionSpec& spec, Backend backend) {
  if (backend_needs_vulkan(backend)) {
    impl_->vk_program(spec, backend);
  } else if (backend_needs_gl(backend)) {
    impl_->program(spec, backend);
  }
}

std::vector<double> GpuRunner::run(const FunctionSpec& spec, Backend backend, const InputSet& inputs) {
  if (backend_needs_vulkan(backend)) return impl_->run_vulkan(spec, backend, inputs);
  impl_->gl(backend).make_current();
  switch (backend) {
    case Backend::Gl: return impl_->run_compute(spec, inputs);
    case Backend::GlFrag: return impl_->run_fragment(spec, inputs);
    default: throw std::invalid_argument("GpuRunner runs gl, gl-frag and vk, not " + backend_name(backend));
  }
}

std::unique_ptr<GpuRunner> make_gpu_runner(const std::vector<Backend>& backends, const ShaderLibrary& library,
                                           std::ostream& devices) {
  const bool gl = std::any_of(backends.begin(), backends.end(), backend_needs_gl);
  const bool vk = std::any_of(backends.begin(), backends.end(), backend_needs_vulkan);
  std::unique_ptr<GpuRunner> runner;
  if (gl) {
    auto& context = shared_headless_context();
    devices << "renderer: " << context.describe() << std::endl;
    runner = std::make_unique<GpuRunner>(context, library);
  }
  if (vk) {
    const VulkanDeviceInfo& info = shared_vulkan_device().info();  // first: it may throw
    if (std::find(backends.begin(), backends.end(), Backend::VkF16) != backends.end()) require_float16(info);
    devices << "vulkan: " << info.describe() << std::endl;
    if (!runner) runner = std::make_unique<GpuRunner>(library);
  }
  return runner;
}

}  // namespace criminowl::harness
