#!/usr/bin/env bash
# The main job: set up, build, and run a Method-3 calibration of a simulated MEMS sensor on the
# simulated bench. Prints the summary; results in runs/demo-<time>/results.json.
set -euo pipefail
TOP="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$TOP/tools/setup.sh"
cmake --build "$BUILD" -j2 --target triaxcal_runtime
out="${1:-$TOP/runs/demo-$(date -u +%Y%m%dT%H%M%S)}"
"$BUILD/bin/triaxcal" run "$TOP/procedures/method3-matrix.yaml" --yes --seed 1 --out "$out"
