#!/usr/bin/env python3
"""How long `criminowl check --source --expected` takes on a big CSV, parsing included.

The user's function is examples/user-shader/falloff.glsl; its expected values come from
examples/user-shader/reference.py (numpy, double). The CSV is written once; then `check` and
`eval` run --runs times each on the gl backend, as whole processes (context creation, glslang's
signature read, the GLSL compile, CSV parsing, the GPU run and the comparison all included), and
the medians are printed as a Markdown table. The goal of issue 14: 1e6 rows in at most 3 s.

    python3 bench/user_shader/check_expected_speed.py --cli build/criminowl [--rows N] [--runs R]
    python3 bench/user_shader/check_expected_speed.py --cli build/criminowl --quick   # 1e5 rows, 3 runs
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
EXAMPLE = os.path.join(ROOT, "examples", "user-shader")


def timed(command):
    start = time.perf_counter()
    done = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    seconds = time.perf_counter() - start
    if done.returncode != 0:
        sys.exit(f"check_expected_speed: {' '.join(command)} failed ({done.returncode}): {done.stderr.strip()}")
    return seconds


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cli", required=True, help="the criminowl executable")
    parser.add_argument("--rows", type=int, default=1000000, help="CSV rows (default 1e6)")
    parser.add_argument("--runs", type=int, default=5, help="runs of each command (median reported)")
    parser.add_argument("--quick", action="store_true", help="1e5 rows, 3 runs: a smoke test of the benchmark")
    parser.add_argument("--backend", default="gl", choices=["gl", "gl-frag"])
    args = parser.parse_args()
    if args.quick:
        args.rows, args.runs = 100000, 3
    if args.rows < 1 or args.runs < 1:
        parser.error("--rows and --runs must be at least 1")
    if not os.access(args.cli, os.X_OK):
        parser.error(f"--cli {args.cli} is not an executable")

    with tempfile.TemporaryDirectory(prefix="criminowl-bench-") as tmp:
        expected = os.path.join(tmp, "expected.csv")
        inputs = os.path.join(tmp, "in.csv")
        with open(expected, "w") as out:
            subprocess.run([sys.executable, os.path.join(EXAMPLE, "reference.py"), str(args.rows)], stdout=out,
                           check=True)
        with open(expected) as src, open(inputs, "w") as dst:
            for line in src:
                dst.write(line.rsplit(",", 1)[0] + "\n")
        size_mb = os.path.getsize(expected) / 1e6
        source = ["--source", os.path.join(EXAMPLE, "falloff.glsl"), "--function", "falloff", "-b", args.backend]
        commands = {
            "check --expected": [args.cli, "check", *source, "--expected", expected, "--tolerance", "ulp:8,abs:1e-7"],
            "eval --in --out": [args.cli, "eval", *source, "--in", inputs, "--out", os.path.join(tmp, "out.csv")],
        }
        print(f"{args.rows} rows ({size_mb:.1f} MB CSV), backend {args.backend}, median of {args.runs} runs\n")
        print("| command | median s | min s | max s | rows/s |")
        print("|---|---|---|---|---|")
        for name, command in commands.items():
            times = [timed(command) for _ in range(args.runs)]
            median = statistics.median(times)
            print(f"| `{name}` | {median:.3f} | {min(times):.3f} | {max(times):.3f} | {args.rows / median:.3g} |")


if __name__ == "__main__":
    main()
