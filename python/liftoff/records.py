"""Result objects: named fields (units in the names) that are still the JSON dicts.

A :class:`Record` is a ``dict`` whose keys are also attributes (``r.liftoff_mass_kg`` is
``r["liftoff_mass_kg"]``); nested dicts are Records, lists of dicts lists of Records. Being a
dict, it compares, pickles and ``json.dumps`` exactly like the result file it came from;
:meth:`Record.to_dict` gives plain dicts back.

:class:`FlightRun` (liftoff.simulate) and :class:`Optimization` (liftoff.optimize) are
dataclasses; item access (``run["summary"]``) keeps working for code written against the
former plain dicts.
"""
import dataclasses
import json

import numpy as np

from . import _display


def _wrap(value):
    if isinstance(value, Record):
        return value
    if isinstance(value, dict):
        return Record(value)
    if isinstance(value, list):
        return [_wrap(v) for v in value]
    return value


def _plain(value):
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_plain(v) for v in value]
    return value


class Record(dict):
    """A JSON object with attribute access to its fields (``record.final_orbit.inclination_deg``)."""

    def __init__(self, *args, **kwargs):
        super().__init__()
        for k, v in dict(*args, **kwargs).items():
            dict.__setitem__(self, k, _wrap(v))

    def __getattr__(self, name):
        try:
            return self[name]
        except KeyError:
            raise AttributeError("%s has no field %r (fields: %s)" % (
                type(self).__name__, name, ", ".join(sorted(map(str, self))))) from None

    def __setattr__(self, name, value):
        raise AttributeError("results are read-only; use to_dict() for a mutable copy")

    def __dir__(self):
        return sorted(set(dir(dict)) | {k for k in self if isinstance(k, str) and k.isidentifier()})

    def __reduce__(self):
        return (Record, (_plain(self),))

    def to_dict(self):
        """The plain JSON dict (nested dicts and lists; a copy)."""
        return _plain(self)

    def __repr__(self):
        text = dict.__repr__(self)
        if len(text) <= _display.MAX_REPR:
            return text
        return _display.clip("%s(%d fields: %s)" % (type(self).__name__, len(self), ", ".join(map(str, self))))

    def to_json(self, **kwargs):
        """The JSON text (as the result file, with json.dumps options)."""
        return json.dumps(self, **kwargs)


class Trajectory(Record):
    """The trajectory.csv columns as NumPy arrays (``traj.altitude_m``; NaN where the file is blank)."""

    def __reduce__(self):
        return (Trajectory, (dict(self),))

    def to_dict(self):
        return {k: np.array(v) for k, v in self.items()}

    def to_dataframe(self):
        """The trajectory as a pandas DataFrame, one row per output time, one column per CSV column."""
        return _display.dataframe({k: (list(v) if not isinstance(v, np.ndarray) else v) for k, v in self.items()})

    def __repr__(self):
        return _display.clip("Trajectory(%s: %s)" % (_display.trajectory_summary(self), ", ".join(self)))

    def _repr_html_(self):
        return "<p>Trajectory: %s</p>" % _display.trajectory_summary(self) + self.to_dataframe().head(8).to_html()


class _ItemAccess:
    """run["field"] for the dataclasses below (the API returned plain dicts before)."""

    def __getitem__(self, key):
        try:
            return getattr(self, key)
        except AttributeError:
            raise KeyError(key) from None

    def __contains__(self, key):
        return key in self.keys()

    def keys(self):
        return [f.name for f in dataclasses.fields(self)]

    def items(self):
        return [(k, getattr(self, k)) for k in self.keys()]


@dataclasses.dataclass(frozen=True)
class FlightRun(_ItemAccess):
    """A simulated flight (liftoff.simulate): ``summary`` is summary.json."""
    ok: bool
    message: str
    summary: Record
    trajectory: Trajectory

    def to_dict(self):
        """summary.json as a plain dict."""
        return self.summary.to_dict()

    def __repr__(self):
        return _display.clip("FlightRun(ok=%r, message=%r, %s, trajectory: %s)" % (
            self.ok, self.message, ", ".join("%s=%s" % kv for kv in _display.result_rows(self.summary)[1:]),
            _display.trajectory_summary(self.trajectory)))

    def _repr_html_(self):
        return ("<b>liftoff flight</b> (%s)" % ("completed" if self.ok else self.message)
                + _display.html_table(_display.result_rows(self.summary))
                + _display.html_table(_display.stage_rows(self.summary),
                                      ["stage", "propellant", "structure", "burn time", "delta-v"]))


@dataclasses.dataclass(frozen=True)
class Optimization(_ItemAccess):
    """An optimisation (liftoff.optimize): ``result`` is result.json; ``status`` is one of
    'optimal', 'acceptable', 'reflight_failed', 'infeasible', 'stagnated', 'iteration_limit',
    'failed' (docs/when-a-solve-fails.md)."""
    status: str
    result: Record
    trajectory: Trajectory

    @property
    def optimal(self):
        """True only for status 'optimal' (a failed solve is never optimal)."""
        return self.status == "optimal"

    @property
    def accepted(self):
        """True for 'optimal' and 'acceptable': a converged design whose re-flight holds (exit 0)."""
        return self.status in ("optimal", "acceptable")

    def to_dict(self):
        """result.json as a plain dict."""
        return self.result.to_dict()

    def __repr__(self):
        rows = dict(_display.result_rows(self.result))
        return _display.clip("Optimization(status=%r, mission=%r, liftoff_mass=%s, payload_mass=%s, final_orbit=%s, "
                             "solver=%s, trajectory: %s)" % (
                                 self.status, rows.get("mission"), rows.get("lift-off mass"), rows.get("payload mass"),
                                 rows.get("final orbit"), rows.get("solver"),
                                 _display.trajectory_summary(self.trajectory)))

    def _repr_html_(self):
        return ("<b>liftoff optimisation: %s</b>" % self.status
                + _display.html_table(_display.result_rows(self.result))
                + _display.html_table(_display.stage_rows(self.result),
                                      ["stage", "propellant", "structure", "burn time", "delta-v"]))
