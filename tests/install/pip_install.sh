#!/bin/bash
# ctest install.pip: `pip install .` (Debian's /usr/bin/python3 -m pip, no index, no build
# isolation) of a copy of the source tree into a fresh venv (--system-site-packages), reusing the
# build tree through LIFTOFF_BUILD_DIR (setup.py), then from another folder: the `liftoff`
# command on Case III with zones, plot, kml, and the Python API with a sweep. Checks that pip
# wrote nothing into the copy's build/ (the CMake build folder of `make build`) nor into python/.
#   pip_install.sh SOURCE_DIR BUILD_DIR PYTHON VERSION
set -euo pipefail
src=$1 build=$2 python=$3 version=$4
. "$src/tests/install/common.sh"
work=$(mktemp -d /tmp/liftoff-pip.XXXXXX)
trap 'rm -rf "$work"' EXIT
step "copy of the sources"
mkdir "$work/src"
tar -C "$src" --exclude=./build --exclude='./build-*' --exclude=./third_party_data --exclude=./.git \
  --exclude=./out --exclude='*.egg-info' --exclude=__pycache__ -cf - . | tar -C "$work/src" -xf -
# The data files `make setup` makes (third_party_data/), without the rest of node_modules.
(cd "$src" && tar -cf - third_party_data/land-50m.geojson third_party_data/node_modules/plotly.js-basic-dist-min \
   third_party_data/node_modules/world-atlas/LICENSE) | tar -C "$work/src" -xf -
# A CMake build folder as `make build` leaves it: pip must not touch it.
mkdir -p "$work/src/build/apps" && echo marker > "$work/src/build/CMakeCache.txt"
before=$(cd "$work/src" && find build python | sort)
step "pip install ."
"$python" -m venv --without-pip --system-site-packages "$work/venv"
# --without-pip and Debian's pip aimed at the venv (pip --python): the same install, without the
# 18 s that ensurepip takes to put a pip into every new venv on this machine.
(cd "$work/src" && clean_env LIFTOFF_BUILD_DIR="$build" "$python" -m pip --python "$work/venv/bin/python" install -q \
   --no-build-isolation --no-index .) > "$work/pip.log" 2>&1 || { cat "$work/pip.log"; fail "pip install ."; }
after=$(cd "$work/src" && find build python | sort)
[ "$before" = "$after" ] || { diff <(echo "$before") <(echo "$after") || true; fail "pip wrote into build/ or python/"; }
[ ! -e "$work/src/build-pip/CMakeCache.txt" ] || fail "LIFTOFF_BUILD_DIR given, yet build-pip/ configured"
site=$("$work/venv/bin/python" -c "import sysconfig; print(sysconfig.get_path('platlib'))")
for f in liftoff/bin/liftoff liftoff/data/land-50m.geojson liftoff/data/plotly-basic.min.js liftoff/__init__.py; do
  [ -e "$site/$f" ] || fail "not installed: $site/$f"
done
[ -x "$work/venv/bin/liftoff" ] || fail "no liftoff command in the venv"
mkdir "$work/elsewhere" && cd "$work/elsewhere"
got=$(clean_env "$work/venv/bin/liftoff" --version | head -1)
[ "$got" = "liftoff $version" ] || fail "liftoff --version: '$got', expected 'liftoff $version'"
cp -r "$src/cases" "$work/cases"
run_case3_plot_kml "$work/venv/bin/liftoff" "$work/cases"
run_python_sweep "$work/venv/bin/python" "$work/cases" "$site/"
step "done"
