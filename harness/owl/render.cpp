#include "harness/owl/render.hpp"
#include "harness/io/limits.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>

#include "criminowl/color/linearToSrgb.hpp"
#include "criminowl/color/tonemapACES.hpp"
#include "harness/gpu/environment.hpp"
#include "harness/core/gl_context.hpp"
#include "harness/core/gl_error.hpp"
#include "harness/core/gl_objects.hpp"
#include "harness/core/shader.hpp"
#include "harness/gpu/tess_pipeline.hpp"

namespace criminowl::harness {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// run_ibl takes the context to make current; the renderer runs in whatever context is current.
class CurrentContext final : public GlContext {
 public:
  void make_current() override {}
  std::string backend() const override { return "current"; }
};

// Texture units of the owl's fragment stage and the background.
enum Unit : GLint {
  kIrradiance = 0,
  kPrefiltered = 1,
  kLut = 2,
  kBakeAlbedo = 3,
  kBakeGradient = 4,
  kBakeIndirection = 5
};
constexpr GLuint kWoodBinding = 3, kAoBinding = 4;

void upload_cube(GLuint texture, const std::vector<const CubeImage*>& levels) {
  glBindTexture(GL_TEXTURE_CUBE_MAP, texture);
  glTexStorage2D(GL_TEXTURE_CUBE_MAP, GLsizei(levels.size()), GL_RGB32F, levels.front()->size, levels.front()->size);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  for (size_t level = 0; level < levels.size(); ++level) {
    const CubeImage& cube = *levels[level];
    for (int face = 0; face < 6; ++face)
      glTexSubImage2D(GLenum(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face), GLint(level), 0, 0, cube.size, cube.size, GL_RGB,
                      GL_FLOAT, cube.faces[size_t(face)].data());
  }
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, levels.size() > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, GLint(levels.size()) - 1);
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
    glTexParameteri(GL_TEXTURE_CUBE_MAP, wrap, GL_CLAMP_TO_EDGE);
}

bool same_ibl(const IblParams& a, const IblParams& b) {
  return a.face_size == b.face_size && a.prefilter_mips == b.prefilter_mips &&
         a.prefilter_samples == b.prefilter_samples && a.irradiance_size == b.irradiance_size &&
         a.irradiance_source_size == b.irradiance_source_size && a.lut_size == b.lut_size &&
         a.lut_samples == b.lut_samples && a.filtered == b.filtered && a.environment_mis == b.environment_mis;
}

bool same_chips(const ChipEyeBias& a, const ChipEyeBias& b) {
  if (a.bias != b.bias || a.reach != b.reach || a.eyes.size() != b.eyes.size()) return false;
  for (size_t i = 0; i < a.eyes.size(); ++i) {
    const EyeFrame &x = a.eyes[i], &y = b.eyes[i];
    if (x.centre != y.centre || x.axis != y.axis || x.up != y.up || x.radius != y.radius) return false;
  }
  return true;
}

std::string mib(size_t bytes) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(2) << double(bytes) / (1024.0 * 1024.0) << " MiB";
  return text.str();
}

// An offscreen target: colour attachments of one internal format and a depth buffer, optionally
// multisampled (renderbuffers), else textures that can be read back.
struct Target {
  GlFramebuffer framebuffer;
  std::vector<GLuint> colors;
  GLuint depth = 0;
  bool renderbuffers = false;
  Target(int width, int height, int attachments, int samples) : renderbuffers(samples > 1) {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    colors.resize(size_t(attachments));
    std::vector<GLenum> buffers;
    if (renderbuffers) {
      glGenRenderbuffers(GLsizei(colors.size()), colors.data());
      for (size_t i = 0; i < colors.size(); ++i) {
        glBindRenderbuffer(GL_RENDERBUFFER, colors[i]);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA32F, width, height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GLenum(GL_COLOR_ATTACHMENT0 + i), GL_RENDERBUFFER, colors[i]);
        buffers.push_back(GLenum(GL_COLOR_ATTACHMENT0 + i));
      }
    } else {
      glGenTextures(GLsizei(colors.size()), colors.data());
      for (size_t i = 0; i < colors.size(); ++i) {
        glBindTexture(GL_TEXTURE_2D, colors[i]);
        glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA32F, width, height);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GLenum(GL_COLOR_ATTACHMENT0 + i), GL_TEXTURE_2D, colors[i], 0);
        buffers.push_back(GLenum(GL_COLOR_ATTACHMENT0 + i));
      }
    }
    glGenRenderbuffers(1, &depth);
    glBindRenderbuffer(GL_RENDERBUFFER, depth);
    if (renderbuffers)
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT32F, width, height);
    else
      glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    glDrawBuffers(GLsizei(buffers.size()), buffers.data());
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      release();
      std::ostringstream text;
      text << "owl renderer: the " << width << " x " << height << " render target is incomplete (status 0x" << std::hex
           << status << ")";
      throw std::runtime_error(text.str());
    }
  }
  ~Target() { release(); }
  Target(const Target&) = delete;
  Target& operator=(const Target&) = delete;
  void release() {
    if (renderbuffers)
      glDeleteRenderbuffers(GLsizei(colors.size()), colors.data());
    else
      glDeleteTextures(GLsizei(colors.size()), colors.data());
    colors.clear();
    if (depth) glDeleteRenderbuffers(1, &depth);
    depth = 0;
  }
};

