// The command line's grammar (see cli_app.hpp): the options of every command, as main.cpp had them.
#include "harness/cli/cli_app.hpp"

#include <CLI/CLI.hpp>

#include <string>

#include "harness/owl/render_params.hpp"

namespace criminowl::cli {

namespace {

namespace h = criminowl::harness;

// CLI11 reads "-5" into an unsigned as a huge count: only plain digits are a count or a seed.
const CLI::Validator kUnsigned(
    [](std::string& text) {
      const bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
      return digits ? std::string() : "expected a non-negative integer, got \"" + text + "\"";
    },
    "");

// --source, --function, --signature and --include-dir: the same options on eval and check.
void add_source_options(CLI::App* command, SourceArgs& source) {
  command->add_option("--source,-s", source.file, "A GLSL file of your own that defines the function")
      ->check(CLI::ExistingFile);
  command->add_option("--function,-f", source.function, "The function in --source to use");
  command->add_option("--signature", source.signature,
                      "Which overload of --function, as \"float(vec3,float)\" (when the name is overloaded)");
  command
      ->add_option("--include-dir,-I", source.include_dirs,
                   "Where the #includes of --source are found (repeatable), before criminowl's GLSL library")
      ->allow_extra_args(false)
      ->check(CLI::ExistingDirectory);
  command
      ->add_option("--timeout", source.timeout,
                   "Seconds the GPU work of --source may take before it is stopped (it runs in a child process)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
}

CLI::App* add_eval_command(CLI::App& app, EvalArgs& eval_args) {
  auto* eval = app.add_subcommand("eval", "Evaluate one function on each row of a CSV, or list them");
  auto* list = eval->add_flag("--list", eval_args.list,
                              "List the functions: name, input columns, output columns, summary (TAB separated)");
  eval->add_option("function", eval_args.function, "The function to evaluate")->excludes(list);
  eval->add_option("--backend,-b", eval_args.backend,
                   "cpu64, cpu32, gl, gl-frag, vk, cpu16 or vk-f16 (default: cpu64, or gl for a --source function)")
      ->excludes(list);
  eval->add_option("--in,-i", eval_args.in, "Input CSV: a header naming the input columns, then rows; - is stdin")
      ->capture_default_str()
      ->excludes(list);
  eval->add_option("--out,-o", eval_args.out, "Output CSV, written only when complete; - is stdout")
      ->capture_default_str()
      ->excludes(list);
  add_source_options(eval, eval_args.source);
  return eval;
}

CLI::App* add_check_command(CLI::App& app, CheckArgs& check_args) {
  auto* check = app.add_subcommand(
      "check", "Measure each function's error on each backend against cpu64, or against an --expected CSV");
  check->add_option("functions", check_args.functions, "Functions to check (all when none are named)");
  check->add_option("--samples,-n", check_args.samples, "Seeded random samples per function")
      ->capture_default_str()
      ->check(kUnsigned);
  check->add_option("--seed", check_args.seed, "Seed of the random samples")->capture_default_str()->check(kUnsigned);
  // One value per --backend (repeat it, or separate with commas), so that it cannot swallow names.
  check
      ->add_option("--backend,-b", check_args.backends,
                   "cpu64, cpu32, gl, gl-frag, vk, cpu16, vk-f16 (default: all but cpu16 and vk-f16, vk where a Vulkan "
                   "device exists)")
      ->allow_extra_args(false)
      ->delimiter(',');
  check->add_option("--csv", check_args.csv, "Also write the table as CSV to this file (- is stdout)");
  check->add_option("--expected,-e", check_args.expected,
                    "A CSV of inputs and expected outputs (out or out.x, ...), computed by your reference: "
                    "compare with it instead of cpu64");
  check->add_option("--tolerance,-t", check_args.tolerance,
                    "ulp:N, abs:X, rel:X or derived (inside the GLSL precision envelope that the mirror derives), "
                    "or several joined by commas (a sample passes when one holds); overrides the function's own");
  check
      ->add_option("--search", check_args.search,
                   "After the check, hill-climb N evaluations per function and backend for the largest error "
                   "against cpu64, and N for the widest derived envelope, and compare each with N random samples; "
                   "a worst case found beyond the tolerance fails the check")
      ->check(CLI::PositiveNumber);
  check->add_flag("--differential", check_args.differential,
                  "Compare the GL and Vulkan paths with each other (gl or gl-frag against vk, default: those "
                  "backends), list the inputs where they disagree beyond the tolerance, and exit 1 when any does");
  add_source_options(check, check_args.source);
  return check;
}

CLI::App* add_ibl_command(CLI::App& app, IblArgs& args) {
  auto* cmd =
      app.add_subcommand("ibl",
                         "Image-based lighting maps of an environment on the GPU, written as EXR into DIR:\n"
                         "  environment.exr, irradiance.exr (E/pi, convolution), sh_irradiance.exr (E/pi, SH9),\n"
                         "  prefiltered_mip<M>.exr (GGX, roughness M/(mips-1)), brdf_lut.exr (R scale, G bias;\n"
                         "  x NoV, y roughness, from the top), sh9.csv. Cube files are strips of the six faces\n"
                         "  +X -X +Y -Y +Z -Z (6 size x size), rows from the top along GL's t.");
  cmd->add_option("--env", args.env, "FILE (EXR, HDR, ...), builtin, or uniform:R,G,B")->required();
  cmd->add_option("--out", args.out, "output directory DIR (created; written only when all maps are done)")->required();
  cmd->add_option("--size", args.size, "environment and prefiltered face size, a power of two 4..2048 (default 128)");
  cmd->add_option("--samples", args.samples, "GGX samples per prefiltered texel, 1..65536 (default 512)");
  cmd->add_option("--lut-size", args.lut_size, "BRDF LUT size, 1..4096 (default 128)");
  cmd->add_option(
      "--lut-samples", args.lut_samples,
      "GGX samples per LUT texel, 1..65536 (default 32768: a 128 LUT within 2e-3 of the integral down to NoV = 1/256)");
  cmd->add_option("--mips", args.mips, "prefiltered mips, 1..log2(size)+1 (default min(6, log2(size)+1))");
  cmd->add_option("--irradiance-size", args.irradiance_size, "irradiance face size, 1..size (default 32)");
  return cmd;
}

CLI::App* add_bake_command(CLI::App& app, BakeArgs& args) {
  auto* cmd = app.add_subcommand(
      "bake",
      "Bake the owl's wood into 3D textures (albedo + height, height gradient), dense or sparse, and measure it "
      "against "
      "live evaluation on the owl's surface.\nWith --out DIR, writes DIR/bake.json (layout, encodings, sizes) and the "
      "textures as raw little-endian float32 RGBA, x fastest, then y, then z: albedo_height.raw, gradient.raw, and for "
      "--layout sparse indirection.raw (uint8 RGBA per brick: atlas slot x, y, z, 1 when baked).");
  cmd->add_option("--res", args.resolution, "Voxels per axis over the owl's rest-pose bounding box")
      ->capture_default_str()
      ->check(CLI::Range(2, 2048));
  cmd->add_option("--format", args.format, "rgba8, rgba16f or rgba32f")->capture_default_str();
  cmd->add_option("--layout", args.layout, "dense, or sparse: only the 8^3 bricks the surface touches")
      ->capture_default_str();
  cmd->add_option("--method", args.method, "slices (the paper's framebuffer bake) or compute (image3D)")
      ->capture_default_str();
  cmd->add_option("--out", args.out, "Directory to write the volume to (created; nothing is written on an error)");
  cmd->add_option("--mesh", args.mesh, "OBJ file or pattern (first file: the rest pose); default the procedural owl");
  cmd->add_option("--triangles", args.triangles, "Triangle budget of the procedural owl")
      ->capture_default_str()
      ->check(CLI::Range(12, 2000000));
  cmd->add_option("--points", args.points, "Surface points of the accuracy measurement")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000000));
  cmd->add_flag("--no-gradient", args.no_gradient, "Bake albedo + height only");
  cmd->add_flag("--ao", args.ao, "Also bake the per-vertex ambient occlusion and report its cost");
  cmd->add_option("--ao-directions", args.ao_directions, "AO directions over the sphere")
      ->capture_default_str()
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--ao-map", args.ao_map, "AO depth-map size")->capture_default_str()->check(CLI::Range(16, 16384));
  return cmd;
}

CLI::App* add_mesh_command(CLI::App& app, MeshArgs& args) {
  auto* mesh = app.add_subcommand("mesh", "Write the procedural owl as an OBJ sequence, or load and validate one");
  auto* out = mesh->add_option("--out,-o", args.out, "Directory to write DIR/<prefix>_0000.obj ... into");
  auto* frames = mesh->add_option("--frames,-n", args.frames, "Morph targets to write (1 to 100000)")
                     ->capture_default_str()
                     ->needs(out);
  auto* triangles = mesh->add_option("--triangles,-t", args.triangles,
                                     "Triangle budget T of the owl: 12 N^2 triangles, N = round(sqrt(T / 12))")
                        ->capture_default_str()
                        ->needs(out);
  auto* prefix = mesh->add_option("--prefix", args.prefix, "File name prefix")->capture_default_str()->needs(out);
  mesh->add_option("--load,-l", args.load, "OBJ files or patterns (owl_*.obj) to load and validate")
      ->excludes(out)
      ->excludes(frames)
      ->excludes(triangles)
      ->excludes(prefix);
  return mesh;
}

void add_scene_options(CLI::App& cmd, SceneArgs& args) {
  cmd.add_option("--mesh", args.mesh, "OBJ file or pattern of a morph-target sequence (default: the procedural owl)");
  cmd.add_option("--triangles", args.triangles, "Triangle budget of the procedural owl")
      ->capture_default_str()
      ->check(CLI::Range(12, 2000000));
  cmd.add_option("--targets", args.frames, "Morph targets of the procedural owl's animation")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd.add_option(
         "--preset", args.preset,
         "The look: " +
             [] {
               std::string list;
               for (const auto& n : h::preset_names()) list += (list.empty() ? "" : ", ") + n;
               return list;
             }())
      ->capture_default_str();
  cmd.add_option("--params", args.params, "JSON of shader parameters applied over the preset (what `demo` saves)");
  cmd.add_option("--env", args.env, "builtin, uniform:R,G,B, or an equirect HDR/EXR file")->capture_default_str();
  cmd.add_option("--texture", args.texture, "live (the wood evaluated per pixel) or baked (3D textures)")
      ->capture_default_str();
  cmd.add_option("--wood-gradient", args.wood_gradient,
                 "The live wood's height gradient (the bump): analytic (woodd, one evaluation) or taps (central "
                 "differences, seven)")
      ->capture_default_str();
  cmd.add_option("--aa", args.aa,
                 "Shading antialiasing: analytic (every pattern filtered to the pixel's footprint, the roughness "
                 "widened by the normals it averages) or none (point samples)")
      ->capture_default_str();
  cmd.add_option("--ssaa", args.ssaa,
                 "N: N x N shading samples per pixel (sub-pixel camera offsets, averaged; the ground truth "
                 "for measuring the filters), 1 .. 16; in the demo, N x N offscreen renders a frame)")
      ->capture_default_str();
  cmd.add_option("--layout", args.layout, "Baked layout: dense, or sparse (only the bricks the surface touches)")
      ->capture_default_str();
  cmd.add_option("--bake-res", args.bake_res, "Baked voxels per axis")
      ->capture_default_str()
      ->check(CLI::Range(2, 2048));
  cmd.add_option("--bake-format", args.bake_format, "rgba8, rgba16f or rgba32f")->capture_default_str();
  cmd.add_option("--tess", args.tess, "Tessellation: flat, phong or blend (default: the preset's, phong)");
  cmd.add_option("--tess-blend", args.tess_blend, "The blend mode's weight, 0 flat .. 1 Phong")
      ->check(CLI::Range(0.0, 1.0));
  auto* frame = cmd.add_option("--frame", args.frame, "Morph blend in [0, N - 1] (N targets)");
  cmd.add_option("--time", args.time, "Seconds into the looping animation (30 frames a second)")
      ->check(CLI::Range(0.0, 1e9))
      ->excludes(frame);
  cmd.add_flag("--no-ao", args.no_ao, "Without the baked ambient occlusion");
  cmd.add_option("--ibl-samples", args.prefilter_samples, "GGX samples per prefiltered texel")
      ->capture_default_str()
      ->check(CLI::Range(1, 1 << 20));
  cmd.add_option("--ibl-face", args.ibl_face, "Texels per face edge of the environment cube and prefiltered mip 0")
      ->capture_default_str()
      ->check(CLI::Range(4, 2048));
  cmd.add_option("--lut-size", args.lut_size, "BRDF LUT texels per side")
      ->capture_default_str()
      ->check(CLI::Range(2, 4096));
  cmd.add_option("--lut-samples", args.lut_samples, "GGX samples per BRDF-LUT texel")
      ->capture_default_str()
      ->check(CLI::Range(1, 1 << 22));
}

CLI::App* add_render_command(CLI::App& app, RenderArgs& args) {
  auto* cmd = app.add_subcommand(
      "render",
      "Render the carved wooden owl headless (EGL): PNG is tone-mapped (ACES filmic fit, Narkowicz 2015) and "
      "sRGB-encoded, EXR is linear radiance with alpha = coverage. Prints one summary line: renderer, time per "
      "stage, output.");
  cmd->add_option("--out,-o", args.out, "Output file, .png or .exr (a turntable writes OUT_000.EXT, ...)")
      ->capture_default_str();
  cmd->add_option("--width", args.width, "Image width")->capture_default_str()->check(CLI::Range(1, 16384));
  cmd->add_option("--height", args.height, "Image height")->capture_default_str()->check(CLI::Range(1, 16384));
  cmd->add_option("--msaa", args.msaa, "Samples per pixel (1: none)")->capture_default_str()->check(CLI::Range(1, 16));
  cmd->add_option("--turntable", args.turntable, "Render N frames around the owl (azimuth + 360 i / N)")
      ->check(CLI::Range(1, 3600));
  add_scene_options(*cmd, args.scene);
  return cmd;
}

CLI::App* add_demo_command(CLI::App& app, DemoArgs& args) {
  auto* cmd = app.add_subcommand(
      "demo",
      "The owl in a window (GLFW + Dear ImGui): left drag orbits, the wheel zooms, space plays or pauses, tab hides "
      "the panel of every parameter, esc quits.\nWith --frames N it draws N frames paused at --frame and exits; "
      "--screenshot FILE.png saves the last one without the panel (what `criminowl render --msaa 1` writes for the "
      "same options). Needs a display: run it under xvfb-run where there is none.");
  add_scene_options(*cmd, args.scene);
  cmd->add_option("--width", args.width, "Window width")->capture_default_str()->check(CLI::Range(1, 16384));
  cmd->add_option("--height", args.height, "Window height")->capture_default_str()->check(CLI::Range(1, 16384));
  cmd->add_option("--frames", args.frames, "Draw this many frames (paused) and exit")->check(CLI::Range(1, 1000000));
  cmd->add_option("--screenshot", args.screenshot, "Save the last of --frames as PNG (written complete or not at all)");
  cmd->add_flag("--no-ui", args.no_ui, "No panel");
  cmd->add_option("--budget", args.budget_ms,
                  "Frame-time budget in ms while the camera, the animation or a parameter moves: the demo draws "
                  "fewer pixels and a coarser eye tessellation to meet it, and refines to full quality when still "
                  "(0: always full quality)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 60000.0));
  cmd->add_option("--orbit-frames", args.orbit_frames,
                  "With --frames: the first K frames orbit the camera 2 degrees a frame, as a drag would (to measure "
                  "the frame time while moving; the log prints both)")
      ->check(CLI::Range(1, 1000000));
  return cmd;
}

CLI::App* add_figures_command(CLI::App& app, FiguresArgs& args) {
  auto* cmd = app.add_subcommand(
      "figures",
      "Regenerate the figures of \"Principles of Rendering: Criminowl\" as labelled PNGs in DIR: "
      "fig2_noise_layers.png (the wood's layers, z slices on the CPU), fig3_height_normal.png (height and normal "
      "map), fig4_poses.png (two key poses), fig5_looks.png (one render per preset), tessellation.png (flat, Phong, "
      "blend). Written all together or not at all; docs/figures.md says how each is made.");
  cmd->add_option("--out,-o", args.out, "Output directory DIR (created when its parent exists)")->required();
  const auto tile = CLI::Range(kFigureTileMin, kFigureTileMax);
  cmd->add_option("--width", args.width, "Width of each rendered tile")->capture_default_str()->check(tile);
  cmd->add_option("--height", args.height, "Height of each rendered tile")->capture_default_str()->check(tile);
  cmd->add_option("--slice", args.slice, "Side of each wood slice tile (figures 2 and 3)")
      ->capture_default_str()
      ->check(tile);
  cmd->add_option("--only", args.only,
                  "Only these figures (comma separated): fig2_noise_layers, fig3_height_normal, fig4_poses, "
                  "fig5_looks, tessellation, or fig2 ... fig5")
      ->delimiter(',');
  cmd->add_option("--env", args.env, "builtin, uniform:R,G,B, or an equirect HDR/EXR file")->capture_default_str();
  return cmd;
}

}  // namespace

CliCommands build_app(CLI::App& app, CliArgs& args) {
  app.name("criminowl");
  app.description("Evaluate and check the criminowl shader functions on the C++ mirrors and on GL.");
  app.require_subcommand(1, 1);
  CliCommands commands;
  commands.eval = add_eval_command(app, args.eval);
  commands.check = add_check_command(app, args.check);
  commands.info = app.add_subcommand("info", "Show the headless GL context and the GLSL directories");
  commands.ibl = add_ibl_command(app, args.ibl);
  commands.bake = add_bake_command(app, args.bake);
  commands.mesh = add_mesh_command(app, args.mesh);
  commands.render = add_render_command(app, args.render);
  commands.demo = add_demo_command(app, args.demo);
  commands.figures = add_figures_command(app, args.figures);
  return commands;
}

}  // namespace criminowl::cli
