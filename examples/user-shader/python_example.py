"""falloff.glsl checked from Python against its numpy reference (reference.py), on gl and gl-frag.
From the repository root, after building: PYTHONPATH=build/python python3 examples/user-shader/python_example.py"""
from pathlib import Path

import numpy as np

import criminowl
from reference import falloff  # this folder is on sys.path: the script's own

rng = np.random.default_rng(1)
d = rng.uniform(0.0, 12.0, 100000).astype(np.float32)  # float32: exactly what the shader receives
radius = rng.uniform(0.5, 10.0, 100000).astype(np.float32)
expected = falloff(d.astype(np.float64), radius.astype(np.float64))
# Absolute: the window 1 - x^4 cancels where d nears the radius, and the result is at most 1.
rows = criminowl.check("falloff", {"d": d, "radius": radius}, expected, tolerance="abs:2e-7",
                       source=Path(__file__).with_name("falloff.glsl"))
for row in rows:
    print(f"{row['backend']:8} max abs {row['max_abs']:.3g} (tolerance {row['tolerance']}): "
          f"{'pass' if row['pass'] else 'FAIL at ' + row['worst_input']}")
assert all(row["pass"] for row in rows)
