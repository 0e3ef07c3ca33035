// WoodParams (C++ twin): the wood's parameters (std430, shared with the GLSL) and their helpers.
// GLSL and doc block: glsl/criminowl/wood/WoodParams.glsl
// use: struct WoodParams; WoodParams woodDefaults();
//      glm::vec<3, T> woodScale(glm::vec<3, T> p, T frequency, T yScale);
//      glm::vec<3, T> woodColor<T>(glm::vec4 c);
//      glm::vec<3, T> woodBlend(glm::vec<3, T> a, glm::vec<3, T> b, T t)
//
// C++ layout: the struct is alignas(16), so a C++ array of them has std430's array stride too,
// and the static_asserts below pin every offset. The parameters stay float (they are what the GPU
// reads); the double mirror converts them, so both precisions take the same branches for the same
// parameters. woodDefaults() is constexpr here, so harness/library/tolerances_wood.hpp derives the
// tolerances from the defaults themselves.
#pragma once

#include "criminowl/scalar.hpp"

#include <cstddef>
#include <type_traits>

#include "criminowl/math/constants.hpp"

namespace criminowl {

struct alignas(16) WoodParams {
  // Colours (linear RGB in .rgb, .a unused).
  glm::vec4 darkColor;     // the base's dark brown (lightness 0)
  glm::vec4 lightColor;    // the base's light brown (lightness 1)
  glm::vec4 scratchColor;  // inside the small scratches: fresh, lighter wood
  glm::vec4 veinColor;     // inside the veins: dark
  glm::vec4 chipColor;     // where the paint has chipped off: the raw wood beneath
  // Base colour: fbm mixing dark to light.
  float baseEnabled;
  float baseFrequency;
  float baseOctaves;
  float baseContrast;  // lightness = smoothstep(-1, 1, contrast * fbm)
  float baseHeight;
  // Brush marks: turbulence on a y-stretched, noise-perturbed position, times the lightness.
  float brushEnabled;
  float brushStrength;  // a gain on the turbulence (the product is clamped to [0, 1])
  float brushFrequency;
  float brushStretch;  // y scale of the position: below 1 stretches the marks along y
  float brushWarp;     // how far gradient noise pushes the position along x
  float brushOctaves;
  float brushHeight;
  // Scratches: small, frequent, rough: high-frequency fbm sliced at a cap.
  float scratchEnabled;
  float scratchStrength;
  float scratchFrequency;
  float scratchOctaves;
  float scratchCap;
  float scratchFuzz;
  float scratchHeight;
  // Veins: larger, rarer, vein-like scratches: thin strands on a y-scaled position.
  float veinEnabled;
  float veinStrength;
  float veinFrequency;
  float veinYScale;
  float veinOctaves;
  float veinCap;
  float veinFuzz;
  float veinHeight;
  // Paint chips: fbm capped with smoothstep.
  float chipEnabled;
  float chipStrength;
  float chipFrequency;
  float chipOctaves;
  float chipCap;
  float chipFuzz;
  float chipHeight;
  // Pads the size to a multiple of 16 bytes (the std430 struct alignment); unused.
  float reserved0;
  float reserved1;
};

// The std430 layout of the GLSL struct, member group by member group: a change on either side
// that moves an offset stops the build here (and tests/wood/WoodParams_test.cpp reads every
// member back through a real SSBO).
static_assert(std::is_standard_layout_v<WoodParams> && std::is_trivially_copyable_v<WoodParams>,
              "WoodParams is copied byte for byte into an SSBO");
static_assert(sizeof(glm::vec4) == 16 && sizeof(float) == 4, "std430 vec4 and float sizes");
static_assert(sizeof(WoodParams) == 224 && alignof(WoodParams) == 16, "std430: 5 vec4 + 36 floats, 16-aligned");
// Colours: vec4s at multiples of 16.
static_assert(offsetof(WoodParams, darkColor) == 0 && offsetof(WoodParams, lightColor) == 16 &&
                  offsetof(WoodParams, scratchColor) == 32 && offsetof(WoodParams, veinColor) == 48 &&
                  offsetof(WoodParams, chipColor) == 64,
              "colour offsets");
// Base colour.
static_assert(offsetof(WoodParams, baseEnabled) == 80 && offsetof(WoodParams, baseFrequency) == 84 &&
                  offsetof(WoodParams, baseOctaves) == 88 && offsetof(WoodParams, baseContrast) == 92 &&
                  offsetof(WoodParams, baseHeight) == 96,
              "base offsets");
// Brush marks.
static_assert(offsetof(WoodParams, brushEnabled) == 100 && offsetof(WoodParams, brushStrength) == 104 &&
                  offsetof(WoodParams, brushFrequency) == 108 && offsetof(WoodParams, brushStretch) == 112 &&
                  offsetof(WoodParams, brushWarp) == 116 && offsetof(WoodParams, brushOctaves) == 120 &&
                  offsetof(WoodParams, brushHeight) == 124,
              "brush offsets");
// Scratches.
static_assert(offsetof(WoodParams, scratchEnabled) == 128 && offsetof(WoodParams, scratchStrength) == 132 &&
                  offsetof(WoodParams, scratchFrequency) == 136 && offsetof(WoodParams, scratchOctaves) == 140 &&
                  offsetof(WoodParams, scratchCap) == 144 && offsetof(WoodParams, scratchFuzz) == 148 &&
                  offsetof(WoodParams, scratchHeight) == 152,
              "scratch offsets");
// Veins.
static_assert(offsetof(WoodParams, veinEnabled) == 156 && offsetof(WoodParams, veinStrength) == 160 &&
                  offsetof(WoodParams, veinFrequency) == 164 && offsetof(WoodParams, veinYScale) == 168 &&
                  offsetof(WoodParams, veinOctaves) == 172 && offsetof(WoodParams, veinCap) == 176 &&
                  offsetof(WoodParams, veinFuzz) == 180 && offsetof(WoodParams, veinHeight) == 184,
              "vein offsets");
// Paint chips and the padding.
static_assert(offsetof(WoodParams, chipEnabled) == 188 && offsetof(WoodParams, chipStrength) == 192 &&
                  offsetof(WoodParams, chipFrequency) == 196 && offsetof(WoodParams, chipOctaves) == 200 &&
                  offsetof(WoodParams, chipCap) == 204 && offsetof(WoodParams, chipFuzz) == 208 &&
                  offsetof(WoodParams, chipHeight) == 212 && offsetof(WoodParams, reserved0) == 216 &&
                  offsetof(WoodParams, reserved1) == 220,
              "chip offsets");

// The paper's look. Heights: the five weights' magnitudes sum to exactly 1 (dyadic values), so
// the default height needs no normalisation; brush marks raise, scratches, veins and chips cut.
constexpr WoodParams woodDefaults() {
  WoodParams w{};
  w.darkColor = glm::vec4(0.12f, 0.06f, 0.03f, 1.0f);
  w.lightColor = glm::vec4(0.45f, 0.28f, 0.14f, 1.0f);
  w.scratchColor = glm::vec4(0.60f, 0.45f, 0.30f, 1.0f);
  w.veinColor = glm::vec4(0.06f, 0.03f, 0.015f, 1.0f);
  w.chipColor = glm::vec4(0.70f, 0.55f, 0.38f, 1.0f);
  w.baseEnabled = 1.0f;
  w.baseFrequency = 1.5f;
  w.baseOctaves = 4.0f;
  w.baseContrast = 2.5f;
  w.baseHeight = 0.125f;
  w.brushEnabled = 1.0f;
  w.brushStrength = 2.0f;
  w.brushFrequency = 4.0f;
  w.brushStretch = 0.125f;
  w.brushWarp = 0.5f;
  w.brushOctaves = 5.0f;
  w.brushHeight = 0.25f;
  w.scratchEnabled = 1.0f;
  w.scratchStrength = 0.5f;
  w.scratchFrequency = 24.0f;
  w.scratchOctaves = 4.0f;
  w.scratchCap = 0.35f;
  w.scratchFuzz = 0.1f;
  w.scratchHeight = -0.125f;
  w.veinEnabled = 1.0f;
  w.veinStrength = 0.8f;
  w.veinFrequency = 4.0f;
  w.veinYScale = 0.08f;
  w.veinOctaves = 5.0f;
  w.veinCap = 0.33f;
  w.veinFuzz = 0.05f;
  w.veinHeight = -0.25f;
  w.chipEnabled = 1.0f;
  w.chipStrength = 1.0f;
  w.chipFrequency = 2.5f;
  w.chipOctaves = 6.0f;
  w.chipCap = 0.3f;
  w.chipFuzz = 0.05f;
  w.chipHeight = -0.25f;
  w.reserved0 = 0.0f;
  w.reserved1 = 0.0f;
  return w;
}

template <class T>
glm::vec<3, T> woodScale(glm::vec<3, T> p, T frequency, T yScale) {
  glm::vec<3, T> q = glm::clamp(p * frequency, -fltMax<T>(), fltMax<T>());
  q.y = glm::clamp(q.y * yScale, -fltMax<T>(), fltMax<T>());
  return q;
}

template <class T>
glm::vec<3, T> woodColor(glm::vec4 c) {
  return glm::clamp(glm::vec<3, T>(c), T(0), T(1));
}

template <class T>
glm::vec<3, T> woodBlend(glm::vec<3, T> a, glm::vec<3, T> b, T t) {
  T s = glm::clamp(t, T(0), T(1));
  return a * (T(1) - s) + b * s;
}

}  // namespace criminowl