std::vector<float> read_rgba(GLenum attachment, int width, int height) {
  std::vector<float> pixels(size_t(width) * size_t(height) * 4);
  glReadBuffer(attachment);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, pixels.data());
  return pixels;
}

void validate_size(int width, int height) {
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (width <= 0 || height <= 0 || width > max_size || height > max_size)
    throw std::invalid_argument("owl renderer: an image of " + std::to_string(width) + " x " + std::to_string(height) +
                                " pixels is outside 1 .. GL_MAX_RENDERBUFFER_SIZE (" + std::to_string(max_size) + ")");
}

}  // namespace

std::string texture_source_name(TextureSource source) { return source == TextureSource::Live ? "live" : "baked"; }
std::string wood_gradient_name(WoodGradient gradient) {
  return gradient == WoodGradient::Analytic ? "analytic" : "taps";
}
std::string shading_aa_name(ShadingAa aa) { return aa == ShadingAa::Analytic ? "analytic" : "none"; }

float frame_at_time(double seconds, size_t targets) {
  if (targets <= 1 || !std::isfinite(seconds)) return 0.0f;
  const double loop = double(targets - 1);
  double frame = std::fmod(seconds * kOwlFramesPerSecond, loop);
  if (frame < 0) frame += loop;
  return float(std::min(frame, loop));
}

struct OwlRenderer::State {
  const ShaderLibrary& library;
  TessPipeline pipeline;
  Program background;
  GlVertexArray empty_vao;
  MorphMesh mesh;
  glm::vec3 centre{0};
  float radius = 1;

  // IBL
  bool have_ibl = false;
  std::string env_spec;
  IblParams ibl_params;
  IblMaps ibl;
  std::string env_description;
  GlTexture irradiance, prefiltered, lut;

  // AO
  bool have_ao = false;
  bool ao_enabled = false;
  AoSettings ao_settings;
  std::vector<float> ao;
  GlBuffer ao_buffer;

  // Bake
  std::optional<BakedVolume> bake;
  GlTexture dummy3d, dummy3du;

  GlBuffer wood_buffer;
  bool cull = true;
  glm::vec2 jitter{0.0f};        // the camera's sub-pixel offset, pixels (supersampling)
  bool unfiltered = false;       // the G-buffer's point samples, whatever options.aa says
  float footprint_scale = 1.0f;  // 1 / N while N x N supersampling
  RenderOptions options;
  RenderTimes times;

