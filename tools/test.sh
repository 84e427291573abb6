#!/usr/bin/env bash
# Every test: set up, build everything, run the CTest suite, then run each libFuzzer target
# briefly from its seed corpus (a clang build in build-fuzz).
set -euo pipefail
TOP="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$TOP/tools/setup.sh"
cmake --build "$BUILD" -j2
ctest --test-dir "$BUILD" -j2 --output-on-failure --timeout 900
"$TOP/tools/fuzz.sh" "${TRIAXCAL_FUZZ_SECONDS:-20}"
