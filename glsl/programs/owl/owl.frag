#version 450 core
// The owl's fragment stage: the paper's whole look from library functions. Inputs are the geometry
// stage's (owl.geom lists them); the shading formula is criminowl/owl/owl_shade.glsl (C++ twin
// criminowl/owl/owl_shade.hpp, checked pixel by pixel against cpu_reference/shade.hpp).
//
//   footprint  with uAa (analytic antialiasing): the pixel's footprint on the rest pose,
//              max(|dFdx p|, |dFdy p|) of the rest position, times uFootprintScale (1 / the
//              supersampling's N, whose samples are N times closer); 0 without
//   wood       live: woodd (the layered wood, chips biased around the eyes) at the rest position,
//              with its analytic gradient, its octaves faded to the footprint, or owlWoodTaps'
//              central differences (step uLiveStep); baked: the 3D textures of
//              criminowl/owl/bake_wood.glsl through criminowl/owl/bake_sample.glsl (dense or sparse)
//   eyes       the carving's grooves darkened (owlGroove of eyeDisplacement at the rest position;
//              filteredEyeDisplacement, its rings box-filtered, under a footprint)
//   normal     the gradient as a bump on the rest normal, carried to the morphed normal
//   roughness  with uAa, widened by the normals the pixel averages (specularAARoughness: the
//              shading normal's screen derivatives and the bump slopes the footprint removed)
//   AO         the per-vertex ambient occlusion, interpolated with the patch's barycentrics
//   light      Cook-Torrance GGX by the split sum: irradiance cube, prefiltered cube, BRDF LUT
//   output     linear radiance (exposed), or with uDisplay the ACES tone map and sRGB encoding
// Locations 1-4 are the G-buffer (harness/owl/render.hpp GBuffer); a render attaches only location 0.
#include "criminowl/color/linearToSrgb.glsl"
#include "criminowl/color/tonemapACES.glsl"
#include "criminowl/brdf/specularAARoughness.glsl"
#include "criminowl/geometry/eyeDisplacement.glsl"
#include "criminowl/geometry/filteredEyeDisplacement.glsl"
#include "criminowl/owl/bake_sample.glsl"
#include "criminowl/owl/owl_shade.glsl"
#include "criminowl/owl/owl_wood.glsl"
#include "criminowl/wood/woodd.glsl"

in vec3 owlRestPosition;
in vec3 owlRestNormal;
in vec3 owlPosition;
in vec3 owlNormal;
in vec3 owlTessCoord;
flat in vec3 owlFaceNormal;
flat in int owlPatch;
flat in ivec3 owlVertexIds;

layout(location = 0) out vec4 fColor;
layout(location = 1) out vec4 fRestPosition;  // .w: ambient occlusion
layout(location = 2) out vec4 fRestNormal;    // .w: 1 + the triangle's third vertex index (> 0: covered)
layout(location = 3) out vec4 fNormal;        // .w: its first vertex index (exact below 2^24)
layout(location = 4) out vec4 fView;          // .w: its second

layout(std430, binding = 3) readonly buffer OwlWoodBlock { WoodParams uWood; };
layout(std430, binding = 4) readonly buffer OwlAoBlock { float owlVertexAo[]; };  // per vertex

uniform vec3 uEye;              // the camera, object space
uniform int uTextureSource;     // 0: live, 1: baked
uniform float uLiveStep;        // the live gradient's central-difference step, object units
uniform int uLiveTaps;          // 7 (1 skips the gradient); a uniform trip count: see owlWoodTaps
uniform int uLiveGradient;      // 1: analytic (woodd), 0: central differences (owlWoodTaps)
uniform int uAa;                // 1: analytic antialiasing (the footprint filters), 0: point samples
uniform float uFootprintScale;  // 1 / N for N x N supersampling

// The wood's path, fixed when the renderer compiles this stage with one of these defined
// (TessPipeline::select_fragment_define): llvmpipe inlines every branch, and a stage holding all
// three runs the baked one up to 1.8 times slower. Without a define, the uniforms choose.
#if defined(OWL_LIVE_ANALYTIC)
const int kOwlWoodPath = 1;
#elif defined(OWL_LIVE_TAPS)
const int kOwlWoodPath = 2;
#elif defined(OWL_BAKED)
const int kOwlWoodPath = 3;
#else
const int kOwlWoodPath = 0;
#endif
uniform BakedVolume uBake;
uniform sampler3D uBakeAlbedo;
uniform sampler3D uBakeGradient;
uniform usampler3D uBakeIndirection;

uniform float uEyeFuzz;         // the eye pattern (shared with owl.tese)
uniform float uEyeGap;
uniform float uEyeThickness;
uniform float uEyeWarp;
uniform float uEyeExponent;
uniform float uEyeDepth;

uniform samplerCube uIrradiance;
uniform samplerCube uPrefiltered;
uniform sampler2D uBrdfLut;
uniform float uPrefilterMips;

