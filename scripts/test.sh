#!/usr/bin/env bash
# Sets up, builds and runs every check CI runs (README, "Checks in CI"): the GCC release build and
# the whole test suite in parallel; the clang AddressSanitizer + UndefinedBehaviorSanitizer build,
# its tests, every example, `ascent check` and a short Monte Carlo under it; 20 s of each
# libFuzzer harness. Every stage runs; the script fails if any did, and ends with the summary.
set -uo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh || exit 1
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
passed=0 failed=0 summary=()
stage() {  # stage NAME COMMAND...: runs it, keeps ctest's summary line, counts it
  local name="$1" start=$SECONDS status
  shift
  echo "== $name"
  "$@" 2>&1 | tee "$log"
  status=${PIPESTATUS[0]}
  local line
  line=$(grep -E '^[0-9]+% tests passed' "$log" | tail -n 1)
  if [ "$status" -eq 0 ]; then
    passed=$((passed + 1)) summary+=("passed  $name ($((SECONDS - start)) s)${line:+: $line}")
  else
    failed=$((failed + 1)) summary+=("FAILED  $name ($((SECONDS - start)) s)${line:+: $line}")
  fi
}
stage "GCC release build" scripts/build.sh
stage "tests (GCC release)" ctest --test-dir build -j "$(nproc)" --output-on-failure
stage "clang ASan+UBSan build, fuzz targets" scripts/sanitize.sh build
stage "tests (ASan+UBSan)" scripts/sanitize.sh tests
stage "examples, check, montecarlo (ASan+UBSan)" scripts/sanitize.sh commands
stage "fuzzing, 20 s per target" scripts/fuzz.sh 20
echo
printf '%s\n' "${summary[@]}"
echo "test.sh: $passed passed, $failed failed (${SECONDS} s)"
[ "$failed" -eq 0 ]
