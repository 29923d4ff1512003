#!/usr/bin/python3
"""Compare two directories of liftoff outputs (one sub-directory per case, with its .json and .csv files).

Usage: compare_results.py BASE_DIR NEW_DIR [REL_TOL]
Every number must agree to REL_TOL relative (default 1e-10; absolute below 1e-300), every string and
key set exactly; wall-clock fields are skipped. Prints per case 'identical' (byte-identical files
apart from the skipped fields), 'within tol (max rel d)' or the first differences, and exits 1 on any
difference. Used for issue 25's invariance check (refactors that must keep every result).
"""
import json
import os
import sys

SKIP = {"wall_time_s"}


def walk(a, b, path, out):
    if isinstance(a, dict) and isinstance(b, dict):
        if set(a) - SKIP != set(b) - SKIP:
            out["diffs"].append(f"{path}: keys {sorted(set(a) ^ set(b))}")
            return
        for k in a:
            if k not in SKIP:
                walk(a[k], b[k], f"{path}.{k}", out)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            out["diffs"].append(f"{path}: length {len(a)} vs {len(b)}")
            return
        for i, (x, y) in enumerate(zip(a, b)):
            walk(x, y, f"{path}[{i}]", out)
    elif isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        if a == b:
            return
        scale = max(abs(a), abs(b))
        rel = abs(a - b) / scale if scale > 1e-300 else abs(a - b)
        out["max_rel"] = max(out["max_rel"], rel)
        if rel > out["tol"]:
            out["diffs"].append(f"{path}: {a!r} vs {b!r} (rel {rel:.3g})")
    elif a != b:
        out["diffs"].append(f"{path}: {a!r} vs {b!r}")


def strip(text):
    return "\n".join(l for l in text.splitlines() if not any(f'"{k}"' in l for k in SKIP))


def parse_csv(text):
    rows = []
    for line in text.splitlines():
        row = []
        for cell in line.split(","):
            try:
                row.append(float(cell))
            except ValueError:
                row.append(cell)
        rows.append(row)
    return rows


def compare_file(fa, fb, tol):
    """None when identical, else (differences, max relative difference)."""
    ta, tb = open(fa).read(), open(fb).read()
    if strip(ta) == strip(tb):
        return None
    out = {"diffs": [], "max_rel": 0.0, "tol": tol}
    if fa.endswith(".json"):
        walk(json.loads(ta), json.loads(tb), "", out)
    else:
        walk(parse_csv(ta), parse_csv(tb), "", out)
    return out


def main():
    base, new = sys.argv[1], sys.argv[2]
    tol = float(sys.argv[3]) if len(sys.argv) > 3 else 1e-10
    bad = 0
    for case in sorted(os.listdir(base)):
        if not os.path.isdir(os.path.join(base, case)):
            continue
        names = sorted(f for f in os.listdir(os.path.join(base, case)) if f.endswith((".json", ".csv")))
        status = []
        for name in names:
            fa, fb = os.path.join(base, case, name), os.path.join(new, case, name)
            if not os.path.isfile(fb):
                status.append(f"{name} MISSING")
                bad += 1
                continue
            out = compare_file(fa, fb, tol)
            if out is None:
                status.append(f"{name} identical")
            elif out["diffs"]:
                bad += 1
                status.append(f"{name} DIFFERENT ({len(out['diffs'])}): " + "; ".join(out["diffs"][:5]))
            else:
                status.append(f"{name} within {tol:g} (max rel {out['max_rel']:.3g})")
        print(f"{case}: " + ", ".join(status))
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