  explicit State(const ShaderLibrary& lib)
      : library(lib),
        pipeline(lib, "programs/owl/owl.frag", "OWL_LIVE_ANALYTIC"),
        background(link_program(
            {compile_shader(GL_VERTEX_SHADER, lib.load("programs/owl/owl_background.vert"), "owl background"),
             compile_shader(GL_FRAGMENT_SHADER, lib.load("programs/owl/owl_background.frag"), "owl background")},
            "owl background")) {
    // 1-texel stand-ins for the bake's samplers when the wood is live (every sampler reads a
    // complete texture of its type).
    const float zero[4] = {0, 0, 0, 0};
    glBindTexture(GL_TEXTURE_3D, dummy3d);
    glTexStorage3D(GL_TEXTURE_3D, 1, GL_RGBA8, 1, 1, 1);
    glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 1, 1, 1, GL_RGBA, GL_FLOAT, zero);
    const unsigned char none[4] = {0, 0, 0, 0};
    glBindTexture(GL_TEXTURE_3D, dummy3du);
    glTexStorage3D(GL_TEXTURE_3D, 1, GL_RGBA8UI, 1, 1, 1);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, 1, 1, 1, GL_RGBA_INTEGER, GL_UNSIGNED_BYTE, none);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    set_sampler_units();
    glProgramUniform1i(background.id(), background.uniform("uPrefiltered"), kPrefiltered);
    check_gl("owl renderer: setting up the owl renderer");
  }

  float live_step() const { return radius / 512.0f; }

  // The eyes the shaders see: the mesh's first kOwlMaxEyes.
  std::vector<EyeFrame> owl_eyes() const {
    return {mesh.eyes.begin(), mesh.eyes.begin() + long(std::min<size_t>(mesh.eyes.size(), kOwlMaxEyes))};
  }

  ChipEyeBias chips(const RenderParams& params) const {
    ChipEyeBias c;
    c.eyes = owl_eyes();
    c.bias = params.shade.chip_eye_bias;
    c.reach = params.shade.chip_eye_reach;
    return c;
  }

  void upload_ao() {
    std::vector<float> values(std::max<size_t>(1, mesh.vertex_count()), 1.0f);
    if (ao_enabled && ao.size() == mesh.vertex_count()) std::copy(ao.begin(), ao.end(), values.begin());
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, ao_buffer);
    glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(values.size() * sizeof(float)), values.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
  }

  // ---- prepare's steps ----

  bool ibl_is_current(const RenderOptions& options) const {
    return have_ibl && env_spec == options.env && same_ibl(ibl_params, options.ibl);
  }

  void prepare_ibl(const RenderOptions& options, const Progress& say) {
    GLint max_cube = 0, max_texture = 0;
    glGetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, &max_cube);
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture);
    options.ibl.validate(max_cube, max_texture);
    say("environment: loading " + options.env);
    const auto start = Clock::now();
    const Environment env = load_environment(options.env);
    say("ibl: " + env.description + ": cube, irradiance, SH9, " + std::to_string(options.ibl.prefilter_mips) +
        " prefiltered mips, BRDF LUT");
    CurrentContext current;
    ibl = run_ibl(current, library, env.image.width, env.image.height, env.image.texels, options.ibl);
    upload_ibl();
    glFinish();
    check_gl("owl renderer: uploading the IBL maps");
    times.ibl = seconds_since(start);
    env_spec = options.env;
    ibl_params = options.ibl;
    env_description = env.description;
    have_ibl = true;
  }

  // The maps run_ibl read back, as the textures the fragment stage samples.
  void upload_ibl() {
    irradiance = GlTexture();
    prefiltered = GlTexture();
    lut = GlTexture();
    upload_cube(irradiance, {&ibl.irradiance});
    std::vector<const CubeImage*> mips;
    for (const auto& m : ibl.prefiltered) mips.push_back(&m);
    upload_cube(prefiltered, mips);
    glBindTexture(GL_TEXTURE_2D, lut);
    glTexStorage2D(GL_TEXTURE_2D, 1, GL_RG32F, ibl.lut_size, ibl.lut_size);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, ibl.lut_size, ibl.lut_size, GL_RG, GL_FLOAT, ibl.lut.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }

  bool ao_is_current(const RenderOptions& options) const {
    if (options.ao != ao_enabled) return false;
    return !options.ao || (have_ao && ao_settings.directions == options.ao_settings.directions &&
                           ao_settings.map_size == options.ao_settings.map_size);
  }

  void prepare_ao(const RenderOptions& options, const Progress& say) {
    if (options.ao) {
      say("ao: " + std::to_string(options.ao_settings.directions) + " directions, " +
          std::to_string(options.ao_settings.map_size) + "^2 depth maps");
      const auto result =
          bake_vertex_ao(mesh.positions.front(), mesh.normals.front(), mesh.triangles, options.ao_settings);
      ao = result.ao;
      times.ao = result.seconds;
      have_ao = true;
      ao_settings = options.ao_settings;
    }
    ao_enabled = options.ao;
    upload_ao();
  }

  BakeSettings bake_settings(const RenderOptions& options, const RenderParams& params) const {
    BakeSettings settings;
    settings.resolution = glm::ivec3(options.bake_res);
    settings.format = options.bake_format;
    settings.bounds = bake_bounds(mesh.positions.front(), options.bake_res);
    settings.wood = params.wood;
    settings.gradient = true;
    settings.chips = chips(params);
    return settings;
  }

  bool bake_is_current(const BakeSettings& settings, bool sparse) const {
    return bake && bake->sparse == sparse && bake->settings.resolution == settings.resolution &&
           bake->settings.format == settings.format &&
           std::memcmp(&bake->settings.wood, &settings.wood, sizeof(WoodParams)) == 0 &&
           same_chips(bake->settings.chips, settings.chips) && bake->settings.bounds.lo == settings.bounds.lo &&
           bake->settings.bounds.hi == settings.bounds.hi;
  }

  // Every rest position the fragment stage can look up: the rest-pose triangles themselves, and
  // within the carving's depth of the triangles the eye mask subdivides (only they are tessellated
  // and displaced: at most `depth` along the normal, 5% for the rounding; the eye discs are flat,
  // so Phong adds no bulge there). Trilinear neighbours are in the apron.
  BrickPlan sparse_plan(const BakeSettings& settings, const RenderParams& params) const {
    TessSettings t;
    t.eyes = owl_eyes();
    t.max_level = params.max_level;
    std::vector<float> radii(mesh.triangles.size(), 0.0f);
    for (size_t k = 0; k < radii.size(); ++k) {
      const glm::vec4 levels = cpu_patch_levels<float>(mesh, k, t);
      if (std::max({levels.x, levels.y, levels.z, levels.w}) > 1.0f) radii[k] = 1.05f * std::abs(params.eyes.depth);
    }
    return plan_bricks(settings, mesh.positions.front(), mesh.triangles, radii);
  }

  void prepare_bake(const RenderOptions& options, const RenderParams& params, const Progress& say) {
    const BakeSettings settings = bake_settings(options, params);
    if (bake_is_current(settings, options.sparse)) return;
    validate_bake(settings);
    bake.reset();
    std::optional<BrickPlan> plan;
    if (options.sparse) plan = sparse_plan(settings, params);
    say("bake: " + std::to_string(options.bake_res) + "^3 " + format_name(options.bake_format) +
        (options.sparse ? " sparse" : " dense"));
    const auto progress = [&say, last = -1](int done, int total) mutable {
      const int decile = done * 10 / std::max(1, total);
      if (decile != last) say("bake: " + std::to_string(done) + "/" + std::to_string(total) + " slices");
      last = decile;
    };
    bake = bake_volume(settings, BakeMethod::Slices, progress, plan ? &*plan : nullptr);
    times.bake = bake->seconds;
  }

  // ---- draw's steps ----

  // The IBL maps and the bake (or its 1-texel stand-ins) on their texture units.
  void bind_maps() const {
    glActiveTexture(GL_TEXTURE0 + kIrradiance);
    glBindTexture(GL_TEXTURE_CUBE_MAP, irradiance);
    glActiveTexture(GL_TEXTURE0 + kPrefiltered);
    glBindTexture(GL_TEXTURE_CUBE_MAP, prefiltered);
    glActiveTexture(GL_TEXTURE0 + kLut);
    glBindTexture(GL_TEXTURE_2D, lut);
    glActiveTexture(GL_TEXTURE0 + kBakeAlbedo);
    glBindTexture(GL_TEXTURE_3D, bake ? bake->albedo_height.id() : dummy3d.id());
    glActiveTexture(GL_TEXTURE0 + kBakeGradient);
    glBindTexture(GL_TEXTURE_3D, bake ? bake->gradient.id() : dummy3d.id());
    glActiveTexture(GL_TEXTURE0 + kBakeIndirection);
    glBindTexture(GL_TEXTURE_3D, bake && bake->sparse ? bake->indirection.id() : dummy3du.id());
    glActiveTexture(GL_TEXTURE0);
  }

  // The environment behind the owl: one full-screen triangle, no depth.
  void draw_background(const FrameCamera& cam, const ShadeParams& sh, float rotation, bool display) const {
    glUseProgram(background.id());
    const glm::mat4 clip_to_object = glm::inverse(cam.object_to_clip());
    glUniformMatrix4fv(background.uniform("uClipToObject"), 1, GL_FALSE, &clip_to_object[0][0]);
    glUniform1f(background.uniform("uPrefilterMips"), float(ibl.prefiltered.size()));
    glUniform1f(background.uniform("uBackgroundBlur"), sh.background_blur);
    glUniform1f(background.uniform("uExposure"), sh.exposure);
    glUniform1f(background.uniform("uEnvIntensity"), sh.env_intensity);
    glUniform1f(background.uniform("uEnvRotation"), rotation);
    glUniform1i(background.uniform("uDisplay"), display ? 1 : 0);
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glBindVertexArray(empty_vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
  }

  // The fragment stage's uniforms and buffers: the texture source, the shading, the wood, the AO.
  // The samplers' texture units, per program (each of the fragment stage's variants).
  void set_sampler_units() {
    const GLuint p = pipeline.program();
    glProgramUniform1i(p, glGetUniformLocation(p, "uIrradiance"), kIrradiance);
    glProgramUniform1i(p, glGetUniformLocation(p, "uPrefiltered"), kPrefiltered);
    glProgramUniform1i(p, glGetUniformLocation(p, "uBrdfLut"), kLut);
    glProgramUniform1i(p, glGetUniformLocation(p, "uBakeAlbedo"), kBakeAlbedo);
    glProgramUniform1i(p, glGetUniformLocation(p, "uBakeGradient"), kBakeGradient);
    glProgramUniform1i(p, glGetUniformLocation(p, "uBakeIndirection"), kBakeIndirection);
  }

  void set_owl_uniforms(const FrameCamera& cam, const RenderParams& params, float rotation, bool display) {
    // The fragment stage compiled for this frame's wood path only (owl.frag's kOwlWoodPath).
    const char* path = bake                                              ? "OWL_BAKED"
                       : options.wood_gradient == WoodGradient::Analytic ? "OWL_LIVE_ANALYTIC"
                                                                         : "OWL_LIVE_TAPS";
    if (pipeline.fragment_define() != path) {
      pipeline.select_fragment_define(path);
      set_sampler_units();
    }
    const ShadeParams& sh = params.shade;
    const GLuint p = pipeline.program();
    const auto u = [&](const char* name) { return glGetUniformLocation(p, name); };
    glProgramUniform3fv(p, u("uEye"), 1, &cam.eye.x);
    glProgramUniform1i(p, u("uTextureSource"), bake ? 1 : 0);
    glProgramUniform1f(p, u("uLiveStep"), live_step());
    glProgramUniform1i(p, u("uLiveTaps"), 7);
    glProgramUniform1i(p, u("uLiveGradient"), options.wood_gradient == WoodGradient::Analytic ? 1 : 0);
    glProgramUniform1i(p, u("uAa"), options.aa == ShadingAa::Analytic && !unfiltered ? 1 : 0);
    glProgramUniform1f(p, u("uFootprintScale"), footprint_scale);
    if (bake) set_bake_uniforms(p);
    glProgramUniform1f(p, u("uPrefilterMips"), float(ibl.prefiltered.size()));
    glProgramUniform1f(p, u("uRoughness"), sh.roughness);
    glProgramUniform1f(p, u("uChipRoughness"), sh.chip_roughness);
    glProgramUniform1f(p, u("uSpecular"), sh.specular);
    glProgramUniform1f(p, u("uMetallic"), sh.metallic);
    glProgramUniform1f(p, u("uBump"), sh.bump);
    glProgramUniform1f(p, u("uAoStrength"), sh.ao_strength);
    glProgramUniform1f(p, u("uGrooveDarkening"), sh.groove_darkening);
    glProgramUniform1f(p, u("uExposure"), sh.exposure);
    glProgramUniform1f(p, u("uEnvIntensity"), sh.env_intensity);
    glProgramUniform1f(p, u("uEnvRotation"), rotation);
    glProgramUniform1i(p, u("uDisplay"), display ? 1 : 0);
    glProgramUniform1f(p, u("uChipEyeBias"), sh.chip_eye_bias);
    glProgramUniform1f(p, u("uChipEyeReach"), sh.chip_eye_reach);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, wood_buffer);
    glBufferData(GL_SHADER_STORAGE_BUFFER, sizeof(WoodParams), &params.wood, GL_DYNAMIC_DRAW);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kWoodBinding, wood_buffer);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kAoBinding, ao_buffer);
  }

  // Where the bake lies and how it is laid out (criminowl/owl/bake_sample.glsl's uBake).
  void set_bake_uniforms(GLuint p) const {
    const auto u = [&](const char* name) { return glGetUniformLocation(p, name); };
    const BakeSettings& bs = bake->settings;
    glProgramUniform3fv(p, u("uBake.lo"), 1, &bs.bounds.lo.x);
    glProgramUniform3fv(p, u("uBake.hi"), 1, &bs.bounds.hi.x);
    glProgramUniform3i(p, u("uBake.resolution"), bs.resolution.x, bs.resolution.y, bs.resolution.z);
    glProgramUniform1i(p, u("uBake.sparse"), bake->sparse ? 1 : 0);
    glProgramUniform3i(p, u("uBake.bricks"), bake->plan.bricks.x, bake->plan.bricks.y, bake->plan.bricks.z);
    const glm::vec3 atlas(bake->plan.atlas_size());
    glProgramUniform3fv(p, u("uBake.atlasSize"), 1, &atlas.x);
  }

  TessSettings tess_settings(const RenderParams& params, float frame, const FrameCamera& cam) const {
    TessSettings t;
    t.morph_blend = std::isfinite(frame) ? frame : 0.0f;
    t.mode = params.tess_mode;
    t.phong_alpha = params.phong_alpha;
    t.tess_blend = params.tess_blend;
    t.max_level = params.max_level;
    t.eyes = owl_eyes();
    t.pattern = params.eyes;
    t.object_to_clip = cam.object_to_clip();
    return t;
  }
};

