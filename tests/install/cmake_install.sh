#!/bin/bash
# ctest install.cmake: `cmake --install` of the build tree into a temporary prefix, which is then
# moved (the install must be relocatable), and used from another folder as a user would:
# Case III with zones, plot, kml, a Python sweep with /usr/bin/python3, and the C++ consumer
# (examples/cpp) built with find_package(liftoff) and with pkg-config. docs/install.md.
#   cmake_install.sh BUILD_DIR SOURCE_DIR PYTHON PYDIR CXX [LAUNCHER]
set -euo pipefail
build=$1 src=$2 python=$3 pydir=$4 cxx=$5 launcher=${6:-}
. "$src/tests/install/common.sh"
work=$(mktemp -d /tmp/liftoff-install.XXXXXX)
trap 'rm -rf "$work"' EXIT
step "cmake --install"
cmake --install "$build" --prefix "$work/staged" > "$work/install.log" || { cat "$work/install.log"; fail "cmake --install"; }
mv "$work/staged" "$work/prefix"   # relocated: nothing may remember the install prefix
prefix=$work/prefix
for f in bin/liftoff share/man/man1/liftoff.1 lib/cmake/liftoff/liftoffConfig.cmake lib/pkgconfig/liftoff.pc \
         include/liftoff/io/mission_file.hpp share/liftoff/cases/kslv2-case3-zones.yaml \
         share/liftoff/land-50m.geojson share/liftoff/plotly-basic.min.js \
         "$pydir/liftoff/__init__.py" "$pydir/liftoff/_paths.py"; do
  [ -e "$prefix/$f" ] || fail "not installed: $f"
done
ls "$prefix/$pydir"/liftoff/_liftoff*.so "$prefix/$pydir"/liftoff/_trade*.so > /dev/null || fail "extensions not installed"
grep -q '^prefix=${pcfiledir}/' "$prefix/lib/pkgconfig/liftoff.pc" || fail "liftoff.pc is not relocatable"
if grep -rq "$work/staged" "$prefix/lib/pkgconfig" "$prefix/lib/cmake" "$prefix/$pydir/liftoff/_paths.py"; then
  fail "the install remembers its prefix"
fi
mkdir "$work/elsewhere" && cd "$work/elsewhere"
run_case3_plot_kml "$prefix/bin/liftoff" "$prefix/share/liftoff/cases"
# /usr/bin/python3 finds LIFTOFF_INSTALL_PYTHONDIR under /usr/local and /usr; elsewhere PYTHONPATH names it.
run_python_sweep "$python" "$prefix/share/liftoff/cases" "$prefix/" "$prefix/$pydir"
step "C++ consumer with find_package(liftoff)"
args=()
[ -n "$launcher" ] && args+=("-DCMAKE_CXX_COMPILER_LAUNCHER=$launcher")
cmake -S "$src/examples/cpp" -B consumer -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_CXX_COMPILER="$cxx" "${args[@]}" > consumer.log 2>&1 || { cat consumer.log; fail "consumer: configure"; }
cmake --build consumer >> consumer.log 2>&1 || { cat consumer.log; fail "consumer: build"; }
out=$(clean_env ./consumer/solve_case1 "$prefix/share/liftoff/cases/kslv2-case1.yaml") || fail "consumer: $out"
case "$out" in *"status optimal"*) ;; *) fail "consumer (find_package): $out" ;; esac
step "C++ consumer with pkg-config"
export PKG_CONFIG_PATH=$prefix/lib/pkgconfig
# docs/install.md: c++ $(pkg-config --cflags liftoff) solve_case1.cpp $(pkg-config --libs --static liftoff)
$launcher "$cxx" -O2 $(pkg-config --cflags liftoff) "$src/examples/cpp/solve_case1.cpp" -o solve_pc \
  $(pkg-config --libs --static liftoff) > pc.log 2>&1 || { cat pc.log; pkg-config --cflags --libs --static liftoff; fail "pkg-config build"; }
out=$(clean_env ./solve_pc "$prefix/share/liftoff/cases/kslv2-case1.yaml") || fail "pkg-config consumer: $out"
case "$out" in *"status optimal"*) ;; *) fail "consumer (pkg-config): $out" ;; esac
"$prefix/bin/liftoff" --version | grep -q '^liftoff [0-9]' || fail "liftoff --version"
step "done"
