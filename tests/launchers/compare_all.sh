#!/bin/bash
# liftoff compare on the min-lift-off-mass launchers of cases/launchers/ (issue 16): every run ends with a
# sequential status and the simultaneous result beside it, a failed sequential run names its iteration, step
# and cause, and a converged sequential design is never lighter than the simultaneous optimum of the same
# problem (up to the loop's 0.1 % payload tolerance). The max-payload files: sequential "not_applicable".
# Slow (minutes per launcher): only in the launchers configuration, ctest -C launchers -L launchers.
# Usage: compare_all.sh LIFTOFF_BINARY SOURCE_DIR [PATTERN]
set -u
bin=$1; src=$2; pattern=${3:-*}
out=$(mktemp -d); fail=0
for f in "$src"/cases/launchers/$pattern.yaml; do
  name=$(basename "$f" .yaml)
  start=$(date +%s.%N)
  "$bin" compare "$f" --out "$out/$name" --quiet > "$out/$name.log" 2>&1; rc=$?
  t=$(echo "$(date +%s.%N) - $start" | bc)
  line=$(/usr/bin/python3 - "$out/$name/compare.json" <<'PY'
import json, sys
try:
    j = json.load(open(sys.argv[1]))
except Exception as e:
    print("FAIL no compare.json"); sys.exit()
s, m = j["sequential"], j["simultaneous"]
ok = True
why = ""
errors = [h["payload_error"] for h in s.get("history", []) if h.get("payload_error") is not None]
last_error = errors[-1] if errors else None  # a stall at the feasible edge ends with an iteration that did not fly
# converged, or stalled on a vehicle that carries at least the design payload: a feasible design
if s["status"] == "converged" or (s["status"] == "stalled" and last_error is not None and last_error >= 0):
    if m["status"] == "optimal" and s["liftoff_mass_kg"] < m["liftoff_mass_kg"] * (1 - 1e-3):
        ok, why = False, "sequential lighter than simultaneous"
if s["status"] not in ("converged", "not_applicable"):
    if not (s["stopped_iteration"] >= 1 and s["stopped_step"] and s["cause"]):
        ok, why = False, "failure without iteration, step and cause"
if not m.get("status"):
    ok, why = False, "no simultaneous result"
seq_m = s.get("liftoff_mass_kg"); sim_m = m.get("liftoff_mass_kg")
print("%s seq %-15s %3d it  %10s kg | sim %-10s %10s kg %s" % ("ok  " if ok else "FAIL", s["status"], s["iterations"],
      "%.0f" % seq_m if isinstance(seq_m, (int, float)) else "-", m["status"],
      "%.0f" % sim_m if isinstance(sim_m, (int, float)) else "-", why))
PY
)
  printf '%-28s exit %d  %s  %6.1f s\n' "$name" "$rc" "$line" "$t"
  case $line in FAIL*) fail=1; tail -3 "$out/$name.log";; esac
done
rm -rf "$out"
exit $fail
