#!/usr/bin/env bash
# Runs each libFuzzer harness of build-sanitize/ (scripts/sanitize.sh builds them) for SECONDS
# (default 20) from its seed corpus: fuzz/corpus/<target>/ (cases found by fuzzing, kept) and the
# examples' and the tests' data files. A crash, a sanitizer report or a timeout is a finding: the
# reproducer is kept under build-sanitize/fuzz/findings/, and the script exits non-zero.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-20}"
dir=build-sanitize/fuzz
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:${UBSAN_OPTIONS:-}"

seeds_of() {
  case "$1" in
    mission) ls examples/*.toml tests/data/mission_errors/*.toml ;;
    rasp_eng) ls examples/data/*.eng tests/data/motors/*.eng tests/data/mission_errors/data/*.eng ;;
    csv) ls examples/data/*.csv tests/data/atmosphere/*.csv tests/data/mission_errors/data/*.csv \
            tests/data/mission_errors/data/*.txt ;;
  esac
}

failed=0
for target in mission rasp_eng csv; do
  work="$dir/work-$target"
  rm -rf "$work"
  mkdir -p "$work/corpus" "$work/seeds" "$dir/findings"
  # NOTE: the seeds are copied under their own folder so that the run adds what it finds to
  # $work/corpus, not to the repository's files.
  seeds_of "$target" | while read -r f; do cp "$f" "$work/seeds/$(echo "$f" | tr / _)"; done
  if "$dir/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
       -max_len=65536 -print_final_stats=1 -artifact_prefix="$dir/findings/$target-" \
       "$work/corpus" "$work/seeds" "fuzz/corpus/$target" > "$work/log" 2>&1; then
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/log")
    echo "fuzz: $target: $runs executions in ${seconds} s, no finding"
  else
    cat "$work/log" | tail -n 60
    echo "fuzz: $target: FINDING (reproducer in $dir/findings/)"
    failed=1
  fi
done
exit "$failed"
