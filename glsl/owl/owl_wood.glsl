// The owl's wood: the library's layered wood (criminowl/wood/wood.glsl) with the paint chips biased
// around the eyes (the paper's wish list): near a carved eye the chip layer's cap is lowered, so
// more of the paint has worn off where a hand would have held the owl and a knife cut the wood.
//   proximity(p) = max over the eyes of eyeMask(p, eye, reach)   (1 within (1 + reach) radii of
//                  the disc, fading to 0 at 1.25 (1 + reach) radii; criminowl/geometry/eyemask)
//   chipCap(p)   = chipCap - bias proximity(p)
// One function for every path: the live fragment stage, both bakes (owl/bake_wood.glsl) and their
// C++ twin harness/owl_wood.hpp (the CPU bake, the bake's accuracy and cpu_reference/shade), so
// live and baked wood are the same function of the rest position.
#ifndef OWL_WOOD
#define OWL_WOOD

#include "criminowl/geometry/eyemask.glsl"
#include "criminowl/wood/wood.glsl"
#include "owl/owl_eyes.glsl"

uniform float uChipEyeBias;   // 0: no bias
uniform float uChipEyeReach;  // eye radii beyond the disc (eyeMask's expand)

float owlEyeProximity(vec3 p) {
  float m = 0.0;
  for (int i = 0; i < owlEyeCount(); ++i)
    m = max(m, eyeMask(p, uEyeCentre[i], uEyeAxis[i], uEyeUp[i], uEyeRadius[i], uChipEyeReach));
  return m;
}

WoodParams owlWoodParams(WoodParams w, vec3 p) {
  if (uChipEyeBias != 0.0) w.chipCap = w.chipCap - uChipEyeBias * owlEyeProximity(p);
  return w;
}

vec4 owlWood(vec3 p, WoodParams w) {
  return wood(p, owlWoodParams(w, p));
}

#endif