OwlRenderer::OwlRenderer(const ShaderLibrary& library) : state_(std::make_unique<State>(library)) {}
OwlRenderer::~OwlRenderer() = default;

void OwlRenderer::set_mesh(MorphMesh mesh) {
  State& s = *state_;
  s.pipeline.upload(mesh);  // validates; throws before anything changes
  s.mesh = std::move(mesh);
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (const auto& target : s.mesh.positions)
    for (const auto& p : target) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  s.centre = 0.5f * (lo + hi);
  float r = 0;
  for (const auto& target : s.mesh.positions)
    for (const auto& p : target) r = std::max(r, glm::length(p - s.centre));
  s.radius = r > 0 ? r : 1.0f;
  s.have_ao = false;
  s.ao.assign(s.mesh.vertex_count(), 1.0f);
  s.upload_ao();
  s.bake.reset();
}

const MorphMesh& OwlRenderer::mesh() const { return state_->mesh; }

void OwlRenderer::prepare(const RenderOptions& options, const RenderParams& params, const Progress& progress) {
  State& s = *state_;
  if (s.mesh.triangles.empty()) throw std::logic_error("owl renderer: prepare() before set_mesh()");
  const Progress say = [&](const std::string& line) {
    if (progress) progress(line);
  };
  if (!s.ibl_is_current(options)) s.prepare_ibl(options, say);
  if (!s.ao_is_current(options)) s.prepare_ao(options, say);
  if (options.texture == TextureSource::Baked)
    s.prepare_bake(options, params, say);
  else
    s.bake.reset();
  s.options = options;
  check_gl("owl renderer: preparing the owl");
}

