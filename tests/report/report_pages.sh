#!/bin/bash
# ctest report.pages: report.html for Case I (optimize --report), Case III with zones and its
# dispersion, the dispersion folder alone, and a sweep, each opened in headless Chromium (Debian's
# chromium) with every network request refused: the page must log nothing to the console (no
# error, no failed fetch), render its charts (plotly's SVG roots) and, where there is a
# trajectory, its map; each page under 2 MB; a screenshot of Case III is taken and must not be
# blank. docs/plots.md ("report.html").
#   report_pages.sh LIFTOFF SOURCE_DIR [SCREENSHOT_OUT]
set -euo pipefail
liftoff=$1 src=$2 shot_out=${3:-}
fail() { echo "FAIL: $*" >&2; exit 1; }
t0=$(date +%s)
step() { echo "--- $* ($(( $(date +%s) - t0 )) s)"; }
command -v chromium > /dev/null || fail "chromium is not installed (make setup)"
work=$(mktemp -d /tmp/liftoff-report.XXXXXX)
trap 'rm -rf "$work"' EXIT
cd "$work"
step "results"
"$liftoff" optimize "$src/cases/kslv2-case1.yaml" --out c1 --report > c1.log 2>&1 || { cat c1.log; fail "optimize --report"; }
[ -s c1/report.html ] || fail "optimize --report wrote no report.html"
"$liftoff" optimize "$src/cases/kslv2-case3-zones.yaml" --out c3 > c3.log 2>&1 || { cat c3.log; fail "optimize Case III"; }
"$liftoff" dispersion c3 --mission "$src/cases/kslv2-case3-zones.yaml" --samples 200 --seed 1 --out c3/dispersion \
  > disp.log 2>&1 || { cat disp.log; fail "dispersion"; }
"$liftoff" sweep "$src/cases/kslv2-case1.yaml" --set vehicle.payload_mass_kg=2750,3000,3250 --jobs 1 --no-plot \
  --out sw > sw.log 2>&1 || { cat sw.log; fail "sweep"; }
step "liftoff report"
"$liftoff" report c3 > r.log 2>&1 || { cat r.log; fail "report c3"; }
"$liftoff" report c3/dispersion --out disp.html > r.log 2>&1 || { cat r.log; fail "report of a dispersion folder"; }
"$liftoff" report sw > r.log 2>&1 || { cat r.log; fail "report of a sweep folder"; }
set +e; "$liftoff" report "$work/nowhere" > r.log 2>&1; rc=$?; set -e
[ $rc -eq 2 ] || { cat r.log; fail "report of a missing folder: exit $rc, expected 2"; }
mkdir empty; set +e; "$liftoff" report empty > r.log 2>&1; rc=$?; set -e
[ $rc -eq 2 ] || { cat r.log; fail "report of an empty folder: exit $rc, expected 2"; }
[ ! -e empty/report.html ] || fail "a refused report left a file"

step "liftoff plot on the sweep and dispersion folders"
"$liftoff" plot sw --out sw-plots > r.log 2>&1 || { cat r.log; fail "plot of a sweep folder"; }
[ -s sw-plots/sweep_vehicle_payload_mass_kg.png ] || fail "plot of a sweep folder drew no sweep_*.png"
"$liftoff" plot c3/dispersion --out disp-plots > r.log 2>&1 || { cat r.log; fail "plot of a dispersion folder"; }
[ -s disp-plots/dispersion.png ] || fail "plot of a dispersion folder drew no dispersion.png"
if grep -qi "coastline" r.log; then cat r.log; fail "the dispersion maps have no coastlines"; fi

chrome() {  # chrome PAGE ARGS...: headless, a fresh profile, every network request refused
  local page=$1; shift
  timeout 120 chromium --headless=new --no-sandbox --disable-gpu --disable-dev-shm-usage --no-first-run \
    --disable-extensions --user-data-dir="$work/profile" --proxy-server=127.0.0.1:9 \
    --host-resolver-rules="MAP * ~NOTFOUND" --enable-logging=stderr --v=0 --virtual-time-budget=5000 \
    "$@" "file://$work/$page"
}
check() {  # check PAGE MIN_CHARTS MAP_ID (the map's element, "-" for none)
  local page=$1 min=$2 map=$3
  step "chromium: $page"
  local size; size=$(stat -c %s "$page")
  [ "$size" -lt 2000000 ] || fail "$page is $size bytes (limit 2 MB)"
  if grep -Eq '<script[^>]+src=|<link[^>]+href=' "$page"; then fail "$page loads a file"; fi
  chrome "$page" --dump-dom > dom.html 2> console.log || { tail -20 console.log; fail "chromium on $page"; }
  if grep -q "CONSOLE" console.log; then grep "CONSOLE" console.log; fail "$page logged to the console"; fi
  local charts; charts=$(grep -o 'class="main-svg"' dom.html | wc -l)
  grep -q 'data-liftoff-charts=' dom.html || fail "$page: the chart script did not run"
  [ "$charts" -ge "$min" ] || fail "$page: $charts charts drawn, expected at least $min"
  if [ "$map" != - ]; then grep -Eq "id=\"$map\" class=\"[^\"]*js-plotly-plot" dom.html || fail "$page: no map drawn ($map)"; fi
  echo "$page: $size bytes, $charts chart layers"
}
check c1/report.html 10 map
check c3/report.html 14 map
for want in "Table 3 layout" "propellant mass" "Engineering checks" "Prices of the constraints" "Verification" \
            'id="zone-0"' 'id="zone-1"' 'id="hist-0"' "99% ellipse" "insertion (T+" "coastline"; do
  grep -qF "$want" c3/report.html || fail "c3/report.html lacks '$want'"
done
check disp.html 6 impacts-0
check sw/report.html 3 -
step "screenshot of Case III"
chrome c3/report.html --hide-scrollbars --window-size=1280,5200 --screenshot="$work/c3.png" > /dev/null 2>&1 || fail "screenshot"
/usr/bin/python3 - "$work/c3.png" <<'PY' || fail "the screenshot is blank"
import sys
import matplotlib.image as mpimg
im = mpimg.imread(sys.argv[1])[..., :3]
ink = (im.mean(axis=2) < 0.85).mean()
print("screenshot %dx%d, %.1f%% ink" % (im.shape[1], im.shape[0], 100 * ink))
assert ink > 0.02, ink
PY
if [ -n "$shot_out" ]; then cp "$work/c3.png" "$shot_out"; fi
step "done"
