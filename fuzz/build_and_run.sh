#!/usr/bin/env bash
# Builds the mission-file fuzz target with Debian's clang (libFuzzer + ASan + UBSan) and runs it.
# Usage: bash fuzz/build_and_run.sh [SECONDS=60] [WORK_DIR=build/fuzz]
# Seed corpus: cases/*.yaml and tests/bad-input/*.yaml. Crashing inputs are left in
# WORK_DIR/crash-* (and the script exits non-zero); add each one to tests/bad-input/.
set -euo pipefail
seconds=${1:-60}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
work=${2:-$here/build/fuzz}

command -v clang++ >/dev/null || { echo "clang++ not found: apt-get install clang"; exit 1; }
if ! ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1; then
  echo "libFuzzer runtime not found: apt-get install libclang-rt-14-dev"; exit 1
fi
mkdir -p "$work/corpus" "$work/seeds"
cp "$here"/cases/*.yaml "$here"/tests/bad-input/*.yaml "$work/seeds/"

bin="$work/fuzz_mission"
sources=$(find "$here/src/liftoff" -name '*.cpp' | sort)
newest=$(ls -t $sources "$here/fuzz/fuzz_mission.cpp" $(find "$here/src/liftoff" -name '*.hpp') | head -n 1)
if [[ ! -x $bin || $newest -nt $bin ]]; then
  echo "building $bin"
  # shellcheck disable=SC2086
  clang++ -std=c++20 -O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined \
    -fno-sanitize-recover=undefined -I "$here/src" -I /usr/include/eigen3 \
    $(pkg-config --cflags ipopt) \
    "$here/fuzz/fuzz_mission.cpp" $sources \
    -lyaml-cpp -lfmt $(pkg-config --libs ipopt) -lnlopt -o "$bin"
fi

echo "fuzzing for $seconds s (corpus $work/corpus, seeds $work/seeds)"
cd "$work"
# -timeout: one input taking over 10 s is a hang finding; -rss_limit_mb bounds memory.
"$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
  -print_final_stats=1 -artifact_prefix="$work/" corpus seeds
