#include "harness/owl/render_params.hpp"
#include "harness/io/limits.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include "harness/io/atomic_file.hpp"

namespace criminowl::harness {

namespace {

using json = nlohmann::json;

template <class S>
using FloatField = std::pair<const char*, float S::*>;

// The wood's floats by the names of the struct's members (glsl/criminowl/wood/WoodParams.glsl).
// Enable flags are written as booleans and read as booleans or numbers (> 0.5 is on).
const std::vector<FloatField<WoodParams>>& wood_floats() {
  static const std::vector<FloatField<WoodParams>> fields = {
      {"baseFrequency", &WoodParams::baseFrequency},
      {"baseOctaves", &WoodParams::baseOctaves},
      {"baseContrast", &WoodParams::baseContrast},
      {"baseHeight", &WoodParams::baseHeight},
      {"brushStrength", &WoodParams::brushStrength},
      {"brushFrequency", &WoodParams::brushFrequency},
      {"brushStretch", &WoodParams::brushStretch},
      {"brushWarp", &WoodParams::brushWarp},
      {"brushOctaves", &WoodParams::brushOctaves},
      {"brushHeight", &WoodParams::brushHeight},
      {"scratchStrength", &WoodParams::scratchStrength},
      {"scratchFrequency", &WoodParams::scratchFrequency},
      {"scratchOctaves", &WoodParams::scratchOctaves},
      {"scratchCap", &WoodParams::scratchCap},
      {"scratchFuzz", &WoodParams::scratchFuzz},
      {"scratchHeight", &WoodParams::scratchHeight},
      {"veinStrength", &WoodParams::veinStrength},
      {"veinFrequency", &WoodParams::veinFrequency},
      {"veinYScale", &WoodParams::veinYScale},
      {"veinOctaves", &WoodParams::veinOctaves},
      {"veinCap", &WoodParams::veinCap},
      {"veinFuzz", &WoodParams::veinFuzz},
      {"veinHeight", &WoodParams::veinHeight},
      {"chipStrength", &WoodParams::chipStrength},
      {"chipFrequency", &WoodParams::chipFrequency},
      {"chipOctaves", &WoodParams::chipOctaves},
      {"chipCap", &WoodParams::chipCap},
      {"chipFuzz", &WoodParams::chipFuzz},
      {"chipHeight", &WoodParams::chipHeight},
  };
  return fields;
}

const std::vector<FloatField<WoodParams>>& wood_flags() {
  static const std::vector<FloatField<WoodParams>> fields = {
      {"baseEnabled", &WoodParams::baseEnabled},       {"brushEnabled", &WoodParams::brushEnabled},
      {"scratchEnabled", &WoodParams::scratchEnabled}, {"veinEnabled", &WoodParams::veinEnabled},
      {"chipEnabled", &WoodParams::chipEnabled},
  };
  return fields;
}

using ColorField = std::pair<const char*, glm::vec4 WoodParams::*>;
const std::vector<ColorField>& wood_colors() {
  static const std::vector<ColorField> fields = {
      {"darkColor", &WoodParams::darkColor},       {"lightColor", &WoodParams::lightColor},
      {"scratchColor", &WoodParams::scratchColor}, {"veinColor", &WoodParams::veinColor},
      {"chipColor", &WoodParams::chipColor},
  };
  return fields;
}

const std::vector<FloatField<EyePattern>>& eye_floats() {
  static const std::vector<FloatField<EyePattern>> fields = {
      {"fuzz", &EyePattern::fuzz}, {"gap", &EyePattern::gap},           {"thickness", &EyePattern::thickness},
      {"warp", &EyePattern::warp}, {"exponent", &EyePattern::exponent}, {"depth", &EyePattern::depth},
  };
  return fields;
}

const std::vector<FloatField<ShadeParams>>& shade_floats() {
  static const std::vector<FloatField<ShadeParams>> fields = {
      {"roughness", &ShadeParams::roughness},
      {"chip_roughness", &ShadeParams::chip_roughness},
      {"specular", &ShadeParams::specular},
      {"metallic", &ShadeParams::metallic},
      {"bump", &ShadeParams::bump},
      {"ao_strength", &ShadeParams::ao_strength},
      {"groove_darkening", &ShadeParams::groove_darkening},
      {"chip_eye_bias", &ShadeParams::chip_eye_bias},
      {"chip_eye_reach", &ShadeParams::chip_eye_reach},
      {"exposure", &ShadeParams::exposure},
      {"env_intensity", &ShadeParams::env_intensity},
      {"env_rotation", &ShadeParams::env_rotation},
      {"background_blur", &ShadeParams::background_blur},
  };
  return fields;
}

const std::vector<FloatField<CameraParams>>& camera_floats() {
  static const std::vector<FloatField<CameraParams>> fields = {
      {"azimuth", &CameraParams::azimuth},
      {"elevation", &CameraParams::elevation},
      {"distance", &CameraParams::distance},
      {"fov", &CameraParams::fov},
  };
  return fields;
}

const std::vector<FloatField<RenderParams>>& tess_floats() {
  static const std::vector<FloatField<RenderParams>> fields = {
      {"blend", &RenderParams::tess_blend},
      {"phong_alpha", &RenderParams::phong_alpha},
      {"max_level", &RenderParams::max_level},
  };
  return fields;
}

glm::vec4 color(float r, float g, float b) { return {r, g, b, 1.0f}; }

float read_float(const json& value, const std::string& key) {
  if (!value.is_number()) throw ParamsError(key + ": expected a number, got " + value.dump());
  const double v = value.get<double>();
  if (!std::isfinite(v) || std::fabs(v) > 3.4e38)
    throw ParamsError(key + ": expected a finite float, got " + value.dump());
  return float(v);
}

bool read_flag(const json& value, const std::string& key) {
  if (value.is_boolean()) return value.get<bool>();
  return read_float(value, key) > 0.5f;
}

glm::vec4 read_color(const json& value, const std::string& key) {
  if (!value.is_array() || (value.size() != 3 && value.size() != 4))
    throw ParamsError(key + ": expected [r, g, b] (linear, 0..1), got " + value.dump());
  glm::vec4 c(1.0f);
  for (size_t i = 0; i < value.size(); ++i) c[int(i)] = read_float(value[i], key + "[" + std::to_string(i) + "]");
  return c;
}

template <class S>
bool apply_float(S& target, const std::vector<FloatField<S>>& fields, const std::string& name, const json& value,
                 const std::string& key) {
  for (const auto& [field, member] : fields) {
    if (name == field) {
      target.*member = read_float(value, key);
      return true;
    }
  }
  return false;
}

const json& group(const json& root, const char* name) {
  static const json empty = json::object();
  const auto it = root.find(name);
  if (it == root.end()) return empty;
  if (!it->is_object()) throw ParamsError(std::string(name) + ": expected an object, got " + it->dump());
  return *it;
}

std::string known_keys(std::initializer_list<const std::vector<std::string>*> lists) {
  std::string text;
  for (const auto* list : lists)
    for (const auto& k : *list) text += (text.empty() ? "" : ", ") + k;
  return text;
}

template <class S>
std::vector<std::string> names(const std::vector<FloatField<S>>& fields) {
  std::vector<std::string> out;
  for (const auto& f : fields) out.emplace_back(f.first);
  return out;
}

}  // namespace

std::vector<std::string> preset_names() {
  return {"paper", "worn-oak", "dark-walnut", "fresh-paint", "heavily-chipped"};
}

RenderParams preset(const std::string& name) {
  RenderParams p;
  if (name == "paper") return p;
  WoodParams& w = p.wood;
  ShadeParams& s = p.shade;
  if (name == "worn-oak") {
    // Pale, open-grained oak with a dull oiled finish: strong brush marks, many scratches, few veins.
    w.darkColor = color(0.32f, 0.20f, 0.10f);
    w.lightColor = color(0.62f, 0.45f, 0.26f);
    w.scratchColor = color(0.75f, 0.62f, 0.45f);
    w.brushStrength = 2.6f;
    w.scratchStrength = 0.8f;
    w.scratchCap = 0.25f;
    w.veinStrength = 0.45f;
    w.chipCap = 0.38f;
    s.roughness = 0.62f;
    s.specular = 0.4f;
    return p;
  }
  if (name == "dark-walnut") {
    // Deep brown walnut under a glossy varnish: pronounced dark veins, hardly any chips or scratches.
    w.darkColor = color(0.035f, 0.018f, 0.010f);
    w.lightColor = color(0.20f, 0.11f, 0.055f);
    w.veinColor = color(0.010f, 0.005f, 0.003f);
    w.veinStrength = 1.0f;
    w.veinCap = 0.28f;
    w.scratchStrength = 0.25f;
    w.chipCap = 0.55f;
    w.chipColor = color(0.42f, 0.30f, 0.18f);
    s.roughness = 0.22f;
    s.specular = 0.65f;
    s.chip_eye_bias = 0.1f;
    return p;
  }
  if (name == "fresh-paint") {
    // A new coat of teal paint: no chips, no scratches, faint brush strokes, satin sheen.
    w.darkColor = color(0.015f, 0.11f, 0.12f);
    w.lightColor = color(0.05f, 0.32f, 0.33f);
    w.brushStrength = 1.0f;
    w.scratchEnabled = 0.0f;
    w.veinStrength = 0.25f;
    w.chipEnabled = 0.0f;
    s.roughness = 0.3f;
    s.specular = 0.55f;
    s.chip_eye_bias = 0.0f;
    return p;
  }
  if (name == "heavily-chipped") {
    // Old red paint worn through to the wood almost everywhere, most of all around the eyes.
    w.darkColor = color(0.20f, 0.025f, 0.02f);
    w.lightColor = color(0.55f, 0.08f, 0.05f);
    w.chipColor = color(0.58f, 0.42f, 0.26f);
    w.chipCap = 0.08f;
    w.chipFuzz = 0.04f;
    w.scratchStrength = 0.8f;
    w.scratchCap = 0.28f;
    s.roughness = 0.5f;
    s.chip_roughness = 0.85f;
    s.chip_eye_bias = 0.35f;
    s.chip_eye_reach = 1.0f;
    return p;
  }
  std::string list;
  for (const auto& n : preset_names()) list += (list.empty() ? "" : ", ") + n;
  throw ParamsError("unknown preset \"" + name + "\" (expected one of " + list + ")");
}

std::string tess_mode_name(TessMode mode) {
  switch (mode) {
    case TessMode::Flat: return "flat";
    case TessMode::Phong: return "phong";
    case TessMode::Blend: return "blend";
  }
  return "phong";
}

TessMode parse_tess_mode(const std::string& name) {
  if (name == "flat") return TessMode::Flat;
  if (name == "phong") return TessMode::Phong;
  if (name == "blend") return TessMode::Blend;
  throw ParamsError("unknown tessellation mode \"" + name + "\" (expected flat, phong or blend)");
}

json to_json(const RenderParams& p) {
  json wood = json::object();
  for (const auto& [name, member] : wood_colors()) {
    const glm::vec4 c = p.wood.*member;
    wood[name] = {c.r, c.g, c.b};
  }
  for (const auto& [name, member] : wood_flags()) wood[name] = p.wood.*member > 0.5f;
  for (const auto& [name, member] : wood_floats()) wood[name] = p.wood.*member;
  json eyes = json::object(), shade = json::object(), camera = json::object();
  for (const auto& [name, member] : eye_floats()) eyes[name] = p.eyes.*member;
  for (const auto& [name, member] : shade_floats()) shade[name] = p.shade.*member;
  for (const auto& [name, member] : camera_floats()) camera[name] = p.camera.*member;
  json tess = {{"mode", tess_mode_name(p.tess_mode)}};
  for (const auto& [name, member] : tess_floats()) tess[name] = p.*member;
  return {{"wood", wood}, {"eyes", eyes}, {"shade", shade}, {"camera", camera}, {"tessellation", tess}};
}

RenderParams apply_json(RenderParams p, const json& root) {
  if (!root.is_object())
    throw ParamsError("expected a JSON object with groups wood, eyes, shade, camera, tessellation");
  for (const auto& [name, value] : root.items()) {
    if (name != "wood" && name != "eyes" && name != "shade" && name != "camera" && name != "tessellation")
      throw ParamsError("unknown group \"" + name + "\" (expected wood, eyes, shade, camera or tessellation)");
  }
  for (const auto& [name, value] : group(root, "wood").items()) {
    const std::string key = "wood." + name;
    bool known = apply_float(p.wood, wood_floats(), name, value, key);
    for (const auto& [field, member] : wood_flags()) {
      if (name == field) {
        p.wood.*member = read_flag(value, key) ? 1.0f : 0.0f;
        known = true;
      }
    }
    for (const auto& [field, member] : wood_colors()) {
      if (name == field) {
        p.wood.*member = read_color(value, key);
        known = true;
      }
    }
    if (!known) {
      std::vector<std::string> colors, flags;
      for (const auto& c : wood_colors()) colors.emplace_back(c.first);
      for (const auto& f : wood_flags()) flags.emplace_back(f.first);
      const auto floats = names(wood_floats());
      throw ParamsError("unknown key \"" + key + "\" (known: " + known_keys({&colors, &flags, &floats}) + ")");
    }
  }
  const auto simple = [](auto& target, const auto& fields, const json& g, const std::string& prefix) {
    for (const auto& [name, value] : g.items()) {
      if (!apply_float(target, fields, name, value, prefix + name)) {
        const auto list = names(fields);
        throw ParamsError("unknown key \"" + prefix + name + "\" (known: " + known_keys({&list}) + ")");
      }
    }
  };
  simple(p.eyes, eye_floats(), group(root, "eyes"), "eyes.");
  simple(p.shade, shade_floats(), group(root, "shade"), "shade.");
  simple(p.camera, camera_floats(), group(root, "camera"), "camera.");
  for (const auto& [name, value] : group(root, "tessellation").items()) {
    if (name == "mode") {
      if (!value.is_string())
        throw ParamsError("tessellation.mode: expected \"flat\", \"phong\" or \"blend\", got " + value.dump());
      try {
        p.tess_mode = parse_tess_mode(value.get<std::string>());
      } catch (const ParamsError& e) {
        throw ParamsError(std::string("tessellation.mode: ") + e.what());
      }
    } else if (!apply_float(p, tess_floats(), name, value, "tessellation." + name)) {
      auto list = names(tess_floats());
      list.insert(list.begin(), "mode");
      throw ParamsError("unknown key \"tessellation." + name + "\" (known: " + known_keys({&list}) + ")");
    }
  }
  return p;
}

RenderParams load_params(const std::string& path, const RenderParams& base) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw ParamsError(path + ": is a directory, expected a JSON file");
  std::ifstream file(path, std::ios::binary | std::ios::ate);
  if (!file) throw ParamsError(path + ": cannot open the parameter file");
  // The size and the depth are limited before the document is built.
  const std::streamoff size = file.tellg();
  if (size > std::streamoff(limits::kJsonBytes))
    throw ParamsError(path + ": " + std::to_string(size) + " bytes, more than the parameter file limit of " +
                      std::to_string(limits::kJsonBytes));
  file.seekg(0);
  json root;
  try {
    root = json::parse(file, [&path](int depth, json::parse_event_t, json&) {
      if (depth > limits::kJsonDepth)
        throw ParamsError(path + ": nested deeper than " + std::to_string(limits::kJsonDepth) +
                          " levels (the parameter file limit)");
      return true;
    });
  } catch (const json::exception& e) {
    // parse_error for bad syntax, out_of_range for a number past double's range (1e400).
    throw ParamsError(path + ": not valid JSON: " + e.what());
  }
  try {
    return apply_json(base, root);
  } catch (const ParamsError& e) {
    throw ParamsError(path + ": " + e.what());
  }
}

void save_params(const std::string& path, const RenderParams& params) {
  AtomicFile file(path);
  file.stream() << to_json(params).dump(2) << '\n';
  file.commit();
}

}  // namespace criminowl::harness
