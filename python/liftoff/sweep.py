"""Trade studies: solve a mission over a grid of values, with continuation (docs/trade-studies.md).

    >>> import liftoff
    >>> points = liftoff.sweep("cases/kslv2-case1.yaml", {"vehicle.payload_mass_kg": [2500, 3000, 3500]})
    >>> [(p.values["vehicle.payload_mass_kg"], p.status, p.liftoff_mass_kg) for p in points]

The grid is a dict KEY -> list of values, KEY a path into the mission file as on the command
line (``liftoff sweep --set``). Points come back in grid order (the first key outermost). Each
point is warm-started from its parent in the same continuation tree as ``liftoff sweep`` (so the
numbers equal ``liftoff sweep --jobs 1``); a point that fails from it is retried from the default
guess. ``executor`` may be any ``concurrent.futures.Executor``: a ProcessPoolExecutor or a Dask
cluster's ``client.get_executor()`` (workers with ``threads_per_worker=1``) for parallel solves; a
ThreadPoolExecutor is safe but runs the IPOPT solves one at a time (IPOPT with MUMPS is not
thread-safe, so the core holds a process-wide lock around each solve; docs/trade-studies.md). Only
strings, numbers and lists travel to the workers, so every task and result pickles.

``python3 -m liftoff.sweep_plot DIR`` (liftoff/sweep_plot.py) draws the plots of a ``liftoff sweep``
output directory.
"""
import concurrent.futures as _cf
import dataclasses as _dc
import json as _json
import os as _os

__all__ = ["SweepPoint", "SweepResult", "sweep"]


@_dc.dataclass
class SweepPoint:
    """One solved (or diagnosed) point of a sweep."""

    index: int                 # grid order
    values: dict               # KEY -> value of this point
    status: str                # optimal, infeasible, iteration_limit, failed
    start: str                 # default guess, neighbour, default guess (neighbour failed)
    warm_from: object          # index of the point whose optimum was the start, or None
    liftoff_mass_kg: object    # None when no solve ran
    payload_mass_kg: object
    objective_kg: object       # the objective's quantity (lift-off, payload or final mass)
    iterations: int
    total_iterations: int
    wall_time_s: float
    diagnosis: str             # why it is not optimal ('' when optimal)
    sensitivities: list        # result.json's `sensitivities`
    result: dict               # the whole result.json
    x: list                    # the optimum (scaled variables), a warm start for neighbours

    def __repr__(self):
        return "SweepPoint(index=%d, values=%r, status=%r, objective_kg=%s, iterations=%d, start=%r)" % (
            self.index, self.values, self.status, self.objective_kg, self.iterations, self.start)


class SweepResult(list):
    """The points of a sweep (a list of SweepPoint, in grid order) with a table view."""

    def to_dataframe(self):
        """One row per point: the grid values, status, masses, iterations, start, wall time."""
        from ._display import dataframe
        keys = list(self[0].values) if self else []
        cols = {k: [p.values[k] for p in self] for k in keys}
        for f in ("status", "objective_kg", "liftoff_mass_kg", "payload_mass_kg", "iterations", "total_iterations",
                  "start", "warm_from", "wall_time_s", "diagnosis"):
            cols[f] = [getattr(p, f) for p in self]
        return dataframe(cols)

    def __repr__(self):
        from ._display import clip
        ok = sum(p.status in ("optimal", "acceptable") for p in self)
        return clip("SweepResult(%d points, %d converged: %s)" % (len(self), ok, ", ".join(
            "%s %s" % (p.values, p.status) for p in self)))

    def _repr_html_(self):
        return "<b>liftoff sweep</b>: %d points" % len(self) + self.to_dataframe().to_html(index=False)


def _mission_text(mission):
    """(YAML text, file name) of a mission given as a path, a dict, YAML text or a Mission."""
    if isinstance(mission, dict):
        return _json.dumps(mission), "<dict>"
    if isinstance(mission, (bytes, _os.PathLike)) or (isinstance(mission, str) and "\n" not in mission):
        path = _os.fsdecode(mission)
        with open(path, encoding="utf-8") as f:
            return f.read(), path
    if isinstance(mission, str):
        return mission, "<string>"
    source = getattr(mission, "source_file", "")
    if source and _os.path.isfile(source):
        return _mission_text(source)
    raise TypeError("mission must be a path, a dict, YAML text or a Mission loaded from a file")