FrameCamera OwlRenderer::camera(const RenderParams& params, int width, int height) const {
  const State& s = *state_;
  const CameraParams& c = params.camera;
  const float aspect = float(std::max(width, 1)) / float(std::max(height, 1));
  const float fov_y = glm::radians(glm::clamp(std::isfinite(c.fov) ? c.fov : 30.0f, 5.0f, 120.0f));
  const float fov_x = 2.0f * std::atan(std::tan(0.5f * fov_y) * aspect);
  const float fit = s.radius / std::sin(0.5f * std::min(fov_x, fov_y));
  const float distance = fit * glm::clamp(std::isfinite(c.distance) ? c.distance : 1.0f, 0.05f, 100.0f);
  const float azimuth = glm::radians(std::isfinite(c.azimuth) ? c.azimuth : 0.0f);
  const float elevation = glm::radians(glm::clamp(std::isfinite(c.elevation) ? c.elevation : 0.0f, -89.0f, 89.0f));
  FrameCamera camera;
  camera.eye = s.centre + distance * glm::vec3(std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
                                               std::cos(elevation) * std::cos(azimuth));
  camera.view = glm::lookAt(camera.eye, s.centre, glm::vec3(0, 1, 0));
  const float near_plane = std::max(distance - 1.5f * s.radius, 0.01f * distance);
  camera.projection = glm::perspective(fov_y, aspect, near_plane, distance + 1.5f * s.radius);
  return camera;
}

