"""Plots of a ``liftoff sweep`` output directory: the objective against each swept key, failed
points marked (``python3 -m liftoff.sweep_plot DIR``; ``liftoff sweep`` calls it). With an
impact-point bound or q_max swept, this is the "price of safety" curve (docs/trade-studies.md).
"""
import csv as _csv
import json as _json
import os as _os
import sys as _sys

__all__ = ["plot_sweep"]


def _number(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return None


def plot_sweep(directory, formats=("png",), out_dir=None):
    """Draw the objective against each swept key of a `liftoff sweep` directory (failed points
    marked) into out_dir (default: the directory); returns the files written."""
    import matplotlib
    matplotlib.use(_os.environ.get("MPLBACKEND", "Agg"))
    import matplotlib.pyplot as plt

    with open(_os.path.join(directory, "sweep.csv"), newline="", encoding="utf-8") as f:
        rows = list(_csv.DictReader(f))
    with open(_os.path.join(directory, "sweep.json"), encoding="utf-8") as f:
        keys = [k["key"] for k in _json.load(f)["keys"]]
    objective = next((r["objective"] for r in rows if r["objective"]), "objective")
    written = []
    for key in keys:
        others = [k for k in keys if k != key]
        fig, ax = plt.subplots(figsize=(7, 4.5))
        groups = {}
        for r in rows:
            groups.setdefault(tuple(r[k] for k in others), []).append(r)
        for label, group in groups.items():
            xs = [_number(r[key]) for r in group]
            ok = [(x, _number(r["objective_kg"])) for x, r in zip(xs, group) if r["status"] in ("optimal", "acceptable")]
            name = ", ".join("%s=%s" % kv for kv in zip(others, label)) or None
            if ok:
                ax.plot([p[0] for p in ok], [p[1] for p in ok], "o-", ms=4, label=name)
            bad = [x for x, r in zip(xs, group) if r["status"] not in ("optimal", "acceptable")]
            for x in bad:
                ax.axvline(x, color="tab:red", ls=":", lw=1)
            if bad:
                ax.plot(bad, [ax.get_ylim()[0]] * len(bad), "x", color="tab:red", ms=9, mew=2,
                        label="not solved" if name is None else "not solved (%s)" % name)
        ax.set_xlabel(key)
        ax.set_ylabel("%s [kg]" % objective.replace("_", " "))
        ax.set_title("liftoff sweep: %s against %s" % (objective.replace("_", " "), key))
        ax.grid(True, alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8)
        stem = "sweep_" + "".join(c if c.isalnum() else "_" for c in key)
        for fmt in formats:
            path = _os.path.join(out_dir or directory, "%s.%s" % (stem, fmt))
            fig.savefig(path, dpi=110, bbox_inches="tight")
            written.append(path)
        plt.close(fig)
    return written


def main(argv=None):
    import argparse
    parser = argparse.ArgumentParser(prog="python3 -m liftoff.sweep", description="plots of a liftoff sweep directory")
    parser.add_argument("dir")
    parser.add_argument("--format", nargs="+", default=["png"], choices=["png", "svg", "pdf"])
    args = parser.parse_args(argv)
    if not _os.path.isfile(_os.path.join(args.dir, "sweep.csv")):
        print("error: %s: no sweep.csv" % args.dir, file=_sys.stderr)
        return 2
    for path in plot_sweep(args.dir, args.format):
        print("wrote %s" % path)
    return 0


if __name__ == "__main__":
    _sys.exit(main())
