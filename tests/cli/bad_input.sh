#!/usr/bin/env bash
# Every file in tests/bad-input/, through every command that reads a mission file, must end
# with exit code 2, a message on stderr naming the file and containing the file's
# "# expect: ..." text, and no output directory.
# Usage: bash tests/cli/bad_input.sh LIFTOFF_BINARY SOURCE_DIR
set -u
bin=${1:?usage: bad_input.sh LIFTOFF_BINARY SOURCE_DIR}
src=${2:?usage: bad_input.sh LIFTOFF_BINARY SOURCE_DIR}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

commands=(simulate optimize)
if "$bin" compare --help >/dev/null 2>&1; then commands+=(compare); fi
has_stage=0
if "$bin" stage --help >/dev/null 2>&1; then has_stage=1; fi

pass=0
fail=0
failures=()
run_case() {  # name file expect cmd...
  local name=$1 file=$2 expect=$3 out=$4
  shift 4
  local rc=0
  timeout 60 "$@" >"$work/stdout" 2>"$work/stderr" || rc=$?
  local why=""
  if [[ $rc -ne 2 ]]; then why="exit code $rc (want 2)"
  elif ! grep -qF -- "$file" "$work/stderr"; then why="stderr does not name the file"
  elif ! grep -qF -- "$expect" "$work/stderr"; then why="stderr lacks '$expect'"
  elif [[ -n $out && -e $out ]]; then why="output directory $out was written"
  fi
  if [[ -z $why ]]; then
    pass=$((pass + 1))
    echo "ok   $name"
  else
    fail=$((fail + 1))
    failures+=("$name: $why")
    echo "FAIL $name: $why"
    sed 's/^/       stderr: /' "$work/stderr" | head -5
  fi
}

shopt -s nullglob
files=("$src"/tests/bad-input/*.yaml)
if [[ ${#files[@]} -eq 0 ]]; then echo "no files in $src/tests/bad-input"; exit 1; fi
for f in "${files[@]}"; do
  base=$(basename "$f" .yaml)
  first=$(head -n 1 "$f")
  if [[ $first != "# expect: "* ]]; then
    fail=$((fail + 1)); failures+=("$base: first line is not '# expect: ...'")
    echo "FAIL $base: first line is not '# expect: ...'"; continue
  fi
  expect=${first#"# expect: "}
  for cmd in "${commands[@]}"; do
    out="$work/out-$base-$cmd"
    extra=()
    [[ $cmd == optimize ]] && extra=(--quiet --max-iterations 1)
    run_case "$cmd $base" "$f" "$expect" "$out" "$bin" "$cmd" "$f" --out "$out" "${extra[@]}"
  done
  if [[ $has_stage -eq 1 ]]; then
    run_case "stage $base" "$f" "$expect" "" "$bin" stage "$f" --delta-v 9000
  fi
done

echo "$pass passed, $fail failed"
if [[ $fail -ne 0 ]]; then
  printf '  %s\n' "${failures[@]}"
  exit 1
fi
