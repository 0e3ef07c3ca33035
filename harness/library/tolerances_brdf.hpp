// criminowl harness: the named tolerances of the BRDF terms (glsl/criminowl/brdf/), each with its
// reason, and the bounds the brdf tests hold. The derivations are in the doc blocks of the
// functions; u = 2^-24 is float's unit roundoff, and an ULP of a value x is at least u |x|, so a
// relative error of n u is at most n ULP. GLSL 4.50 section 4.7.1: + - * correctly rounded, / 2.5
// ULP, inversesqrt 2 ULP, sqrt inherited from 1 / inversesqrt (2 + 2.5 ULP).
#pragma once

#include "criminowl/brdf/D_GGX_Perceptual.hpp"
#include "criminowl/brdf/V_SmithGGXCorrelated_Perceptual.hpp"
#include "criminowl/math/constants.hpp"

namespace criminowl::harness::tol {

// The grid every BRDF term is probed on (registered as extremes, and run by tests/brdf/): the
// cosines at the horizon, just above it, halfway, one float below 1, 1 and rounded above 1; the
// roughnesses of a mirror, a float-level polish, Filament's smallest, a middle and the roughest.
inline constexpr double kBrdfGridCosines[] = {0, 1e-7, 0.5, 1 - 1e-7, 1, 1 + 1e-6};
inline constexpr double kBrdfGridRoughnesses[] = {0, 1e-4, 0.045, 0.5, 1};

// D_GGX_Perceptual's peak, 1 / (pi alpha^2) at its smallest alpha: 77625.
constexpr double kDGGXPerceptualPeak =
    1 / (criminowl::kPi * double(criminowl::kGGXMinAlpha) * double(criminowl::kGGXMinAlpha));
// V_SmithGGXCorrelated_Perceptual's largest value, 0.5 over its smallest denominator: 2^19.
constexpr double kVisibilityBound = 0.5 / double(criminowl::kVisibilityMinDenominator);
// cookTorrance's largest value: 16 D's peak (G / (4 NoV NoL) <= 1 / (4 k^2), k >= 1/8) plus the
// diffuse 1 / pi.
constexpr double kCookTorranceBound = 16 * kDGGXPerceptualPeak + 1 / criminowl::kPi;
// A documented upper bound computed in double, widened by the float result's rounding.
constexpr double kBoundRoom = 1 + 1e-5;

// D_GGX_Perceptual: d = (1 - NoH)(1 + NoH) + NoH^2 alpha^2 has no cancellation (3u); pi d d 7.5u; the
// quotient with GLSL's division 14u.
constexpr double kDGGXPerceptualUlp = 16;
// specularAARoughness: alpha'^2 in [0, 1] with a few u of relative error, its fourth root a
// quarter of that plus its two square roots' (GLSL's sqrt: a few u each): about 1e-7 absolute on a
// result <= 1 (see the GLSL doc block); 1e-6 leaves room for a looser sqrt.
constexpr double kSpecularAARoughnessAbs = 1e-6;
// G_SchlickGGX: 1 - k, the product and the non-negative sum 1.5u, GLSL's division 5u.
constexpr double kGSchlickGGXUlp = 8;
// k_SchlickGGXDirect: (r + 1) and its square, 1.5u; the scaling by 0.125 is exact.
constexpr double kKSchlickGGXDirectUlp = 2;
// k_SchlickGGXIBL: one product, 0.5u; the scaling by 0.5 is exact.
constexpr double kKSchlickGGXIBLUlp = 1;
// G_Smith: two G_SchlickGGX (6.5u each) and their product.
constexpr double kGSmithUlp = 16;
// V_SmithGGXCorrelated_Perceptual: the radicands 3.5u, GLSL's sqrt (1 / inversesqrt) 9u, the products, the
// non-negative sum and GLSL's division: 16.75u.
constexpr double kVSmithGGXCorrelatedPerceptualUlp = 20;
// F_Schlick: the fifth power of an exact 1 - VoH (VoH >= 0.5) 4u, the blend with F0 1.5u more.
constexpr double kFSchlickUlp = 8;
// F_Dielectric away from the critical angle: about 14u through its two GLSL divisions.
constexpr double kFDielectricUlp = 16;
// F_Dielectric near the critical angle of eta < 1 (the check keeps g^2 >= kFDielectricMinG2):
// g^2 = e + c^2 carries the absolute rounding of its two nearly opposite terms, about 2u c^2 (4u
// with GLSL's), which moves g by 4u c^2 / (2 g) and F by |dF/dg| <= 4 / c + 2c / (1 - c^2) times
// that; for eta >= 0.5 and g >= 2^-5 that is below 3e-5: 1e-4 leaves room for the divisions.
constexpr double kFDielectricAbs = 1e-4;
// The band of F_Dielectric's checked samples: g^2 >= 2^-10 (g >= 0.031) for eta < 1.
constexpr double kFDielectricMinG2 = 0x1p-10;
// cookTorrance is checked where its error has a bound: roughness >= kCookTorranceMinRoughness and
// NoV, NoL >= kCookTorranceMinCos (the check's samples are moved there). At the view's horizon the
// BRDF jumps to 0 (G / (4 NoV NoL) keeps a finite limit as NoV -> 0), so float and double may
// disagree by the whole value there; near the light's horizon the result is proportional to NoL,
// a dot product whose absolute rounding is a large fraction of it.
constexpr double kCookTorranceMinRoughness = 0.25;
constexpr double kCookTorranceMinCos = 1.0 / 64;

namespace brdf_detail {
constexpr double kU = 1.0 / 16777216.0;  // 2^-24
// A dot product of two float unit vectors from safenormalize (components within 3u of the
// double ones: 2.83 ULP measured over 1e5 samples on cpu32, gl and gl-frag) is off by 2 * 3u plus
// its own 1.5u; h = safenormalize(v + l) adds the sum's rounding and its own 3u, so NoH is off
// by about 12u, NoV and NoL by 8u.
constexpr double kCosError = 8 * kU;
constexpr double kNoHError = 12 * kU;
constexpr double kMinAlpha2 =
    kCookTorranceMinRoughness * kCookTorranceMinRoughness * kCookTorranceMinRoughness * kCookTorranceMinRoughness;
}  // namespace brdf_detail

// cookTorrance, relative per channel: D's sensitivity to NoH, 4 (1 - alpha^2) / alpha^2 <= 1020
// at roughness 0.25, times NoH's 12u (7.3e-4); NoL's and NoV's 8u relative to cosines >= 1/64,
// through the factor NoL and G / (4 NoV NoL) (relative slope <= 1 each): 2 * 512u (6.1e-5); and
// the terms' own roundings (D 14u, G 13.5u, F 5.5u, the sums and products about 10u: 2.6e-6).
constexpr double kCookTorranceRel =
    4 * (1 - brdf_detail::kMinAlpha2) / brdf_detail::kMinAlpha2 * brdf_detail::kNoHError +
    2 * brdf_detail::kCosError / kCookTorranceMinCos + 43 * brdf_detail::kU;
// cookTorrance's checked albedo is at least this (one step of an 8-bit albedo): a channel with
// F0 = 0 (metallic 1, albedo 0) reflects F = (1 - VoH)^5, exactly 0 at VoH = 1 in double but
// (12u)^5 from VoH's rounding in float, where a relative error means nothing (tests/brdf/ probe it).
constexpr double kCookTorranceMinAlbedo = 1.0 / 256;

}  // namespace criminowl::harness::tol
