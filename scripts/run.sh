#!/usr/bin/env bash
# Quick start, the main job: installs the dependencies, builds, and renders the carved wooden owl
# with the built-in defaults (the paper's look, the procedural owl, the built-in studio environment,
# live wood, 1280 x 720) to owl.png. Extra arguments go to `criminowl render` (for example:
# --preset heavily-chipped, --texture baked, --out owl.exr; `build/criminowl render --help`).
# The accuracy table of every library function is `build/criminowl check`.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh build
exec build/criminowl render --out owl.png "$@"
