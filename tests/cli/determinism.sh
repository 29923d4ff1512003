#!/usr/bin/env bash
# The same mission file gives the same result, run after run: result.json byte-identical
# except the solver's wall_time_s line, trajectory.csv byte-identical.
# Usage: bash tests/cli/determinism.sh LIFTOFF_BINARY SOURCE_DIR
set -u
bin=${1:?usage: determinism.sh LIFTOFF_BINARY SOURCE_DIR}
src=${2:?usage: determinism.sh LIFTOFF_BINARY SOURCE_DIR}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

mission="$src/cases/kslv2-case1.yaml"
for run in a b; do
  rc=0
  "$bin" optimize "$mission" --out "$work/$run" --quiet >"$work/$run.log" 2>&1 || rc=$?
  if [[ ! -f $work/$run/result.json || ! -f $work/$run/trajectory.csv ]]; then
    echo "FAIL run $run: exit code $rc and no result.json/trajectory.csv"; tail -n 5 "$work/$run.log"; exit 1
  fi
  grep -v '"wall_time_s"' "$work/$run/result.json" >"$work/$run.result.json"
done
pass=0
fail=0
if cmp "$work/a.result.json" "$work/b.result.json"; then echo "ok   result.json identical (apart from wall_time_s)"; pass=$((pass + 1))
else echo "FAIL result.json differs:"; diff "$work/a.result.json" "$work/b.result.json" | head -20; fail=$((fail + 1)); fi
if cmp "$work/a/trajectory.csv" "$work/b/trajectory.csv"; then echo "ok   trajectory.csv identical"; pass=$((pass + 1))
else echo "FAIL trajectory.csv differs"; fail=$((fail + 1)); fi
echo "$pass passed, $fail failed"
[[ $fail -eq 0 ]]
