#include "harness/demo/demo_panel.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include <nlohmann/json.hpp>

#include "harness/gpu/bake.hpp"

namespace criminowl::harness {

namespace {

// One slider. Ctrl+click types a value beyond the range; check_finite() catches what cannot be
// rendered.
struct Slider {
  const char* label;
  float* value;
  float lo, hi;
  const char* format = "%.3f";
};

bool sliders(std::initializer_list<Slider> list) {
  bool changed = false;
  for (const auto& s : list) changed |= ImGui::SliderFloat(s.label, s.value, s.lo, s.hi, s.format);
  return changed;
}

bool flag(const char* label, float& value) {
  bool on = value > 0.5f;
  if (!ImGui::Checkbox(label, &on)) return false;
  value = on ? 1.0f : 0.0f;
  return true;
}

bool colour(const char* label, glm::vec4& value) {
  return ImGui::ColorEdit3(label, &value.x, ImGuiColorEditFlags_Float);
}

// A combo over a list of names; returns true when the choice changed.
bool choose(const char* label, int& index, const std::vector<std::string>& names) {
  bool changed = false;
  const int count = int(names.size());
  index = std::clamp(index, 0, std::max(count - 1, 0));
  if (ImGui::BeginCombo(label, count ? names[size_t(index)].c_str() : "")) {
    for (int i = 0; i < count; ++i) {
      if (ImGui::Selectable(names[size_t(i)].c_str(), i == index)) {
        changed = i != index;
        index = i;
      }
    }
    ImGui::EndCombo();
  }
  return changed;
}

// The wood: each layer's enable flag, colour and floats (criminowl/wood/WoodParams.hpp).
bool wood_section(WoodParams& w) {
  bool changed = false;
  ImGui::PushID("wood");
  if (ImGui::TreeNodeEx("Base colour", ImGuiTreeNodeFlags_DefaultOpen)) {
    changed |= flag("enabled", w.baseEnabled);
    changed |= colour("dark", w.darkColor);
    changed |= colour("light", w.lightColor);
    changed |= sliders({{"frequency", &w.baseFrequency, 0.1f, 10.0f},
                        {"octaves", &w.baseOctaves, 1.0f, 8.0f, "%.0f"},
                        {"contrast", &w.baseContrast, 0.0f, 8.0f},
                        {"height", &w.baseHeight, -1.0f, 1.0f}});
    ImGui::TreePop();
  }
  if (ImGui::TreeNode("Brush marks")) {
    changed |= flag("enabled", w.brushEnabled);
    changed |= sliders({{"strength", &w.brushStrength, 0.0f, 5.0f},
                        {"frequency", &w.brushFrequency, 0.1f, 20.0f},
                        {"stretch", &w.brushStretch, 0.01f, 1.0f},
                        {"warp", &w.brushWarp, 0.0f, 2.0f},
                        {"octaves", &w.brushOctaves, 1.0f, 8.0f, "%.0f"},
                        {"height", &w.brushHeight, -1.0f, 1.0f}});
    ImGui::TreePop();
  }
  if (ImGui::TreeNode("Scratches")) {
    changed |= flag("enabled", w.scratchEnabled);
    changed |= colour("colour", w.scratchColor);
    changed |= sliders({{"strength", &w.scratchStrength, 0.0f, 1.0f},
                        {"frequency", &w.scratchFrequency, 1.0f, 64.0f},
                        {"octaves", &w.scratchOctaves, 1.0f, 8.0f, "%.0f"},
                        {"cap", &w.scratchCap, 0.0f, 1.0f},
                        {"fuzz", &w.scratchFuzz, 0.0f, 0.5f},
                        {"height", &w.scratchHeight, -1.0f, 1.0f}});
    ImGui::TreePop();
  }
  if (ImGui::TreeNode("Veins")) {
    changed |= flag("enabled", w.veinEnabled);
    changed |= colour("colour", w.veinColor);
    changed |= sliders({{"strength", &w.veinStrength, 0.0f, 1.0f},
                        {"frequency", &w.veinFrequency, 0.1f, 20.0f},
                        {"y scale", &w.veinYScale, 0.01f, 1.0f},
                        {"octaves", &w.veinOctaves, 1.0f, 8.0f, "%.0f"},
                        {"cap", &w.veinCap, 0.0f, 1.0f},
                        {"fuzz", &w.veinFuzz, 0.0f, 0.5f},
                        {"height", &w.veinHeight, -1.0f, 1.0f}});
    ImGui::TreePop();
  }
  if (ImGui::TreeNode("Paint chips")) {
    changed |= flag("enabled", w.chipEnabled);
    changed |= colour("colour", w.chipColor);
    changed |= sliders({{"strength", &w.chipStrength, 0.0f, 1.0f},
                        {"frequency", &w.chipFrequency, 0.1f, 10.0f},
                        {"octaves", &w.chipOctaves, 1.0f, 8.0f, "%.0f"},
                        {"cap", &w.chipCap, 0.0f, 1.0f},
                        {"fuzz", &w.chipFuzz, 0.0f, 0.5f},
                        {"height", &w.chipHeight, -1.0f, 1.0f}});
    ImGui::TreePop();
  }
  ImGui::PopID();
  return changed;
}

bool eyes_section(EyePattern& e) {
  return sliders({{"fuzz##eyes", &e.fuzz, 0.0f, 0.5f},
                  {"gap", &e.gap, 0.005f, 0.3f},
                  {"thickness", &e.thickness, 0.0f, 0.3f},
                  {"warp##eyes", &e.warp, 0.0f, 1.0f},
                  {"exponent", &e.exponent, 0.1f, 2.0f},
                  {"depth", &e.depth, 0.0f, 0.1f, "%.4f"}});
}

// Returns {any change, a change the renderer's prepare() must see (the chip bias)}.
std::pair<bool, bool> shade_section(ShadeParams& s) {
  bool changed = sliders({{"roughness", &s.roughness, 0.0f, 1.0f},
                          {"chip roughness", &s.chip_roughness, 0.0f, 1.0f},
                          {"specular", &s.specular, 0.0f, 1.0f},
                          {"metallic", &s.metallic, 0.0f, 1.0f},
                          {"bump", &s.bump, 0.0f, 0.05f, "%.4f"},
                          {"AO strength", &s.ao_strength, 0.0f, 1.0f},
                          {"groove darkening", &s.groove_darkening, 0.0f, 1.0f}});
  const bool chips =
      sliders({{"chip eye bias", &s.chip_eye_bias, 0.0f, 1.0f}, {"chip eye reach", &s.chip_eye_reach, 0.0f, 3.0f}});
  changed |= sliders({{"exposure (EV)", &s.exposure, -5.0f, 5.0f, "%.2f"},
                      {"env intensity", &s.env_intensity, 0.0f, 4.0f},
                      {"env rotation", &s.env_rotation, -180.0f, 180.0f, "%.1f deg"},
                      {"background blur", &s.background_blur, 0.0f, 1.0f}});
  return {changed || chips, chips};
}

bool camera_section(CameraParams& c) {
  return sliders({{"azimuth", &c.azimuth, -180.0f, 180.0f, "%.1f deg"},
                  {"elevation", &c.elevation, -89.0f, 89.0f, "%.1f deg"},
                  {"distance", &c.distance, 0.2f, 5.0f},
                  {"fov", &c.fov, 5.0f, 120.0f, "%.1f deg"}});
}

bool tessellation_section(RenderParams& p) {
  bool changed = false;
  int mode = int(p.tess_mode);
  changed |= ImGui::RadioButton("flat", &mode, int(TessMode::Flat));
  ImGui::SameLine();
  changed |= ImGui::RadioButton("phong", &mode, int(TessMode::Phong));
  ImGui::SameLine();
  changed |= ImGui::RadioButton("blend", &mode, int(TessMode::Blend));
  p.tess_mode = TessMode(mode);
  changed |= sliders({{"blend (flat..phong)", &p.tess_blend, 0.0f, 1.0f},
                      {"phong alpha", &p.phong_alpha, 0.0f, 1.0f},
                      {"max level", &p.max_level, 1.0f, 64.0f, "%.0f"}});
  return changed;
}

// Environment, live/baked, layout, bake size and format: the renderer's options.
bool scene_section(DemoState& state) {
  bool changed = false;
  RenderOptions& o = state.options;
  std::vector<std::string> envs = {"builtin studio", "uniform colour"};
  for (const auto& path : state.hdris) envs.push_back(std::filesystem::path(path).filename().string());
  envs.emplace_back("file...");
  const int file_choice = int(envs.size()) - 1;
  changed |= choose("environment", state.env_choice, envs);
  if (state.env_choice == 1) {
    ImGui::ColorEdit3("radiance", &state.env_uniform.x, ImGuiColorEditFlags_Float | ImGuiColorEditFlags_HDR);
    changed |= ImGui::IsItemDeactivatedAfterEdit();
  } else if (state.env_choice == file_choice) {
    changed |= ImGui::InputText("path (Enter)", &state.env_path, ImGuiInputTextFlags_EnterReturnsTrue);
  }
  // "file..." waits for a path to be entered.
  if (changed && !(state.env_choice == file_choice && state.env_path.empty())) o.env = environment_spec(state);

  int texture = o.texture == TextureSource::Baked ? 1 : 0;
  bool options_changed = ImGui::RadioButton("live", &texture, 0);
  ImGui::SameLine();
  options_changed |= ImGui::RadioButton("baked", &texture, 1);
  o.texture = texture ? TextureSource::Baked : TextureSource::Live;
  if (o.texture == TextureSource::Live) {
    // --wood-gradient: the bump from woodd (one pass) or from seven central-difference taps.
    int gradient = o.wood_gradient == WoodGradient::Taps ? 1 : 0;
    options_changed |= ImGui::RadioButton("analytic gradient", &gradient, 0);
    ImGui::SameLine();
    options_changed |= ImGui::RadioButton("7 taps", &gradient, 1);
    o.wood_gradient = gradient ? WoodGradient::Taps : WoodGradient::Analytic;
  }
  // --aa: the patterns filtered to the pixel's footprint, or point-sampled.
  int aa = o.aa == ShadingAa::None ? 1 : 0;
  options_changed |= ImGui::RadioButton("filtered (aa analytic)", &aa, 0);
  ImGui::SameLine();
  options_changed |= ImGui::RadioButton("point sampled (aa none)", &aa, 1);
  o.aa = aa ? ShadingAa::None : ShadingAa::Analytic;
  // --ssaa: N x N offscreen renders averaged, the ground truth (N^2 times the draw).
  ImGui::SliderInt("supersampling N x N", &o.ssaa, 1, 8);
  options_changed |= ImGui::IsItemDeactivatedAfterEdit();
  if (o.texture == TextureSource::Baked) {
    int sparse = o.sparse ? 1 : 0;
    options_changed |= ImGui::RadioButton("dense", &sparse, 0);
    ImGui::SameLine();
    options_changed |= ImGui::RadioButton("sparse", &sparse, 1);
    o.sparse = sparse != 0;
    // Applied on release: each change re-bakes.
    ImGui::SliderInt("bake resolution", &o.bake_res, 16, 512);
    options_changed |= ImGui::IsItemDeactivatedAfterEdit();
    const std::vector<std::string> formats = {"rgba8", "rgba16f", "rgba32f"};
    int format = int(o.bake_format);
    if (choose("bake format", format, formats)) {
      o.bake_format = parse_bake_format(formats[size_t(format)]);
      options_changed = true;
    }
  }
  options_changed |= ImGui::Checkbox("ambient occlusion", &o.ao);
  return changed || options_changed;
}

void animation_section(DemoState& state) {
  if (ImGui::Button(state.playing ? "Pause" : "Play")) state.playing = !state.playing;
  ImGui::SameLine();
  ImGui::SliderFloat("speed", &state.speed, 0.05f, 4.0f, "%.2fx");
  const float last = float(state.targets > 0 ? state.targets - 1 : 0);
  if (ImGui::SliderFloat("frame", &state.frame, 0.0f, last, "%.2f")) state.playing = false;
}

void timing_section(const DemoState& state) {
  const FrameTimes& t = state.times;
  ImGui::Text("frame %.1f ms (%.1f fps)", t.frame, t.frame > 0 ? 1000.0 / t.frame : 0.0);
  if (!state.showing.empty()) ImGui::Text("showing: %s", state.showing.c_str());
  ImGui::Text("draw: CPU submit %.2f ms, glFinish-bracketed %.2f ms", t.submit, t.finish);
  if (t.gpu < 0)
    ImGui::Text("GPU (GL_TIME_ELAPSED): pending");
  else
    ImGui::Text("GPU (GL_TIME_ELAPSED): %.2f ms%s", t.gpu, t.gpu == 0 ? " (reads 0 on this driver)" : "");
}

// Save, Load and the presets. A loaded file applies over the current parameters (the keys it
// names), as `--params` applies over the preset.
void file_section(DemoState& state) {
  ImGui::InputText("file", &state.params_path);
  if (ImGui::Button("Save")) {
    try {
      save_params(state.params_path, state.params);
      state.message = "saved " + state.params_path;
    } catch (const std::exception& e) {
      state.message = e.what();
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("Load")) {
    try {
      state.params = load_params(state.params_path, state.params);
      state.needs_prepare = true;
      state.message = "loaded " + state.params_path;
    } catch (const std::exception& e) {
      state.message = e.what();
    }
  }
  if (choose("preset", state.preset_choice, preset_names())) {
    state.params = preset(preset_names()[size_t(state.preset_choice)]);
    state.needs_prepare = true;
    state.message = "preset " + preset_names()[size_t(state.preset_choice)];
  }
}

// Every value the sliders can produce must be one `--params` accepts (a typed "inf" is not).
bool check_finite(DemoState& state) {
  try {
    apply_json(RenderParams{}, to_json(state.params));
    return true;
  } catch (const ParamsError& e) {
    state.message = std::string("rejected: ") + e.what();
    return false;
  }
}

}  // namespace

std::string environment_spec(const DemoState& state) {
  const int file_choice = int(state.hdris.size()) + 2;
  if (state.env_choice == 0) return "builtin";
  if (state.env_choice == 1) {
    std::ostringstream text;
    text << "uniform:" << state.env_uniform.r << ',' << state.env_uniform.g << ',' << state.env_uniform.b;
    return text.str();
  }
  if (state.env_choice < file_choice) return state.hdris[size_t(state.env_choice - 2)];
  return state.env_path;
}

void select_environment(DemoState& state, const std::string& spec) {
  if (spec == "builtin") {
    state.env_choice = 0;
    return;
  }
  glm::vec3 c;
  char tail = 0;
  if (std::sscanf(spec.c_str(), "uniform:%f,%f,%f%c", &c.r, &c.g, &c.b, &tail) == 3) {
    state.env_choice = 1;
    state.env_uniform = c;
    return;
  }
  std::error_code ec;
  for (size_t i = 0; i < state.hdris.size(); ++i) {
    if (std::filesystem::equivalent(state.hdris[i], spec, ec)) {
      state.env_choice = int(i) + 2;
      return;
    }
  }
  state.env_choice = int(state.hdris.size()) + 2;
  state.env_path = spec;
}

void draw_panel(DemoState& state) {
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(380, 560), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("criminowl")) {
    ImGui::End();
    return;
  }
  const RenderParams before = state.params;
  bool prepare = false;
  timing_section(state);
  ImGui::TextWrapped("%s", state.scene.c_str());
  if (!state.message.empty()) ImGui::TextWrapped("%s", state.message.c_str());
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
  ImGui::TextWrapped("left drag: orbit, wheel: distance, space: play/pause, tab: panel, esc: quit");
  ImGui::PopStyleColor();
  if (ImGui::CollapsingHeader("Animation", ImGuiTreeNodeFlags_DefaultOpen)) animation_section(state);
  if (ImGui::CollapsingHeader("Parameters file and presets", ImGuiTreeNodeFlags_DefaultOpen)) file_section(state);
  if (ImGui::CollapsingHeader("Scene: environment, texture")) prepare |= scene_section(state);
  if (ImGui::CollapsingHeader("Wood")) prepare |= wood_section(state.params.wood);
  if (ImGui::CollapsingHeader("Eyes")) prepare |= eyes_section(state.params.eyes);
  bool edited = false;
  if (ImGui::CollapsingHeader("Shading")) {
    const auto [any, chips] = shade_section(state.params.shade);
    edited |= any;
    prepare |= chips;
  }
  if (ImGui::CollapsingHeader("Camera")) edited |= camera_section(state.params.camera);
  if (ImGui::CollapsingHeader("Tessellation")) edited |= tessellation_section(state.params);
  ImGui::End();
  if ((prepare || edited) && !check_finite(state)) {
    state.params = before;
    return;
  }
  state.needs_prepare |= prepare;
}

}  // namespace criminowl::harness
