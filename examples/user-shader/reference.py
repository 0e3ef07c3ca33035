#!/usr/bin/env python3
"""The reference of examples/user-shader/falloff.glsl, computed in double with numpy, written as
the CSV that `criminowl check --expected` reads: the input columns d and radius, then out.

    python3 examples/user-shader/reference.py > falloff_expected.csv

The inputs are float32 values (what the shader receives), so the reference is the exact formula at
exactly the GPU's inputs and the measured error is the shader's alone."""
import sys

import numpy as np


def falloff(d, radius):
    x = d / np.maximum(radius, np.finfo(np.float32).tiny)
    w = np.clip(1.0 - x**4, 0.0, 1.0)
    return w * w / (d * d + 1.0)


def main():
    rng = np.random.default_rng(1)
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 10000
    radius = rng.uniform(0.5, 10.0, n).astype(np.float32)
    d = (radius * rng.uniform(0.0, 1.25, n)).astype(np.float32)  # a quarter beyond the radius
    out = falloff(d.astype(np.float64), radius.astype(np.float64))
    print("d,radius,out")
    for row in zip(d, radius, out):
        print(f"{row[0]!r},{row[1]!r},{row[2]!r}")


if __name__ == "__main__":
    main()