uniform float uRoughness;
uniform float uChipRoughness;
uniform float uSpecular;
uniform float uMetallic;
uniform float uBump;
uniform float uAoStrength;
uniform float uGrooveDarkening;
uniform float uExposure;
uniform float uEnvIntensity;
uniform float uEnvRotation;     // radians
uniform int uDisplay;           // 1: tone-mapped sRGB for a window

void main() {
  vec3 restPosition = owlRestPosition;
  vec3 restNormal = safenormalize(owlRestNormal);
  vec3 normal = safenormalize(owlNormal);
  vec3 view = safenormalize(uEye - owlPosition);

  float footprint = 0.0;
  if (uAa == 1) footprint = uFootprintScale * max(length(dFdx(restPosition)), length(dFdy(restPosition)));

  vec4 albedoHeight;
  vec3 gradient;
  float removedVariance = 0.0;  // E|grad h|^2 the footprint filtered out of the wood
  int path = kOwlWoodPath != 0 ? kOwlWoodPath : (uTextureSource != 0 ? 3 : (uLiveGradient == 1 ? 1 : 2));
  if (path == 1) {
    // The chip cap's bias near the eyes (owlWoodParams) is taken as constant over the pixel: it
    // varies over an eye's radius, far slower than the chips it moves.
    WoodParams w = owlWoodParams(uWood, restPosition);
    vec3 albedo;
    vec4 heightGradient = woodd(restPosition, w, footprint, albedo, removedVariance);
    albedoHeight = vec4(albedo, heightGradient.x);
    gradient = heightGradient.yzw;
  } else if (path == 2) {
    owlWoodTaps(restPosition, vec3(uLiveStep), uLiveTaps, uWood, albedoHeight, gradient);
  } else {
    albedoHeight = bakeDecodeAlbedoHeight(bakeSample(uBakeAlbedo, uBakeIndirection, uBake, restPosition));
    gradient = bakeDecodeGradient(bakeSample(uBakeGradient, uBakeIndirection, uBake, restPosition));
  }

  float displacement = 0.0;
  for (int i = 0; i < owlEyeCount(); ++i)
    displacement += footprint > 0.0
                        ? filteredEyeDisplacement(restPosition, uEyeCentre[i], uEyeAxis[i], uEyeUp[i], uEyeRadius[i],
                                                  uEyeFuzz, uEyeGap, uEyeThickness, uEyeWarp, uEyeExponent, uEyeDepth,
                                                  footprint)
                        : eyeDisplacement(restPosition, uEyeCentre[i], uEyeAxis[i], uEyeUp[i], uEyeRadius[i], uEyeFuzz,
                                          uEyeGap, uEyeThickness, uEyeWarp, uEyeExponent, uEyeDepth);
  vec3 albedo = albedoHeight.rgb * (1.0 - clamp(uGrooveDarkening, 0.0, 1.0) * owlGroove(displacement, uEyeDepth));

  float ao = dot(owlTessCoord, vec3(owlVertexAo[owlVertexIds.x], owlVertexAo[owlVertexIds.y], owlVertexAo[owlVertexIds.z]));
  vec3 n = owlBumpedNormal(restNormal, normal, gradient, uBump);
  float roughness = owlRoughness(uRoughness, uChipRoughness, albedoHeight.w);
  // The bump's slope is uBump times the height's tangential gradient: per tangent axis a third of
  // E|removed grad h|^2 (an isotropic 3D gradient).
  // The normal's derivatives across this sample's share of the pixel (1 / N of it for N x N).
  if (uAa == 1)
    roughness = specularAARoughness(roughness, uFootprintScale * dFdx(n), uFootprintScale * dFdy(n),
                                    uBump * uBump * removedVariance / 3.0);
  float NoV = clamp(dot(n, view), 0.0, 1.0);
  vec3 r = reflect(-view, n);
  vec3 irradiance = textureLod(uIrradiance, owlEnvDirection(n, uEnvRotation), 0.0).rgb;
  vec3 prefiltered = textureLod(uPrefiltered, owlEnvDirection(r, uEnvRotation), owlSpecularLod(roughness, uPrefilterMips)).rgb;
  vec2 brdf = textureLod(uBrdfLut, vec2(NoV, roughness), 0.0).rg;
  vec3 radiance = uEnvIntensity * owlShade(albedo, uMetallic, uSpecular, irradiance, prefiltered, brdf,
                                           owlAmbientOcclusion(ao, uAoStrength));
  vec3 exposed = exposeEV(radiance, uExposure);
  fColor = vec4(uDisplay == 1 ? linearToSrgb(tonemapACES(exposed)) : exposed, 1.0);
  fRestPosition = vec4(restPosition, ao);
  fRestNormal = vec4(restNormal, 1.0 + float(owlVertexIds.z));
  fNormal = vec4(normal, float(owlVertexIds.x));
  fView = vec4(view, float(owlVertexIds.y));
}
