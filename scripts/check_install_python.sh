#!/usr/bin/env bash
# The installed Python module (issue 14), as a user gets it: from a folder outside the source tree,
# with PYTHONPATH naming <PREFIX>/<PYTHON_DIR> and nothing else, import criminowl, check that it and
# libcriminowl_harness are the installed ones, evaluate a library function on gl against cpu64, and
# evaluate and check a user's GLSL file that includes criminowl's GLSL library (found in the prefix).
# The interpreter is the first python3 on PATH whose extension suffix is the installed module's
# (or $PYTHON). Exits nonzero on any failure.
# Usage: scripts/check_install_python.sh PREFIX [PYTHON_DIR]   (default lib/python3/dist-packages,
#        CRIMINOWL_PYTHON_INSTALL_DIR's default)
set -euo pipefail
[ $# -ge 1 ] || { echo "usage: $0 PREFIX [PYTHON_DIR]" >&2; exit 2; }
prefix=$(cd "$1" && pwd)
pydir="$prefix/${2:-lib/python3/dist-packages}"
fail() { echo "python install check: FAILED: $*" >&2; exit 1; }
step() { echo "== python install check: $*"; }

module=$(ls "$pydir"/criminowl.*.so 2> /dev/null | head -n 1) || true
[ -n "$module" ] || fail "no criminowl.*.so in $pydir"
suffix=${module#"$pydir/criminowl"}
python=${PYTHON:-}
if [ -z "$python" ]; then
  for candidate in $(type -ap python3); do
    if [ "$("$candidate" -c 'import numpy, sysconfig; print(sysconfig.get_config_var("EXT_SUFFIX"))' 2> /dev/null)" = "$suffix" ]; then
      python=$candidate
      break
    fi
  done
fi
[ -n "$python" ] || fail "no python3 on PATH with NumPy and the extension suffix $suffix (set PYTHON)"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/ring.glsl" <<'GLSL'
#include "criminowl/math/safelength.glsl"
float ring(vec2 p, float r) { return abs(safelength(p) - r); }
GLSL
cat > "$work/check.py" <<'PY'
import os
import sys

import numpy as np

import criminowl

prefix = os.path.realpath(sys.argv[1])
assert os.path.realpath(criminowl.__file__).startswith(prefix + os.sep), criminowl.__file__
print("renderer:", criminowl.renderer())
with open("/proc/self/maps") as maps:
    harness = {line.split()[-1] for line in maps if "libcriminowl_harness" in line}
assert harness and all(os.path.realpath(p).startswith(prefix + os.sep) for p in harness), harness

rng = np.random.default_rng(1)
p = rng.uniform(-4.0, 4.0, (100000, 2))
gl = criminowl.eval("safelength", {"p": p}, backend="gl")
reference = criminowl.eval("safelength", {"p": p}, backend="cpu64")
ulp = np.abs(gl - reference) / np.spacing(np.abs(reference).astype(np.float32))
assert gl.dtype == np.float32 and reference.dtype == np.float64 and ulp.max() <= 4, ulp.max()

r = rng.uniform(0.0, 3.0, 100000).astype(np.float32)
p32 = p.astype(np.float32).astype(np.float64)
expected = np.abs(np.hypot(p32[:, 0], p32[:, 1]) - r)
out = criminowl.eval("ring", {"p": p, "r": r}, source="ring.glsl")
assert np.abs(out - expected).max() < 5e-6
rows = criminowl.check("ring", {"p": p, "r": r}, expected, tolerance="ulp:4,abs:2e-6", source="ring.glsl")
assert [row["backend"] for row in rows] == ["gl", "gl-frag"] and all(row["pass"] for row in rows), rows
print("safelength on gl: max", ulp.max(), "ulp; ring.glsl on gl and gl-frag: pass")
PY

step "$module with $python, from $work"
(cd "$work" && env -u LD_LIBRARY_PATH -u CRIMINOWL_GLSL_PATH PYTHONPATH="$pydir" PYTHONDONTWRITEBYTECODE=1 \
  "$python" check.py "$prefix") || fail "the installed module did not run (above)"
echo "== python install check: passed"
