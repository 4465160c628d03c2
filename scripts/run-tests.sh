#!/usr/bin/env bash
# Builds and runs the whole test suite, three ways:
#   1. Release build: unit, CLI, export, GUI (under Xvfb) tests and a smoke run of the benchmarks;
#   2. the same suite built with g++ -fsanitize=address,undefined (GL-stack leaks suppressed by
#      tests/sanitizers/lsan.supp, nothing else);
#   3. the libFuzzer target (clang) over load -> validate -> bake -> sample for a bounded time.
# Prints one closing line "tests: N passed, M failed" over all three. Run from the repo root.
set -uo pipefail
cd "$(dirname "$0")/.."
root=$PWD
jobs=$(nproc)
passed=0
failed=0
status=0

# Runs ctest with the given arguments, adds its counts to the totals.
run_ctest() {
  local log
  log=$(mktemp)
  ctest "$@" --output-on-failure 2>&1 | tee "$log"
  local summary
  summary=$(grep -E "tests passed, [0-9]+ tests failed out of [0-9]+" "$log" | tail -n 1)
  if [ -z "$summary" ]; then
    echo "run-tests: ctest printed no summary" >&2
    status=1
  else
    local total fail
    fail=$(echo "$summary" | sed -E 's/.*tests passed, ([0-9]+) tests failed out of ([0-9]+).*/\1/')
    total=$(echo "$summary" | sed -E 's/.*tests passed, ([0-9]+) tests failed out of ([0-9]+).*/\2/')
    passed=$((passed + total - fail))
    failed=$((failed + fail))
    [ "$fail" -eq 0 ] || status=1
  fi
  rm -f "$log"
}

step() { echo; echo "=== $* ==="; }

step "1/3 Release build and tests"
# Debian's interpreter: apt's pybind11, NumPy and pytest belong to it (not to a python earlier on PATH).
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 >/dev/null &&
  cmake --build build -j "$jobs" || exit 1
run_ctest --test-dir build -j "$jobs"

step "2/3 AddressSanitizer + UndefinedBehaviorSanitizer build and tests"
# No Python module here: an ASan-built extension cannot load into an uninstrumented python3.
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCAMERA_EDITOR_BUILD_BENCHMARKS=OFF \
  -DCAMERA_EDITOR_BUILD_PYTHON=OFF \
  -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null && cmake --build build-asan -j "$jobs" || exit 1
# Mesa unloads its DRI driver (dlclose) before LeakSanitizer's check at exit, which leaves the
# driver's own leaks with "<unknown module>" frames that no suppression can name. Preloading the
# driver keeps it mapped, so its frames are named and lsan.supp suppresses exactly those.
dri=$(ls /usr/lib/*/dri/swrast_dri.so 2>/dev/null | head -n 1 || true)
LD_PRELOAD=${dri} \
ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:verify_asan_link_order=0 \
LSAN_OPTIONS=suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0 \
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  run_ctest --test-dir build-asan -j "$jobs" -LE benchmark

step "3/3 libFuzzer (clang-14) over the scene loader and the path"
CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCAMERA_EDITOR_FUZZ=ON -DCAMERA_EDITOR_BUILD_APP=OFF -DCAMERA_EDITOR_BUILD_BENCHMARKS=OFF -DCAMERA_EDITOR_BUILD_PYTHON=OFF \
  -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined" >/dev/null \
  && cmake --build build-fuzz -j "$jobs" --target fuzz_scene || exit 1
run_ctest --test-dir build-fuzz -L fuzz

echo
echo "tests: $passed passed, $failed failed"
exit $status
