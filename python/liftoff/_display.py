"""Short text and HTML forms of the result objects for the console and notebooks, and their
pandas DataFrames (docs/python.md, "In a notebook"). repr() stays under 2,000 characters."""
import html

MAX_REPR = 2000


def _num(v, unit=""):
    if v is None:
        return "–"
    if isinstance(v, float):
        s = "%.6g" % v
    else:
        s = str(v)
    return s + (" " + unit if unit else "")


def clip(text, limit=MAX_REPR):
    return text if len(text) <= limit else text[:limit - 5] + " ...>"


def html_table(rows, header=None):
    out = ['<table style="border-collapse:collapse">']
    if header:
        out.append("<tr>%s</tr>" % "".join('<th style="text-align:left;padding:1px 8px">%s</th>' % html.escape(str(h))
                                           for h in header))
    for r in rows:
        out.append("<tr>%s</tr>" % "".join('<td style="text-align:left;padding:1px 8px">%s</td>' % html.escape(str(c))
                                           for c in r))
    out.append("</table>")
    return "".join(out)


def trajectory_summary(traj):
    """'612 rows x 42 columns, t 0-524.9 s'"""
    try:
        n = len(traj["time_s"])
        return "%d rows x %d columns, t %.1f-%.1f s" % (n, len(traj), float(traj["time_s"][0]), float(traj["time_s"][-1]))
    except (KeyError, IndexError, TypeError):
        return "%d columns" % len(traj)


def result_rows(result):
    """(label, value) rows of a result.json / summary.json for the short forms."""
    fo = result.get("final_orbit") or {}
    solver = result.get("solver") or {}
    rows = [("mission", result.get("mission")), ("status", result.get("status") or result.get("flight_status")),
            ("lift-off mass", _num(result.get("liftoff_mass_kg"), "kg")),
            ("payload mass", _num(result.get("payload_mass_kg"), "kg"))]
    if fo:
        rows.append(("final orbit", "%s km x %s km, i %s deg" % (
            _num((fo.get("perigee_altitude_m") or 0) / 1e3), _num((fo.get("apogee_altitude_m") or 0) / 1e3),
            _num(fo.get("inclination_deg")))))
    if solver:
        rows.append(("solver", "%s, %s iterations, %s s" % (solver.get("name"), solver.get("iterations"),
                                                           _num(solver.get("wall_time_s")))))
    return [(k, v) for k, v in rows if v is not None]


def stage_rows(result):
    return [(s.get("name"), _num(s.get("propellant_mass_kg"), "kg"), _num(s.get("structural_mass_kg"), "kg"),
             _num(s.get("burn_time_s"), "s"), _num(s.get("delta_v_m_s"), "m/s")) for s in result.get("stages") or []]


def dataframe(columns):
    """A pandas DataFrame of {column: sequence} (Debian's python3-pandas)."""
    try:
        import pandas as pd
    except ImportError as exc:  # pragma: no cover - pandas is in the Makefile's PACKAGES
        raise ImportError("to_dataframe() needs pandas (apt-get install python3-pandas)") from exc
    return pd.DataFrame(columns)