def _solve_task(text, file_name, keys, values, warm, solver, max_iterations):
    """One point (runs on a worker: plain arguments in, a plain dict out)."""
    from liftoff import _data, _trade
    if _data.land_file():  # the worker's copy of the core looks for the land polygons itself
        _trade._set_default_land_data(_data.land_file())
    return _trade.solve_point(text, file_name, keys, values, warm, solver, max_iterations)


def _objective_kg(result):
    kind = result.get("objective")
    if kind == "min_liftoff_mass":
        return result.get("liftoff_mass_kg")
    if kind == "max_payload":
        return result.get("payload_mass_kg")
    if kind == "max_final_mass":
        return (result.get("final_orbit") or {}).get("mass_kg")
    return None


class _Inline:
    """The default executor: runs each task at once, in this thread."""

    def submit(self, fn, *args):
        f = _cf.Future()
        try:
            f.set_result(fn(*args))
        except BaseException as e:  # noqa: B902 - handed to the caller through the future
            f.set_exception(e)
        return f


class _Progress:
    """progress=True: a tqdm bar (Debian's python3-tqdm; tqdm.auto draws a widget in a notebook),
    else one line per point on stderr."""

    def __init__(self, total):
        self.bar = None
        try:
            from tqdm.auto import tqdm
            self.bar = tqdm(total=total, desc="liftoff sweep", unit="point")
        except ImportError:
            self.total, self.done = total, 0

    def point(self, values, status):
        if self.bar is not None:
            self.bar.set_postfix_str("%s %s" % (values, status), refresh=False)
            self.bar.update(1)
        else:
            import sys
            self.done += 1
            print("liftoff sweep: %d/%d %s %s" % (self.done, self.total, values, status), file=sys.stderr, flush=True)

    def close(self):
        if self.bar is not None:
            self.bar.close()


def sweep(mission, grid, executor=None, solver=None, max_iterations=0, progress=False):
    """Solve `mission` at every point of `grid` (dict KEY -> list of values); one SweepPoint per
    point, in grid order (a SweepResult: a list with to_dataframe()). Bad keys or values raise
    InputError before anything is solved. progress=True shows a progress bar (tqdm) as points finish."""
    from liftoff import _data, _trade
    if _data.land_file():
        _trade._set_default_land_data(_data.land_file())
    text, file_name = _mission_text(mission)
    keys = list(grid.keys())
    lists = [[float(v) for v in grid[k]] for k in keys]
    plan = _trade.plan(text, file_name, keys, lists)
    parent = plan["parent"]
    n = plan["size"]

    def values_of(i):
        out, rest = [], i
        for vals in reversed(lists):
            out.append(vals[rest % len(vals)])
            rest //= len(vals)
        return out[::-1]

    children = [[] for _ in range(n)]
    for i, p in enumerate(parent):
        if p >= 0:
            children[p].append(i)
    raw = [None] * n
    warm_from = [None] * n

    def submit(i):
        a = parent[i]
        while a >= 0 and raw[a]["status"] not in ("optimal", "acceptable"):  # nearest solved ancestor
            a = parent[a]
        warm = raw[a]["x"] if a >= 0 else None
        warm_from[i] = a if a >= 0 else None
        return executor.submit(_solve_task, text, file_name, keys, values_of(i), warm, solver or "", int(max_iterations))

    executor = executor or _Inline()
    bar = _Progress(n) if progress else None
    try:
        pending = {submit(i): i for i in range(n) if parent[i] < 0}
        while pending:
            done, _ = _cf.wait(list(pending), return_when=_cf.FIRST_COMPLETED)
            for f in sorted(done, key=lambda f: pending[f]):
                i = pending.pop(f)
                raw[i] = f.result()
                if bar is not None:
                    bar.point(dict(zip(keys, values_of(i))), raw[i]["status"])
                for c in children[i]:
                    pending[submit(c)] = c
    finally:
        if bar is not None:
            bar.close()

    points = []
    for i, r in enumerate(raw):
        result = _json.loads(r["result_json"]) if r["result_json"] else {}
        points.append(SweepPoint(
            index=i, values=dict(zip(keys, values_of(i))), status=r["status"], start=r["start"],
            warm_from=warm_from[i] if r["start"] != "default guess" else None,
            liftoff_mass_kg=result.get("liftoff_mass_kg"), payload_mass_kg=result.get("payload_mass_kg"),
            objective_kg=_objective_kg(result), iterations=r["iterations"], total_iterations=r["total_iterations"],
            wall_time_s=r["wall_time_s"], diagnosis=r["diagnosis"], sensitivities=result.get("sensitivities", []),
            result=result, x=list(r["x"])))
    return SweepResult(points)
