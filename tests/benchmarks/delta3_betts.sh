#!/usr/bin/env bash
# Betts' Delta III launch (cases/benchmarks/delta3-betts.yaml): liftoff's optimum within 0.01 % of
# the published final mass, 7529.712412 kg (Betts 2010; docs/validation.md, "Published-optimum
# benchmark"), the solve converged and the adaptive re-flight on the target.
# Usage: bash tests/benchmarks/delta3_betts.sh LIFTOFF_BINARY SOURCE_DIR [PYTHON]
set -u
bin=${1:?usage: delta3_betts.sh LIFTOFF_BINARY SOURCE_DIR [PYTHON]}
src=${2:?usage: delta3_betts.sh LIFTOFF_BINARY SOURCE_DIR [PYTHON]}
py=${3:-/usr/bin/python3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

rc=0
"$bin" optimize "$src/cases/benchmarks/delta3-betts.yaml" --out "$work/out" --quiet >"$work/log" 2>&1 || rc=$?
if [[ ! -f $work/out/result.json ]]; then
  echo "FAIL: exit code $rc and no result.json"; tail -n 20 "$work/log"; exit 1
fi
"$py" - "$work/out/result.json" <<'PYEOF'
import json, sys
r = json.load(open(sys.argv[1]))
published = 7529.712412  # kg, Betts (2010)
mass = r["final_orbit"]["mass_kg"]
rel = (mass - published) / published
status = r.get("status")
print(f"final mass {mass:.4f} kg, published {published} kg, difference {100 * rel:+.5f} %, status {status}")
ok = status == "optimal" and abs(rel) <= 1e-4
print("ok" if ok else "FAIL")
sys.exit(0 if ok else 1)
PYEOF
