#!/usr/bin/env bash
# The whole CTest suite under AddressSanitizer + UndefinedBehaviorSanitizer, in its own build
# directory (build-asan/, or $TRIAXCAL_ASAN_BUILD_DIR). Not part of tools/test.sh (it takes
# about an hour on two cores); run it once per change of substance. Extra arguments go to ctest
# (e.g. -R lab_store); TRIAXCAL_ASAN_TARGETS="a b" builds only those targets.
set -euo pipefail
TOP="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${TRIAXCAL_ASAN_BUILD_DIR:-$TOP/build-asan}"
export CCACHE_DIR="${CCACHE_DIR:-$HOME/.cache/ccache}"
# No vptr check: it needs the typeinfo of SOCI's classes, which Debian's libsoci does not export
# (as in the fuzz build, tools/fuzz.sh).
flags="-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=undefined"
if [ ! -f "$BUILD/build.ninja" ] || ! grep -q -- "-fno-sanitize=vptr" "$BUILD/CMakeCache.txt"; then
  cmake -S "$TOP" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=None \
    -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined"
fi
cmake --build "$BUILD" -j2 ${TRIAXCAL_ASAN_TARGETS:+--target $TRIAXCAL_ASAN_TARGETS}
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:fast_unwind_on_malloc=0}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$TOP/tools/lsan.supp:print_suppressions=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
ctest --test-dir "$BUILD" -j2 --output-on-failure --timeout 3600 "$@"
