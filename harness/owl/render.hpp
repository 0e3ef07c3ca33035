// criminowl harness: the owl renderer. Everything it draws is a library function that the tests
// check against the CPU: the tessellation stages and the eye displacement (harness/tess_pipeline),
// the layered wood live or baked (glsl/criminowl/wood, harness/bake), its height gradient as a
// normal perturbation, the per-vertex ambient occlusion (harness/ao), Cook-Torrance GGX lit by
// the split-sum IBL (harness/ibl), and the tone map and sRGB encoding (glsl/criminowl/color).
// The fragment stage is glsl/programs/owl/owl.frag; the shading formula itself is glsl/criminowl/owl/owl_shade.glsl,
// mirrored in C++ by criminowl/owl/owl_shade.hpp so that cpu_reference/shade.hpp can shade a G-buffer
// pixel in double and compare it with the GPU's.
//
//   OwlRenderer owl(library);              // a GL 4.5 context must be current
//   owl.set_mesh(generate_owl());
//   owl.prepare(options, params);          // environment + IBL, AO, bake: only what changed
//   Image hdr = owl.render(params, frame, 1280, 720);      // linear radiance, alpha = coverage
//   owl.draw(params, frame, w, h, true);   // into the bound framebuffer, tone-mapped sRGB (a window)
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "harness/gpu/ao.hpp"
#include "harness/gpu/bake.hpp"
#include "harness/gpu/ibl.hpp"
#include "harness/io/image_io.hpp"
#include "harness/io/mesh.hpp"
#include "harness/owl/render_params.hpp"

namespace criminowl::harness {

class ShaderLibrary;

enum class TextureSource { Live, Baked };
std::string texture_source_name(TextureSource source);  // "live", "baked"

// How the live wood's height gradient (the bump's) is taken: from woodd's chain rule in one
// evaluation (criminowl/wood/woodd.glsl), or by central differences over seven evaluations
// (owlWoodTaps). Baked textures store the gradient the bake computed.
enum class WoodGradient { Analytic, Taps };
std::string wood_gradient_name(WoodGradient gradient);  // "analytic", "taps"

// How shading is antialiased within a pixel (geometric edges get the MSAA samples either way):
// analytic filters every pattern to the pixel's footprint (owl.frag: woodd's octaves faded,
// filteredEyeDisplacement's rings, specularAARoughness); none point-samples them.
enum class ShadingAa { Analytic, None };
std::string shading_aa_name(ShadingAa aa);  // "analytic", "none"
// Supersampling: N x N shading samples per pixel (an ordered grid of sub-pixel camera offsets,
// each drawn with the MSAA samples and their linear radiance averaged): the ground truth that
// the filters are measured against. 1 .. kMaxSsaa.
constexpr int kMaxSsaa = 16;

// What the scene needs beyond the per-frame parameters: changing one of these redoes work.
struct RenderOptions {
  std::string env = "builtin";  // builtin | uniform:R,G,B | FILE (harness/gpu/environment.hpp)
  IblParams ibl;
  TextureSource texture = TextureSource::Live;
  WoodGradient wood_gradient = WoodGradient::Analytic;  // live only
  ShadingAa aa = ShadingAa::Analytic;
  int ssaa = 1;         // N: N x N shading samples per pixel (render(); draw() takes one), 1 .. kMaxSsaa
  bool sparse = false;  // baked only: the brick atlas instead of the dense volume
  int bake_res = 128;   // baked only: voxels along each axis of the rest pose's box
  BakeFormat bake_format = BakeFormat::Rgba16f;
  bool ao = true;  // bake and use the per-vertex ambient occlusion
  AoSettings ao_settings;
};

// Seconds of the last time each step ran (glFinish-bracketed wall clock: timer queries read 0 on
// llvmpipe). ibl includes loading the environment; draw is the last render's or draw's.
struct RenderTimes {
  double ibl = 0, ao = 0, bake = 0, draw = 0, readback = 0;
};

// The camera of a frame: object space to clip space, and the eye in object space.
struct FrameCamera {
  glm::mat4 view{1}, projection{1};
  glm::vec3 eye{0};
  glm::mat4 object_to_clip() const { return projection * view; }
};

// A G-buffer read back from a render without multisampling, one record per pixel, rows bottom
// up (GL's order), what the fragment stage shaded: the inputs of cpu_reference/shade.hpp.
struct GBuffer {
  int width = 0, height = 0;
  std::vector<glm::vec4> color;          // linear radiance, .a = 1 where the owl covers the pixel
  std::vector<glm::vec4> rest_position;  // rest pose, displaced; .w = the interpolated AO
  std::vector<glm::vec4> rest_normal;    // .w = 1 + the triangle's third vertex index where covered, 0 elsewhere
  std::vector<glm::vec4> normal;         // morphed, interpolated (before the bump); .w = its first vertex index
  std::vector<glm::vec4> view;           // unit vector from the surface to the eye, object space; .w = its second
  // The input triangle's vertex indices at a covered pixel.
  glm::uvec3 vertices(size_t i) const {
    return {unsigned(normal[i].w), unsigned(view[i].w), unsigned(rest_normal[i].w - 1.0f)};
  }
  size_t index(int x, int y) const { return size_t(y) * size_t(width) + size_t(x); }
  bool covered(size_t i) const { return rest_normal[i].w > 0.5f; }
};

class OwlRenderer {
 public:
  // Builds the programs (throws ShaderError with the mapped log). Needs a current GL 4.5 context.
  explicit OwlRenderer(const ShaderLibrary& library);
  ~OwlRenderer();
  OwlRenderer(const OwlRenderer&) = delete;
  OwlRenderer& operator=(const OwlRenderer&) = delete;