void OwlRenderer::draw(const RenderParams& params, float frame, int width, int height, bool display) {
  State& s = *state_;
  if (!s.have_ibl) throw std::logic_error("owl renderer: draw() before prepare()");
  FrameCamera cam = camera(params, width, height);
  if (s.jitter != glm::vec2(0.0f)) {
    // A sub-pixel shift of the image: clip x moves by 2 dx / width (times w, hence the matrix).
    const glm::mat4 shift = glm::translate(
        glm::mat4(1.0f), glm::vec3(2.0f * s.jitter.x / float(width), 2.0f * s.jitter.y / float(height), 0));
    cam.projection = shift * cam.projection;
  }
  const float rotation = glm::radians(std::isfinite(params.shade.env_rotation) ? params.shade.env_rotation : 0.0f);

  glViewport(0, 0, width, height);
  glClearColor(0, 0, 0, 0);
  glClearDepth(1.0);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_BLEND);
  glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
  s.bind_maps();

  const auto start = Clock::now();
  s.draw_background(cam, params.shade, rotation, display);
  s.set_owl_uniforms(cam, params, rotation, display);
  // The owl is closed and its triangles wind counter-clockwise seen from outside (harness/owl_mesh;
  // OBJ files by convention): back faces are never visible, and culling them halves the fragments
  // the wood is evaluated for. The render test checks the coverage is the same without culling.
  if (s.cull) glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  s.pipeline.draw(s.tess_settings(params, frame, cam));
  glDisable(GL_CULL_FACE);
  glFinish();
  s.times.draw = seconds_since(start);
  check_gl("owl renderer: drawing the owl");
}

