#!/usr/bin/env bash
# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer (issue 19), in a build
# folder of its own (the CMake preset asan-headless: RelWithDebInfo, -Werror, every project
# target instrumented, UBSan findings abort, test timeouts x8).
#   bash .ci/sanitize.sh                 whole headless suite (core, solver, io, study,
#                                        validation, loads, reliability, CLI)
#   SANITIZE_LABELS='core|io|reliability|foundation' bash .ci/sanitize.sh
#                                        only the tests with these labels (the core and CLI
#                                        tests), and only their programs are built
#   SANITIZE_EXCLUDE_LABELS=asan_slow    leaves out the tests with these labels (and their
#                                        programs); with SANITIZE_LABELS or alone
#   SANITIZE_GUI=1 bash .ci/sanitize.sh  the GUI build too (preset asan: scene and GUI tests)
#   bash .ci/sanitize.sh -R reliability  extra arguments go to ctest
# BUILD_DIR overrides the folder (default: the preset's); SANITIZE_TIMEOUT_SCALE the preset's
# factor on every test timeout (8). Exit status: ctest's (or the build's).
# Heavy: a separate build (no object is shared with the normal build; about 22 s of compiler
# CPU per core file) and tests 2 to 20 x slower than without the sanitizers. .ci/run runs the
# labels core and cli without asan_slow (figures: docs/user-guide.md, Reliability).
set -euo pipefail
cd "$(dirname "$0")/.."
preset=asan-headless
[[ "${SANITIZE_GUI:-0}" == 1 ]] && preset=asan
build=${BUILD_DIR:-build-$preset}
labels=${SANITIZE_LABELS:-}
exclude=${SANITIZE_EXCLUDE_LABELS:-}
start=$(date +%s)
bash .ci/setup.sh
scale=()
[[ -n "${SANITIZE_TIMEOUT_SCALE:-}" ]] && scale=(-DSHELLSPH_TEST_TIMEOUT_SCALE="$SANITIZE_TIMEOUT_SCALE")
cmake --preset "$preset" -B "$build" "${scale[@]}" -DSHELLSPH_BUILD_SELECTION= > /dev/null
if [[ -n "$labels" || -n "$exclude" ]]; then
  select=()
  [[ -n "$labels" ]] && select+=(-L "^($labels)\$")
  [[ -n "$exclude" ]] && select+=(-LE "^($exclude)\$")
  # The test programs of the selected tests (a test is named after its program; a script
  # test such as study_slurm has none), and the command-line executable the CLI tests drive.
  mapfile -t targets < <(join <(ctest --test-dir "$build" -N "${select[@]}" |
                                sed -n 's/^ *Test *#[0-9]*: \([A-Za-z0-9_]*\)$/\1/p' | sort) \
                              <(cmake --build "$build" --target help | sed -n 's/^\.\.\. //p' | sort))
  # One custom target ("selection", CMakeLists.txt) depending on them all: the top-level
  # Makefile is .NOTPARALLEL, so `--target shellsph a b c` would build them one after another.
  cmake -B "$build" -DSHELLSPH_BUILD_SELECTION="$(IFS=';'; echo "shellsph;${targets[*]}")" \
    > /dev/null
  cmake --build "$build" -j2 --target selection
  set -- "${select[@]}" "$@"
else
  cmake --build "$build" -j2
fi
built=$(date +%s)
# detect_leaks=0: LeakSanitizer reports the allocations Qt, fontconfig, OpenMP and HDF5 keep
# until exit; the memory errors issue 19 is about (out-of-bounds, use after free, undefined
# behaviour) are all reported and abort the test. .ci/asan.supp: reports of ASan's libc
# interceptors called from named uninstrumented system libraries (each line justified there).
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=0:abort_on_error=1:strict_string_checks=1:suppressions=$PWD/.ci/asan.supp}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
status=0
ctest --test-dir "$build" --output-on-failure -j2 --no-tests=error "$@" || status=$?
echo "sanitize.sh: build $((built - start)) s, tests $(($(date +%s) - built)) s (wall, -j2)"
exit $status