  // Uploads the mesh (TessPipelineError naming the problem) and frames it: the camera looks at
  // the centre of the bounding sphere of every target. Invalidates the AO and the bake.
  void set_mesh(MorphMesh mesh);
  const MorphMesh& mesh() const;

  // Brings the environment and IBL, the AO and the bake up to date with the options and with the
  // params' wood, eyes and chip bias; only what changed is redone. `progress` (may be empty) gets
  // one line per step that runs. Throws what the steps throw (EnvironmentError/ImageError,
  // BakeError, std::invalid_argument for bad IBL or AO settings).
  using Progress = std::function<void(const std::string&)>;
  void prepare(const RenderOptions& options, const RenderParams& params, const Progress& progress = {});

  // The frame's camera for an image of width x height.
  FrameCamera camera(const RenderParams& params, int width, int height) const;

  // Draws background and owl into the framebuffer bound now (viewport width x height, depth
  // test on). display: tone-mapped (criminowl/color/tonemap, ACES fit) and sRGB-encoded, for a
  // window; otherwise linear radiance with the exposure applied. frame is the morph blend in
  // [0, N - 1] (clamped).
  void draw(const RenderParams& params, float frame, int width, int height, bool display);

  // Renders offscreen (RGBA32F, `msaa` samples, resolved) and reads back linear radiance, RGBA,
  // rows top down (image order), alpha = coverage; with options().ssaa N > 1, the mean of N x N
  // such renders at sub-pixel offsets (times().draw their sum). Throws std::invalid_argument for a
  // size beyond GL_MAX_RENDERBUFFER_SIZE or not positive.
  Image render(const RenderParams& params, float frame, int width, int height, int msaa = 4);
  // Renders without multisampling into the G-buffer's targets and reads them all back; shaded
  // unfiltered (ShadingAa::None, one sample) whatever the options, since the CPU reference shades
  // a point.
  GBuffer render_gbuffer(const RenderParams& params, float frame, int width, int height);

  // On by default (the owl is closed); off draws back faces too, for the test that culling hides
  // nothing visible.
  void set_back_face_culling(bool cull);

  // The live wood's central-difference step (object units): the bounding sphere's radius / 512.
  float live_step() const;

  const RenderTimes& times() const;
  const IblMaps& ibl() const;            // after prepare
  const BakedVolume* baked() const;      // null unless the options ask for a bake
  const std::vector<float>& ao() const;  // per vertex; all 1 when the AO is off
  const RenderOptions& options() const;
  std::string describe_scene() const;  // "env builtin studio (1024 x 512), baked 128^3 rgba16f dense (32.00 MiB)"

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Tone-maps linear radiance (criminowl/color: exposure is already in the image) and encodes it
// as sRGB in [0, 1], RGB; what `criminowl render` writes to a PNG.
std::vector<float> display_encode(const Image& linear);

// The frame (morph blend) at time t seconds: the animation runs at kOwlFramesPerSecond through
// the targets and loops (the frame after N - 1 is target 0 again).
constexpr double kOwlFramesPerSecond = 30.0;
float frame_at_time(double seconds, size_t targets);

}  // namespace criminowl::harness