Image OwlRenderer::render(const RenderParams& params, float frame, int width, int height, int msaa) {
  validate_size(width, height);
  GLint max_samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  const int samples = std::clamp(msaa, 1, std::max(1, int(max_samples)));
  // Before any framebuffer is allocated: the multisampled colour and depth grow with all three.
  if (uint64_t(width) * uint64_t(height) * uint64_t(samples) > limits::kRenderSamples)
    throw std::invalid_argument("owl renderer: " + std::to_string(width) + " x " + std::to_string(height) + " x " +
                                std::to_string(samples) + " samples is more than the render limit of " +
                                std::to_string(limits::kRenderSamples) + " (fewer pixels or less --msaa)");
  State& s = *state_;
  const int n = std::clamp(s.options.ssaa, 1, kMaxSsaa);
  GLint previous = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  Target target(width, height, 1, samples);
  std::optional<Target> resolved;
  if (samples > 1) resolved.emplace(width, height, 1, 1);
  std::vector<float> pixels;
  double draw_seconds = 0, readback_seconds = 0;
  // N x N samples on an ordered grid, each at the centre of its 1/N x 1/N cell of the pixel.
  s.footprint_scale = 1.0f / float(n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      s.jitter =
          n > 1 ? glm::vec2((float(i) + 0.5f) / float(n) - 0.5f, (float(j) + 0.5f) / float(n) - 0.5f) : glm::vec2(0.0f);
      glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
      try {
        draw(params, frame, width, height, false);
      } catch (...) {
        s.jitter = glm::vec2(0.0f);
        s.footprint_scale = 1.0f;
        throw;
      }
      draw_seconds += s.times.draw;
      const auto start = Clock::now();
      if (resolved) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, target.framebuffer);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved->framebuffer);
        glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_FRAMEBUFFER, resolved->framebuffer);
      }
      std::vector<float> sample = read_rgba(GL_COLOR_ATTACHMENT0, width, height);
      if (pixels.empty())
        pixels = std::move(sample);
      else
        for (size_t k = 0; k < pixels.size(); ++k) pixels[k] += sample[k];
      readback_seconds += seconds_since(start);
    }
  }
  s.jitter = glm::vec2(0.0f);
  s.footprint_scale = 1.0f;
  if (n > 1) {
    const float inv = 1.0f / float(n * n);
    for (float& v : pixels) v *= inv;
  }
  s.times.draw = draw_seconds;
  const auto start = Clock::now();
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous));
  check_gl("owl renderer: reading the render back");
  Image image;
  image.width = width;
  image.height = height;
  image.channels = 4;
  image.texels.resize(pixels.size());
  const size_t row = size_t(width) * 4;
  for (int y = 0; y < height; ++y)
    std::memcpy(&image.texels[size_t(height - 1 - y) * row], &pixels[size_t(y) * row], row * sizeof(float));
  s.times.readback = readback_seconds + seconds_since(start);
  return image;
}

