#!/usr/bin/env bash
# The clang AddressSanitizer + UndefinedBehaviorSanitizer build (build-sanitize/, which also
# builds the libFuzzer harnesses), and under it: the test suite in parallel, every example with
# `ascent run`, `ascent check` and a short Monte Carlo study. Any sanitizer report stops the
# program with a non-zero status, and so this script.
set -euo pipefail
cd "$(dirname "$0")/.."
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=0:detect_leaks=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:${UBSAN_OPTIONS:-}"
stage="${1:-all}"  # build | tests | commands | all
dir=build-sanitize

if [ "$stage" = build ] || [ "$stage" = all ]; then
  mkdir -p "$dir"
  # NOTE: -O1 -g without NDEBUG: assertions on (the code's, Eigen's, toml++'s), frames readable.
  cmake -S . -B "$dir" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DASCENT_BUILD_FUZZERS=ON \
    > "$dir/configure.log" 2>&1 || { cat "$dir/configure.log"; exit 1; }
  cmake --build "$dir" -j "$(nproc)" 2>&1 | tail -n 3
fi
if [ "$stage" = tests ] || [ "$stage" = all ]; then
  ctest --test-dir "$dir" -j "$(nproc)" --output-on-failure
fi
if [ "$stage" = commands ] || [ "$stage" = all ]; then
  out="$(mktemp -d)"
  trap 'rm -rf "$out"' EXIT
  for mission in examples/*.toml; do
    name="$(basename "$mission" .toml)"
    "$dir/ascent" run "$mission" --out "$out/$name" > "$out/$name.log" 2>&1 ||
      { cat "$out/$name.log"; echo "sanitize: ascent run $mission failed"; exit 1; }
  done
  echo "sanitize: ascent run: $(ls examples/*.toml | wc -l) examples flown"
  "$dir/ascent" check > "$out/check.log" 2>&1 || { cat "$out/check.log"; exit 1; }
  tail -n 1 "$out/check.log"
  "$dir/ascent" montecarlo examples/calisto_dispersed.toml --samples 200 --threads 2 \
    --out "$out/mc" > "$out/mc.log" 2>&1 || { cat "$out/mc.log"; exit 1; }
  echo "sanitize: ascent montecarlo: $(($(wc -l < "$out/mc/samples.csv") - 1)) rows in samples.csv"
fi
