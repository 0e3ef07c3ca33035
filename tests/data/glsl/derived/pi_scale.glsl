/*
name: piScale
description: x times pi, with pi truncated to 3.1416 (2.3e-6 relative, about 40 float ULP, off):
  the test data of tests/harness/derived_test.cpp. Its mirror multiplies by criminowl's exact kPi,
  so a loose hand tolerance (rel 1e-4) passes it, and the derived envelope, which allows the
  product half an ULP either way, does not.
use: float piScale(float x)
*/
#ifndef FNC_PISCALE
#define FNC_PISCALE

float piScale(float x) { return x * 3.1416; }

#endif