GBuffer OwlRenderer::render_gbuffer(const RenderParams& params, float frame, int width, int height) {
  validate_size(width, height);
  GLint previous = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  Target target(width, height, 5, 1);
  state_->unfiltered = true;
  try {
    draw(params, frame, width, height, false);
  } catch (...) {
    state_->unfiltered = false;
    throw;
  }
  state_->unfiltered = false;
  GBuffer g;
  g.width = width;
  g.height = height;
  std::vector<glm::vec4>* outputs[5] = {&g.color, &g.rest_position, &g.rest_normal, &g.normal, &g.view};
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  for (int i = 0; i < 5; ++i) {
    outputs[i]->resize(size_t(width) * size_t(height));
    glGetTextureImage(target.colors[size_t(i)], 0, GL_RGBA, GL_FLOAT, GLsizei(outputs[i]->size() * sizeof(glm::vec4)),
                      outputs[i]->data());
  }
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(previous));
  check_gl("owl renderer: reading the G-buffer back");
  return g;
}

float OwlRenderer::live_step() const { return state_->live_step(); }

void OwlRenderer::set_back_face_culling(bool cull) { state_->cull = cull; }

const RenderTimes& OwlRenderer::times() const { return state_->times; }
const IblMaps& OwlRenderer::ibl() const { return state_->ibl; }
const BakedVolume* OwlRenderer::baked() const { return state_->bake ? &*state_->bake : nullptr; }
const std::vector<float>& OwlRenderer::ao() const { return state_->ao; }
const RenderOptions& OwlRenderer::options() const { return state_->options; }

std::string OwlRenderer::describe_scene() const {
  const State& s = *state_;
  std::string text = "env " + s.env_description;
  if (s.bake) {
    const BakeSettings& b = s.bake->settings;
    text += ", baked " + std::to_string(b.resolution.x) + "^3 " + format_name(b.format) +
            (s.bake->sparse ? " sparse" : " dense") + " (" + mib(s.bake->bytes()) + ")";
  } else {
    text += ", live wood";
  }
  text += s.ao_enabled ? ", AO " + std::to_string(s.ao_settings.directions) + " directions" : ", no AO";
  return text;
}

std::vector<float> display_encode(const Image& linear) {
  const int channels = linear.channels;
  std::vector<float> out(size_t(linear.width) * size_t(linear.height) * 3);
  for (size_t i = 0, n = size_t(linear.width) * size_t(linear.height); i < n; ++i) {
    glm::vec3 c(0.0f);
    for (int k = 0; k < std::min(channels, 3); ++k) c[k] = linear.texels[i * size_t(channels) + size_t(k)];
    if (channels == 1) c = glm::vec3(c.x);
    const glm::vec3 d = criminowl::linearToSrgb(criminowl::tonemapACES(c));
    out[i * 3 + 0] = d.x;
    out[i * 3 + 1] = d.y;
    out[i * 3 + 2] = d.z;
  }
  return out;
}

}  // namespace criminowl::harness
