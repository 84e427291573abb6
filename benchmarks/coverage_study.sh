#!/usr/bin/env bash
# The full coverage study of issue #3: 500 seeded calibrations per method on the simulated bench;
# passes when 93-98 % of the main sensitivities have the simulated truth within value ± U.
# (CI runs the same program at 100 calibrations per method with a binomial tolerance.)
# Usage: benchmarks/coverage_study.sh [BUILD_DIR] [RUNS]
set -euo pipefail
TOP="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${1:-$TOP/build}"
RUNS="${2:-500}"
cmake --build "$BUILD" -j2 --target coverage_study triaxcal_runtime
TRIAXCAL_SOURCE_DIR="$TOP" "$BUILD/bin/coverage_study" --runs "$RUNS" --strict
