#!/usr/bin/env bash
# iterations.csv (issue 30): liftoff optimize writes the reported solve's iteration history beside
# result.json, one row per IPOPT iteration from 0: as many rows as result.json's solver.iterations + 1,
# iterations numbered in order, finite numbers, the last row's primal infeasibility within the
# tolerance of an optimal solve, the objective falling from the first guess to the optimum.
# Usage: bash tests/cli/iteration_history.sh LIFTOFF_BINARY SOURCE_DIR
set -u
bin=${1:?usage: iteration_history.sh LIFTOFF_BINARY SOURCE_DIR}
src=${2:?usage: iteration_history.sh LIFTOFF_BINARY SOURCE_DIR}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
if ! "$bin" optimize "$src/cases/kslv2-case1.yaml" --out R --quiet >optimize.log 2>&1; then
  echo "FAIL optimize of Case I: $(tail -2 optimize.log)"; exit 1
fi
/usr/bin/python3 - R <<'PY'
import csv, json, math, sys
d = sys.argv[1]
j = json.load(open(f"{d}/result.json"))
rows = list(csv.DictReader(open(f"{d}/iterations.csv")))
fails = []
n = j["solver"]["iterations"]
if len(rows) != n + 1:
    fails.append(f"{len(rows)} rows for {n} iterations (want {n + 1})")
if [int(r["iteration"]) for r in rows] != list(range(len(rows))):
    fails.append("iterations not numbered 0, 1, 2, ...")
for r in rows:
    for k in ("objective", "primal_infeasibility", "dual_infeasibility", "barrier_parameter"):
        if not math.isfinite(float(r[k])):
            fails.append(f"iteration {r['iteration']}: {k} = {r[k]!r}")
last = rows[-1]
if j["status"] != "optimal" or float(last["primal_infeasibility"]) > 1e-6:
    fails.append(f"status {j['status']}, last primal infeasibility {last['primal_infeasibility']}")
if not float(last["objective"]) < float(rows[0]["objective"]):
    fails.append(f"objective {rows[0]['objective']} -> {last['objective']}: no decrease")
if rows[0]["step_norm"] not in ("0", "") or rows[0]["restoration"] != "0":
    fails.append(f"iteration 0: step {rows[0]['step_norm']!r}, restoration {rows[0]['restoration']!r}")
for f in fails:
    print("FAIL", f)
print(f"{len(rows)} rows, objective {rows[0]['objective']} -> {last['objective']}, "
      f"primal infeasibility {rows[0]['primal_infeasibility']} -> {last['primal_infeasibility']}")
sys.exit(1 if fails else 0)
PY
