#!/usr/bin/env python3
"""How long criminowl.eval takes from Python (docs/python.md): N samples (10^6 by default) per call,
numpy in and numpy out, on the GL backends. For each function and backend, in a fresh process: the
first call (the GL context, the shader's compile and the run) and the median of the warm calls after
it (the run alone: numpy to the engine's columns, rounding, upload, dispatch, read-back, numpy out).

    PYTHONPATH=build/python python3 bench/python/eval_speed.py [--quick] [--samples N] [--repeat R]
                                                              [--backends gl,gl-frag]

--quick (CI) runs every case on 10^4 samples, twice: it shows that the bench runs, not how fast.
"""
import argparse
import json
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

FALLOFF = Path(__file__).resolve().parents[2] / "examples" / "user-shader" / "falloff.glsl"


def inputs_of(case, n, rng):
    """The case's function, its keyword arguments to eval and its inputs."""
    if case == "safelength":  # vec2 -> float: little work per sample, the transfer dominates
        return {"p": rng.uniform(-4.0, 4.0, (n, 2))}, {}
    if case == "gradientnoise":  # vec3 -> float: a few hundred operations per sample
        return {"p": rng.uniform(-100.0, 100.0, (n, 3))}, {}
    if case == "woodDefault":  # vec3 -> vec4: the whole wood material, a few thousand operations
        return {"p": rng.uniform(-1.0, 1.0, (n, 3))}, {}
    if case == "falloff":  # a user's GLSL file (source=): read, parsed and compiled by criminowl
        return {"d": rng.uniform(0.0, 12.0, n), "radius": rng.uniform(0.5, 10.0, n)}, {"source": FALLOFF}
    raise ValueError(f"unknown case {case}")


def child(case, backend, n, repeat):
    """One case in this process: prints its timings as JSON."""
    import criminowl

    inputs, options = inputs_of(case, n, np.random.default_rng(1))
    start = time.perf_counter()
    out = criminowl.eval(case, inputs, backend=backend, **options)
    first = time.perf_counter() - start
    assert len(out) == n
    warm = []
    for _ in range(repeat):
        start = time.perf_counter()
        criminowl.eval(case, inputs, backend=backend, **options)
        warm.append(time.perf_counter() - start)
    print(json.dumps({"first": first, "warm": warm, "renderer": criminowl.renderer()}))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true", help="10^4 samples, 2 warm calls (CI)")
    parser.add_argument("--samples", type=int, default=None, help="samples per call (default 10^6)")
    parser.add_argument("--repeat", type=int, default=None, help="warm calls whose median is shown (default 5)")
    parser.add_argument("--backends", default="gl", help="comma-separated (default gl)")
    parser.add_argument("--cases", default="safelength,gradientnoise,woodDefault,falloff")
    parser.add_argument("--child", nargs=4, metavar=("CASE", "BACKEND", "N", "REPEAT"), help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        case, backend, n, repeat = args.child
        return child(case, backend, int(n), int(repeat))

    n = args.samples or (10_000 if args.quick else 1_000_000)
    repeat = args.repeat or (2 if args.quick else 5)
    print(f"criminowl.eval, {n} samples per call; first call in a fresh process, then the median of {repeat}")
    header = f"{'function':<16}{'backend':<9}{'first (s)':>10}{'warm median (s)':>17}{'warm Msamples/s':>17}"
    rows = []
    for case in args.cases.split(","):
        for backend in args.backends.split(","):
            result = subprocess.run([sys.executable, __file__, "--child", case, backend, str(n), str(repeat)],
                                    capture_output=True, text=True)
            if result.returncode != 0:
                sys.exit(f"eval_speed: {case} on {backend} failed:\n{result.stderr}")
            timing = json.loads(result.stdout)
            if not rows:
                print(f"renderer: {timing['renderer']}\n{header}")
            median = statistics.median(timing["warm"])
            rows.append(case)
            print(f"{case:<16}{backend:<9}{timing['first']:>10.3f}{median:>17.3f}{n / median / 1e6:>17.2f}",
                  flush=True)


if __name__ == "__main__":
    main()
