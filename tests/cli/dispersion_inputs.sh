#!/usr/bin/env bash
# liftoff dispersion checks what it is given (issue 24): a result.json that is not a result, a result
# of another mission file (SHA-256), a failed solve, a result whose re-flight misses the target orbit,
# --out equal to or holding the result folder, sample counts out of range: exit 2 with the reason,
# nothing written, the result folder intact. A genuine result still runs (exit 0). SIGINT stops the
# threads: exit 130, a message, the finished flights kept, and the same command resumes them.
# Usage: bash tests/cli/dispersion_inputs.sh LIFTOFF_BINARY SOURCE_DIR
set -u
bin=${1:?usage: dispersion_inputs.sh LIFTOFF_BINARY SOURCE_DIR}
src=${2:?usage: dispersion_inputs.sh LIFTOFF_BINARY SOURCE_DIR}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
case1="$src/cases/kslv2-case1.yaml"
pass=0
fail=0
failures=()
ok() { pass=$((pass + 1)); echo "ok   $1"; }
bad() { fail=$((fail + 1)); failures+=("$1"); echo "FAIL $1"; }
# check NAME "TEXT1|TEXT2" OUT -- ARGS...: exit 2, stderr holding every TEXT, OUT not written.
check() {
  local name=$1 expect=$2 out=$3
  shift 4
  local rc=0 t why=""
  timeout 60 "$bin" "$@" >stdout 2>stderr || rc=$?
  [[ $rc -ne 2 ]] && why="exit code $rc (want 2)"
  IFS='|' read -ra texts <<<"$expect"
  for t in "${texts[@]}"; do [[ -z $why ]] && ! grep -qF -- "$t" stderr && why="stderr lacks '$t'"; done
  [[ -z $why && -n $out && -e $out ]] && why="$out was written"
  if [[ -z $why ]]; then ok "$name"; else bad "$name: $why"; sed 's/^/       stderr: /' stderr | head -3; fi
}
edit_result() {  # edit_result SRC DST PYTHON-STATEMENTS-ON-j
  mkdir -p "$2" && /usr/bin/python3 - "$1/result.json" "$2/result.json" "$3" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
exec(sys.argv[3])
json.dump(j, open(sys.argv[2], "w"))
PY
}

if ! "$bin" optimize "$case1" --out R --quiet >optimize.log 2>&1; then
  bad "optimize of Case I (needed for the rest)"; echo "$pass passed, $fail failed"; exit 1
fi
cp -r R R.orig

rc=0
"$bin" dispersion R --mission "$case1" --samples 8 --threads 2 --no-land --out D >stdout 2>stderr || rc=$?
if [[ $rc -eq 0 && -f D/dispersion.json ]]; then ok "a genuine result: exit 0, dispersion.json"; else bad "a genuine result: exit $rc"; head -3 stderr; fi

mkdir notresult && echo '{"a": 1}' > notresult/result.json
check "{\"a\": 1}" "notresult/result.json|not a result.json of liftoff optimize" o1 -- dispersion notresult --mission "$case1" --out o1
{ cat "$case1"; echo "# another mission"; } > other.yaml
check "a result of another mission file" "is a result of another mission file|other.yaml" o2 -- dispersion R --mission other.yaml --out o2
edit_result R failed 'j["status"] = "iteration_limit"; j["status_reason"] = "the iteration limit"'
check "a failed solve" "the solve ended 'iteration_limit'" o3 -- dispersion failed --mission "$case1" --out o3
edit_result R unverified 'j["verification"]["constraints_hold"] = False'
check "a result whose re-flight was not verified" "verification.constraints_hold" o4 -- dispersion unverified --mission "$case1" --out o4
edit_result R missed '
for v in j["variables"]:
    if v["name"].startswith("pitch "): v["value"] += 5.0'
check "a result whose re-flight misses the orbit" "misses the mission's target orbit" o5 -- dispersion missed --mission "$case1" --samples 8 --out o5
edit_result R wild '
for v in j["variables"]:
    if v["name"].startswith("pitch "): v["value"] = 1e300'
