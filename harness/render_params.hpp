// criminowl harness: every parameter of the owl's look, its presets and their JSON form.
//
// RenderParams gathers what the renderer (harness/render.hpp) reads: the wood (WoodParams, every
// layer of glsl/criminowl/wood/wood.glsl), the carved eyes (EyePattern), the shading (ShadeParams:
// glsl/owl/owl_shade.glsl), the camera and the tessellation. `criminowl render --params FILE.json`
// reads the JSON that to_json writes and `criminowl demo` saves; a file may name only some keys
// (the rest keep the preset's or the defaults' values), and an unknown key, a wrong type or a
// non-finite number is an error naming the key.
//
// The presets follow the paper's Figure 5 idea: different looks from parameters alone, the same
// shaders. "paper" is the look of the paper's owl (woodDefaults() and the defaults below).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "criminowl/wood/woodparams.hpp"
#include "harness/tess_pipeline.hpp"

namespace criminowl::harness {

// The shading beyond the wood's albedo and height (glsl/owl/owl_shade.glsl uses each).
struct ShadeParams {
  float roughness = 0.45f;       // GGX roughness of the painted surface
  float chip_roughness = 0.8f;   // of the raw wood where the paint has chipped (height below 0)
  float specular = 0.5f;         // dielectric F0 = 0.08 specular (0.04 at 0.5: paint, varnish)
  float metallic = 0.0f;
  float bump = 0.006f;           // normal perturbation: object units of relief per unit of wood height
  float ao_strength = 1.0f;      // 0: no ambient occlusion, 1: the baked per-vertex AO in full
  float groove_darkening = 0.6f; // the eye grooves' albedo scale at the full carving depth: 1 - this
  float chip_eye_bias = 0.1f;    // the chip layer's cap is lowered by this much at the eyes ...
  float chip_eye_reach = 0.5f;   // ... fading out this many eye radii beyond the disc (eyeMask's expand)
  float exposure = 0.0f;         // EV, applied before the tone map
  float env_intensity = 1.0f;    // scales the environment's radiance
  float env_rotation = 0.0f;     // degrees about +y
  float background_blur = 0.35f; // roughness of the prefiltered level shown behind the owl
};

// An orbit camera around the centre of the owl's bounding sphere (over every morph target).
struct CameraParams {
  float azimuth = 20.0f;    // degrees about +y; 0 looks at the owl's face (from +z)
  float elevation = 8.0f;   // degrees above the horizon, clamped to [-89, 89]
  float distance = 1.0f;    // times the distance at which the bounding sphere just fills the view
  float fov = 30.0f;        // vertical field of view, degrees, clamped to [5, 120]
};

struct RenderParams {
  WoodParams wood = woodDefaults();
  EyePattern eyes;
  ShadeParams shade;
  CameraParams camera;
  TessMode tess_mode = TessMode::Phong;
  float tess_blend = 1.0f;   // TessMode::Blend's weight: 0 flat .. 1 Phong
  float phong_alpha = 0.75f;
  float max_level = 16.0f;   // tessellation level inside the eyes
};

// A bad parameter file or value: the message names the key and what was expected.
struct ParamsError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::vector<std::string> preset_names();             // "paper" first
RenderParams preset(const std::string& name);        // throws ParamsError listing the names
std::string tess_mode_name(TessMode mode);           // "flat", "phong", "blend"
TessMode parse_tess_mode(const std::string& name);   // throws ParamsError

// Every parameter, grouped: {"wood": {...}, "eyes": {...}, "shade": {...}, "camera": {...},
// "tessellation": {...}}; colours as [r, g, b] (linear), enable flags as booleans.
nlohmann::json to_json(const RenderParams& params);
// `base` with the keys of `json` applied; throws ParamsError naming "group.key" for an unknown key,
// a wrong type or a non-finite number.
RenderParams apply_json(RenderParams base, const nlohmann::json& json);
// Reads FILE.json (through apply_json over base); throws ParamsError naming the file (and the line
// and column for a syntax error).
RenderParams load_params(const std::string& path, const RenderParams& base = {});
// Writes atomically (temp + rename); throws std::runtime_error naming the file.
void save_params(const std::string& path, const RenderParams& params);

}  // namespace criminowl::harness
