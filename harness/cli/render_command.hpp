// `criminowl render`: the owl, headless, to PNG (tone-mapped with the ACES fit of
// criminowl/color/tonemap, sRGB-encoded) or EXR (linear radiance, alpha = coverage), one frame or a
// turntable. The scene options (SceneArgs) are shared with `criminowl demo`.
#pragma once

#include <iosfwd>
#include <string>

#include "harness/io/mesh.hpp"
#include "harness/owl/render.hpp"

namespace criminowl::cli {

// What `render` and `demo` both take: the mesh, the look, the scene, the frame.
struct SceneArgs {
  std::string mesh;       // FILE or GLOB of an OBJ sequence; empty: the procedural owl
  int triangles = 40000;  // the procedural owl's budget
  int frames = 200;       // the procedural owl's morph targets
  std::string preset = "paper";
  std::string params;  // FILE.json applied over the preset
  std::string env = "builtin";
  std::string texture = "live";
  std::string wood_gradient = "analytic";  // live only: analytic (woodd) or taps (7 central-difference taps)
  std::string aa = "analytic";             // shading antialiasing: analytic (the footprint filters) or none
  int ssaa = 1;                            // N x N shading samples per pixel, 1 .. harness::kMaxSsaa
  std::string layout = "dense";
  int bake_res = 128;
  std::string bake_format = "rgba16f";
  std::string tess;       // flat | phong | blend; empty: the preset's
  float tess_blend = -1;  // < 0: the preset's
  float frame = -1;       // < 0: unset (frame 0 unless --time)
  double time = -1;       // < 0: unset
  bool no_ao = false;
  int prefilter_samples = 512;
  int lut_samples = 32768;
  int ibl_face = 128;  // environment cube faces and prefiltered mip 0
  int lut_size = 128;
};

// The scene the options describe, every option checked before any GL work: parsed options and
// params (UsageError or ParamsError naming the option or key), the mesh loaded (ObjError), and the
// frame resolved against its targets (UsageError for a frame outside [0, N - 1]).
struct Scene {
  harness::MorphMesh mesh;
  std::string mesh_source;
  harness::RenderOptions options;
  harness::RenderParams params;
  float frame = 0;
};
Scene resolve_scene(const SceneArgs& args);

struct RenderArgs {
  SceneArgs scene;
  std::string out = "owl.png";
  int width = 1280;
  int height = 720;
  int msaa = 4;
  int turntable = 0;  // 0: one frame; N: N frames around the owl, OUT_000.EXT ...
};

int render(const RenderArgs& args, std::ostream& out);

}  // namespace criminowl::cli