check "a result with variables outside the mission's bounds" "not an optimum of this mission|outside the mission's" o5b -- dispersion wild --mission "$case1" --samples 8 --out o5b
check "--out the result folder" "the result folder|is this folder" "" -- dispersion R --mission "$case1" --samples 8 --out R
mkdir -p W && cp -r R W/R
check "--out holding the result folder" "the result folder|lies inside it" "" -- dispersion W/R --mission "$case1" --samples 8 --out W
cp "$case1" W/mission.txt   # an extension liftoff writes, so only the input check refuses it
check "--out holding the mission file" "the mission file|lies inside it" "" -- dispersion R --mission W/mission.txt --samples 8 --out W
if diff -r R R.orig >/dev/null && [[ -f W/R/result.json ]]; then ok "the result folders are intact"; else bad "a result folder was changed"; fi
check "--samples 0" "--samples" o6 -- dispersion R --mission "$case1" --samples 0 --out o6
check "--samples 2000000" "--samples" o7 -- dispersion R --mission "$case1" --samples 2000000 --out o7
sed 's/^dispersions:.*//' "$case1" > sig.yaml && printf 'dispersions:\n  mass_flow_percent: {sigma: 1e300}\n' >> sig.yaml
check "sigma: 1e300" "sig.yaml:|dispersions.mass_flow_percent.sigma|outside" o8 -- dispersion R --mission sig.yaml --out o8

# SIGINT during the Monte Carlo: the threads stop after their flights, the finished flights are kept
# in --out (dispersion.partial.json, flown_samples.csv; exit 130, a message, no temporary folder), and
# the same command run again flies only the rest: its output is byte for byte that of one uninterrupted
# run (here with another thread count). A state of other inputs, or an edited one, is refused.
args=(R --mission "$case1" --samples 4000 --seed 7 --no-land)
"$bin" dispersion "${args[@]}" --threads 2 --out whole >whole.out 2>whole.err || bad "the uninterrupted run: $(head -1 whole.err)"
"$bin" dispersion "${args[@]}" --threads 2 --out big >big.out 2>big.err &
pid=$!
for _ in $(seq 1 200); do grep -q "flights to fly" big.out 2>/dev/null && break; sleep 0.05; done
sleep 0.5
kill -INT $pid
start=$SECONDS
rc=0
wait $pid || rc=$?
kept=$(($(wc -l < big/flown_samples.csv 2>/dev/null || echo 1) - 1))
if [[ $rc -eq 130 ]] && grep -q "interrupted" big.err && (( SECONDS - start <= 5 )) && ! ls -a | grep -q '^\.big\.tmp-'; then
  ok "SIGINT: exit 130, 'interrupted', no temporary folder ($((SECONDS - start)) s)"
else bad "SIGINT: exit $rc, $(head -1 big.err)"; fi
if grep -q '"complete": false' big/dispersion.partial.json 2>/dev/null && (( kept > 0 && kept < 4000 )) && [[ ! -e big/dispersion.json ]]; then
  ok "the $kept finished flights are kept, no dispersion.json"
else bad "after SIGINT: $kept flights kept, $(ls big 2>/dev/null | tr '\n' ' ')"; fi
cp -r big big.other && cp -r big big.edited
sed -i '3s/^[0-9]*,/x,/' big.edited/flown_samples.csv
rc=0
"$bin" dispersion "${args[@]}" --threads 1 --out big >resume.out 2>resume.err || rc=$?
if [[ $rc -eq 0 ]] && grep -q "resuming: $kept of 4000 flights already flown" resume.out && grep -q "$((4000 - kept)) flights to fly" resume.out; then
  ok "the rerun flies only the $((4000 - kept)) missing flights"
else bad "rerun: exit $rc, $(head -2 resume.out | tr '\n' ' ') $(head -1 resume.err)"; fi
if cmp -s big/dispersion.json whole/dispersion.json && cmp -s big/impacts.csv whole/impacts.csv && [[ ! -e big/flown_samples.csv ]]; then
  ok "resumed output byte-identical to the uninterrupted run's"
else bad "resumed output differs from the uninterrupted run's"; fi
check "resuming with another seed" "an interrupted dispersion of other inputs" "" -- dispersion R --mission "$case1" --samples 4000 --seed 8 --no-land --out big.other
[[ -e big.other/dispersion.json ]] && bad "the refused resume wrote dispersion.json"
check "an edited state file" "big.edited/flown_samples.csv:3:|not a row of" "" -- dispersion "${args[@]}" --out big.edited
[[ -e big.edited/dispersion.json ]] && bad "the refused state wrote dispersion.json"

echo "$pass passed, $fail failed"
if [[ $fail -ne 0 ]]; then printf '  %s\n' "${failures[@]}"; exit 1; fi
