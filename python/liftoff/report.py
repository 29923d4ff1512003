"""One self-contained page per result: ``report.html`` (``liftoff report DIR``; docs/plots.md).

    write_report(dir, out=None) -> path of the page written

DIR is a result folder of ``liftoff optimize`` (result.json + trajectory.csv, with a dispersion
in DIR/dispersion/ or DIR itself when ``liftoff dispersion`` wrote there), of ``liftoff simulate``
(summary.json), a ``liftoff dispersion`` folder (dispersion.json + impacts.csv) or a
``liftoff sweep`` folder (sweep.json + sweep.csv). The page needs no network: plotly.js
(npm plotly.js-basic-dist-min, made available by ``make setup`` and installed with the package)
and the data are inlined. Sections: the mission, status and verification; the paper's Table 3
layout; engineering checks; constraints and their prices; interactive profiles with the limit
lines, phases and events; the ground track with the IIP trace, impact points, drop zones,
keep-outs and dispersion ellipses (coastlines from the land polygons) and a zoomed panel per
drop zone; the dispersion's table and histograms; a sweep's curves and table.

Run as ``python3 -m liftoff.report DIR [--out FILE]``.
"""
import argparse
import csv
import html
import json
import math
import os
import re
import sys

import numpy as np

from . import _data
from .plot import downrange_km, read_dispersion, read_result, read_trajectory, _zones

MAX_POINTS = 700          # per trajectory series (the page stays small; the CSV has them all)
MAX_SAMPLES = 1500        # dispersion impacts drawn per object
G0 = 9.80665
COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf"]
# One colour per separated object on the maps, none of the ground track's (blue), the IIP trace's
# (orange), the drop zones' (green) or the keep-outs' (red).
OBJECT_COLOURS = ["#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"]


class ReportError(ValueError):
    """The folder holds nothing a report can be made of (exit 2)."""


# ---------------------------------------------------------------------------------------------
# Small helpers
# ---------------------------------------------------------------------------------------------
def _r(x, digits=6):
    """JSON-ready: floats rounded to `digits` significant digits, NaN/inf as None."""
    if isinstance(x, (list, tuple)):
        return [_r(v, digits) for v in x]
    if isinstance(x, np.ndarray):
        return [_r(float(v), digits) for v in x.tolist()]
    if isinstance(x, (float, np.floating)):
        x = float(x)
        if not math.isfinite(x):
            return None
        return float("%.*g" % (digits, x))
    return x


def _esc(x):
    return html.escape("" if x is None else str(x))


def _fmt(v, unit=""):
    if v is None:
        return "–"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, (int, float)):
        if isinstance(v, float) and not math.isfinite(v):
            return "–"
        a = abs(v)
        s = ("%.4g" % v) if (a != 0 and (a < 0.01 or a >= 1e6)) else ("{:,.3f}".format(v).rstrip("0").rstrip("."))
        return s + ((" " + unit) if unit else "")
    return str(v)


def _table(headers, rows, cls=""):
    h = "".join("<th>%s</th>" % _esc(x) for x in headers)
    body = []
    for row in rows:
        tds = []
        for c in row:
            if isinstance(c, tuple):  # (text, css class)
                tds.append('<td class="%s">%s</td>' % (c[1], _esc(c[0])))
            else:
                tds.append("<td>%s</td>" % _esc(c))
        body.append("<tr>%s</tr>" % "".join(tds))
    return '<table class="%s"><thead><tr>%s</tr></thead><tbody>%s</tbody></table>' % (cls, h, "".join(body))


def _stride(n, limit=MAX_POINTS):
    return max(1, int(math.ceil(n / float(limit))))


def _decimate(arr, keep=()):
    """Every k-th index (k so that at most MAX_POINTS remain), plus the last and `keep`."""
    n = len(arr)
    idx = set(range(0, n, _stride(n)))
    if n:
        idx.add(n - 1)
    idx.update(i for i in keep if 0 <= i < n)
    return np.array(sorted(idx), dtype=int)


def _fig(fid, data, layout, height=320):
    base = {"margin": {"l": 60, "r": 20, "t": 36, "b": 44}, "height": height, "hovermode": "closest",
            "legend": {"orientation": "h", "y": -0.22}, "font": {"size": 11}}
    base.update(layout)
    if isinstance(base.get("title"), dict):  # left, clear of plotly's tool bar on the right
        base["title"] = dict(base["title"], x=0.01, xanchor="left")
    return {"id": fid, "data": data, "layout": base}


# ---------------------------------------------------------------------------------------------
# Result sections
# ---------------------------------------------------------------------------------------------
def _limits(result):
    """{trajectory column: (limit in the column's unit, label)} (liftoff.plot.limits)."""
    from .plot import limits
    return limits(result)


def _header(result, kind, folder):
    status = result.get("status") or ("completed" if result.get("flight_status") == "completed" else
                                      result.get("flight_status", "–"))
    ok = status in ("optimal", "acceptable", "completed")
    mf = result.get("mission_file") or {}
    prog = result.get("program") or {}
    solver = result.get("solver") or {}
    rows = [("mission", result.get("mission", "–")), ("result", kind + ": " + folder),
            ("mission file", "%s (sha256 %s)" % (mf.get("path", "–"), (mf.get("sha256") or "–")[:16])),
            ("program", "%s %s" % (prog.get("name", "liftoff"), prog.get("version", "")))]
    if result.get("objective"):
        rows.append(("objective", result["objective"]))
    if solver:
        rows.append(("solver", "%s %s, %s, %s iterations, %s evaluations, %s s, max scaled violation %s" % (
            solver.get("name", ""), solver.get("version", ""), solver.get("transcription", ""),
            solver.get("iterations", "–"), solver.get("evaluations", "–"), _fmt(solver.get("wall_time_s")),
            _fmt(solver.get("max_scaled_violation")))))
    if result.get("status_reason"):
        rows.append(("why", result["status_reason"]))
    out = ['<div class="status %s">status: <b>%s</b></div>' % ("ok" if ok else "bad", _esc(status))]
    out.append(_table(["", ""], rows, "kv"))
    ver = result.get("verification")
    if ver:
        out.append("<h3>Verification (the optimum reflown with the reference integrator)</h3>")
        out.append(_table(["quantity", "value"], [(k.replace("_", " "), _fmt(v)) for k, v in ver.items()], "kv"))
    return "\n".join(out)


def _table3(result):
    """The paper's Table 3 layout: one column per stage, the vehicle's totals below."""
    stages = result.get("stages") or []
    if not stages:
        return ""
    names = [s.get("name", "stage %d" % (i + 1)) for i, s in enumerate(stages)]
    rows = []

    def row(label, key, unit="", f=None):
        vals = [f(s) if f else s.get(key) for s in stages]
        if any(v is not None for v in vals):
            rows.append([label] + [_fmt(v, unit) for v in vals])

    row("propellant mass", "propellant_mass_kg", "kg")
    row("structural mass", "structural_mass_kg", "kg")
    row("stage mass", None, "kg", lambda s: (s.get("propellant_mass_kg") or 0) + (s.get("structural_mass_kg") or 0)
        if s.get("propellant_mass_kg") is not None else None)
    row("burn time", "burn_time_s", "s")
    row("velocity increment", "delta_v_m_s", "m/s")
    for k in ("gravity", "drag", "pressure", "tvc", "total"):
        row("%s loss" % k, None, "m/s", lambda s, k=k: (s.get("losses_m_s") or {}).get(k))
    out = ["<h2>Table 3 layout</h2>", _table(["per stage"] + names, rows, "num")]
    fo = result.get("final_orbit") or {}
    tot = [("lift-off mass", _fmt(result.get("liftoff_mass_kg"), "kg")),
           ("payload mass", _fmt(result.get("payload_mass_kg"), "kg")),
           ("final altitude", _fmt((fo.get("altitude_m") or 0) / 1e3 if fo.get("altitude_m") is not None else None, "km")),
           ("perigee / apogee altitude", "%s / %s" % (
               _fmt(fo["perigee_altitude_m"] / 1e3 if fo.get("perigee_altitude_m") is not None else None, "km"),
               _fmt(fo["apogee_altitude_m"] / 1e3 if fo.get("apogee_altitude_m") is not None else None, "km"))),
           ("inclination", _fmt(fo.get("inclination_deg"), "deg")),
           ("Vf - Vi", _fmt(result.get("vf_minus_vi_m_s"), "m/s")),
           ("total loss", _fmt(result.get("delta_v_loss_m_s"), "m/s")),
           ("max dynamic pressure", "%s at %s" % (_fmt(result.get("max_dynamic_pressure_Pa"), "Pa"),
                                                  _fmt(result.get("max_dynamic_pressure_time_s"), "s"))),
           ("max axial acceleration", _fmt(result.get("max_axial_acceleration_m_s2") / G0
                                            if result.get("max_axial_acceleration_m_s2") else None, "g"))]
    out.append(_table(["vehicle", ""], tot, "kv"))
    phases = result.get("phases") or []
    if phases:
        out.append("<h3>Phases</h3>")
        out.append(_table(["phase", "start [s]", "end [s]", "duration [s]", "ideal Δv [m/s]", "pitch at end [deg]"],
                          [(p.get("name"), _fmt(p.get("start_s")), _fmt(p.get("end_s")), _fmt(p.get("duration_s")),
                            _fmt(p.get("ideal_delta_v_m_s")), _fmt(p.get("pitch_end_deg"))) for p in phases], "num"))
    return "\n".join(out)


def _checks(result):
    out = []
    chk = result.get("engineering_checks") or []
    if chk:
        out.append("<h2>Engineering checks</h2>")
        rows = []
        for c in chk:
            rng = "%s – %s" % (_fmt(c.get("typical_min")), _fmt(c.get("typical_max")))
            rows.append((c.get("name"), _fmt(c.get("value"), c.get("unit") if c.get("unit") not in (None, "-") else ""),
                         rng, ("flagged", "bad") if c.get("flagged") else ("ok", "ok"), c.get("basis", "")))
        out.append(_table(["check", "value", "typical range", "", "basis"], rows))
    cons = result.get("constraints") or []
    if cons:
        out.append("<h2>Constraints</h2>")
        out.append(_table(["constraint", "value", "lower", "upper", "holds", "reflown"],
                          [(c.get("name"), _fmt(c.get("value")), _fmt(c.get("lower")), _fmt(c.get("upper")),
                            ("yes", "ok") if c.get("satisfied") else ("no", "bad"),
                            _fmt(c.get("reflown_value"))) for c in cons], "num"))
    sens = result.get("sensitivities") or []
    if sens:
        out.append("<h2>Prices of the constraints</h2><p>What the objective gains per unit of each bound "
                   "(the multipliers, in engineering units).</p>")
        out.append(_table(["constraint", "kind", "bound", "price"],
                          [(s.get("constraint"), s.get("kind", ""), _fmt(s.get("bound"), s.get("bound_unit", "")),
                            _fmt(s.get("derivative"), s.get("unit", ""))) for s in sens], "num"))
    return "\n".join(out)


def _event_shapes(result, phases=True):
    shapes, ann = [], []
    for k, ph in enumerate(result.get("phases", []) or []):
        s, e = ph.get("start_s"), ph.get("end_s")
        if phases and s is not None and e is not None and k % 2 == 1:
            shapes.append({"type": "rect", "xref": "x", "yref": "paper", "x0": s, "x1": e, "y0": 0, "y1": 1,
                           "fillcolor": "rgba(0,0,0,0.05)", "line": {"width": 0}, "layer": "below"})
    for e in result.get("events", []) or []:
        if "time_s" not in e:
            continue
        shapes.append({"type": "line", "xref": "x", "yref": "paper", "x0": e["time_s"], "x1": e["time_s"],
                       "y0": 0, "y1": 1, "line": {"color": "#888", "width": 1, "dash": "dot"}})
        ann.append({"x": e["time_s"], "y": 1, "xref": "x", "yref": "paper", "text": "%s %s" % (
            e.get("object", ""), e.get("event", "")), "showarrow": False, "textangle": -90, "xanchor": "right",
            "yanchor": "top", "font": {"size": 9, "color": "#555"}})
    return shapes, ann


def _profiles(traj, result):
    t = traj["time_s"]
    keep = []
    for e in result.get("events", []) or []:
        if "time_s" in e and len(t):
            keep.append(int(np.argmin(np.abs(t - e["time_s"]))))
    idx = _decimate(t, keep)
    limits = _limits(result)
    if "dynamic_pressure_Pa" in traj and "alpha_deg" in traj:
        traj = dict(traj)
        traj["q_alpha"] = traj["dynamic_pressure_Pa"] * np.abs(traj["alpha_deg"])
    panels = [
        ("altitude", "Altitude [km]", [("altitude_m", 1e-3, "altitude")]),
        ("speed", "Speed [km/s]", [("inertial_speed_m_s", 1e-3, "inertial"), ("relative_speed_m_s", 1e-3, "relative")]),
        ("q", "Dynamic pressure [kPa]", [("dynamic_pressure_Pa", 1e-3, "q")]),
        ("qalpha", "q·|alpha| [kPa deg]", [("q_alpha", 1e-3, "q-alpha")]),
        ("axial", "Axial acceleration [g]", [("axial_acceleration_m_s2", 1 / G0, "axial")]),
        ("mass", "Mass [t]", [("mass_kg", 1e-3, "mass")]),
        ("pitch", "Pitch / alpha [deg]", [("pitch_deg", 1.0, "pitch"), ("alpha_deg", 1.0, "alpha")]),
        ("fpa", "Flight-path angle [deg]", [("flight_path_angle_deg", 1.0, "inertial"),
                                            ("relative_flight_path_angle_deg", 1.0, "relative")]),
        ("mach", "Mach number", [("mach", 1.0, "Mach")]),
    ]
    shapes, ann = _event_shapes(result)
    figs = []
    tx = _r(t[idx])
    for key, title, series in panels:
        data = []
        for k, (col, scale, label) in enumerate(series):
            if col in traj:
                data.append({"type": "scatter", "mode": "lines", "x": tx, "y": _r(traj[col][idx] * scale, 5),
                             "name": label, "line": {"color": COLOURS[k], "width": 1.6}})
        if not data:
            continue
        sh = list(shapes)
        for col, scale, _label in series:
            if col in limits:
                v, lab = limits[col]
                sh.append({"type": "line", "xref": "paper", "yref": "y", "x0": 0, "x1": 1, "y0": v * scale,
                           "y1": v * scale, "line": {"color": "#d62728", "width": 1.5, "dash": "dash"}})
                data.append({"type": "scatter", "mode": "lines", "x": [None], "y": [None], "name": lab,
                             "line": {"color": "#d62728", "dash": "dash"}})
        figs.append(_fig("profile-" + key, data, {"title": {"text": title}, "shapes": sh, "annotations": ann,
                                                   "xaxis": {"title": {"text": "time [s]"}}, "showlegend": len(data) > 1},
                         height=300))
    return figs


# ---------------------------------------------------------------------------------------------
# Map
# ---------------------------------------------------------------------------------------------
def _unwrap(lon, ref):
    return (np.asarray(lon, dtype=float) - ref + 180.0) % 360.0 + ref - 180.0


def _coastline_trace(extent, ref):
    land = _data.land_file()
    if not land:
        return None
    x0, x1, y0, y1 = extent
    xs, ys = [], []
    for ring in _data.read_land(land):
        if len(ring) < 2:
            continue
        rx = _unwrap(ring[:, 0], ref)
        ry = ring[:, 1]
        inside = (rx >= x0) & (rx <= x1) & (ry >= y0) & (ry <= y1)
        if not inside.any():
            continue
        seg_x, seg_y = [], []
        prev = None
        for i in range(len(rx)):
            if inside[i] and not (prev is not None and abs(rx[i] - rx[prev]) > 180):
                seg_x.append(rx[i])
                seg_y.append(ry[i])
                prev = i
            else:
                if len(seg_x) > 1:
                    xs += seg_x + [None]
                    ys += seg_y + [None]
                seg_x, seg_y, prev = [], [], None
        if len(seg_x) > 1:
            xs += seg_x + [None]
            ys += seg_y + [None]
    return {"type": "scatter", "mode": "lines", "x": _r(xs, 6), "y": _r(ys, 6), "name": "coastline",
            "line": {"color": "#8a7f68", "width": 0.8}, "hoverinfo": "skip"}


def _extent(lons, lats, pad=0.08, min_span=1.0):
    x0, x1, y0, y1 = np.nanmin(lons), np.nanmax(lons), np.nanmin(lats), np.nanmax(lats)
    w, h = max(x1 - x0, min_span), max(y1 - y0, min_span)
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    return (cx - w * (0.5 + pad), cx + w * (0.5 + pad), cy - h * (0.5 + pad), cy + h * (0.5 + pad))


def _map_layout(extent, title, height=560):
    x0, x1, y0, y1 = extent
    coslat = max(0.2, math.cos(math.radians((y0 + y1) / 2)))
    return {"title": {"text": title}, "xaxis": {"title": {"text": "longitude [deg]"}, "range": [x0, x1]},
            "yaxis": {"title": {"text": "latitude [deg]"}, "range": [y0, y1], "scaleanchor": "x",
                      "scaleratio": 1 / coslat},
            "plot_bgcolor": "#eef4fa"}


def _map(traj, result, disp, samples):
    lat, lon = traj["latitude_deg"], traj["longitude_deg"]
    ref = float(lon[0]) if len(lon) else 0.0
    lon = _unwrap(lon, ref)
    ilat = traj.get("iip_latitude_deg", np.full_like(lat, np.nan))
    ilon = _unwrap(traj.get("iip_longitude_deg", np.full_like(lat, np.nan)), ref)
    t = traj["time_s"]
    idx = _decimate(t)
    zones = _zones(result, disp)
    impacts = result.get("impact_points", []) or []
    # The first view: ground track, impact points and zones (the IIP trace of an upper stage may
    # run round the globe; zoom out, or double-click, to see all of it).
    all_lon = [lon] + [_unwrap([p["longitude_deg"]], ref) for p in impacts]
    all_lat = [lat] + [[p["latitude_deg"]] for p in impacts]
    for _n, _k, ring in zones:
        all_lat.append([v[0] for v in ring])
        all_lon.append(_unwrap([v[1] for v in ring], ref))
    extent = _extent(np.concatenate([np.asarray(a, float) for a in all_lon]),
                     np.concatenate([np.asarray(a, float) for a in all_lat]))
    data = []
    coast = _coastline_trace((extent[0] - 2, extent[1] + 2, extent[2] - 2, extent[3] + 2), ref)
    if coast:
        data.append(coast)
    colour_of = {}

    def colour(obj):
        if obj not in colour_of:
            colour_of[obj] = OBJECT_COLOURS[len(colour_of) % len(OBJECT_COLOURS)]
        return colour_of[obj]

    for n, kind, ring in zones:
        la = [v[0] for v in ring] + [ring[0][0]]
        lo = _unwrap([v[1] for v in ring] + [ring[0][1]], ref)
        keep = kind == "keep-out"
        data.append({"type": "scatter", "mode": "lines", "x": _r(lo), "y": _r(la), "name": n, "fill": "toself",
                     "fillcolor": "rgba(214,39,40,0.10)" if keep else "rgba(44,160,44,0.12)",
                     "line": {"color": "#d62728" if keep else "#2ca02c", "width": 1.2}})
    data.append({"type": "scatter", "mode": "lines", "x": _r(lon[idx]), "y": _r(lat[idx]), "name": "ground track",
                 "line": {"color": COLOURS[0], "width": 2.2}, "text": ["T+%.0f s" % v for v in t[idx]],
                 "hovertemplate": "%{text}<br>%{y:.3f}°, %{x:.3f}°<extra>ground track</extra>"})
    fin = np.isfinite(ilat[idx]) & np.isfinite(ilon[idx])
    data.append({"type": "scatter", "mode": "lines", "x": _r(np.where(fin, ilon[idx], np.nan)),
                 "y": _r(np.where(fin, ilat[idx], np.nan)), "name": "IIP trace", "connectgaps": False,
                 "line": {"color": "#ff7f0e", "width": 1.4, "dash": "dash"}, "text": ["T+%.0f s" % v for v in t[idx]],
                 "hovertemplate": "%{text}<br>IIP %{y:.3f}°, %{x:.3f}°<extra></extra>"})
    # Time marks every 50 s (100 s for long flights) on the ground track, and the insertion point.
    step = 50.0 if (t[-1] if len(t) else 0) < 800 else 100.0
    mt = np.arange(step, t[-1] if len(t) else 0, step)
    if mt.size:
        order = np.argsort(t, kind="stable")
        data.append({"type": "scatter", "mode": "markers+text", "x": _r(np.interp(mt, t[order], lon[order])),
                     "y": _r(np.interp(mt, t[order], lat[order])), "text": ["T+%.0f" % v for v in mt],
                     "textposition": "top left", "name": "time marks",
                     "marker": {"color": COLOURS[0], "size": 5}, "textfont": {"size": 9}})
    if len(t):
        data.append({"type": "scatter", "mode": "markers", "x": [_r(float(lon[-1]))], "y": [_r(float(lat[-1]))],
                     "name": "insertion (T+%.0f s)" % t[-1], "marker": {"symbol": "star", "size": 13, "color": "#111"}})
    for obj, (sla, slo) in samples.items():
        k = _stride(len(sla), MAX_SAMPLES)
        data.append({"type": "scatter", "mode": "markers", "x": _r(_unwrap(slo[::k], ref), 6), "y": _r(sla[::k], 6),
                     "name": "%s impacts (%d)" % (obj, len(sla)), "marker": {"size": 3, "color": colour(obj),
                                                                           "opacity": 0.45}})
    for o in (disp or {}).get("objects", []) or []:
        ring = (o.get("ellipse") or {}).get("outline_lat_lon_deg") or []
        if ring:
            data.append({"type": "scatter", "mode": "lines", "x": _r(_unwrap([v[1] for v in ring], ref)),
                         "y": _r([v[0] for v in ring]), "name": "%s %g%% ellipse" % (
                             o["object"], 100 * (o["ellipse"].get("probability") or 0)),
                         "line": {"color": colour(o["object"]), "width": 1.2}})
    for p in impacts:
        data.append({"type": "scatter", "mode": "markers", "x": [_r(float(_unwrap([p["longitude_deg"]], ref)[0]))],
                     "y": [_r(p["latitude_deg"])], "name": "%s impact" % p.get("object", ""),
                     "marker": {"symbol": "x", "size": 10, "color": colour(p.get("object", ""))}})
    figs = [_fig("map", data, _map_layout(extent, "Ground track, IIP trace and impact points"), height=620)]
    # A zoomed panel per drop zone (with its object's ellipse and impacts).
    zi = 0
    for n, kind, ring in zones:
        if kind == "keep-out":
            continue
        obj = n.replace("drop zone of ", "")
        la = np.array([v[0] for v in ring])
        lo = _unwrap([v[1] for v in ring], ref)
        sub = [d for d in data if d.get("name") in (n,) or d.get("name", "").startswith(obj + " ")]
        ex_lo, ex_la = [lo], [la]
        for d in sub:
            xs = [v for v in d["x"] if v is not None]
            ys = [v for v in d["y"] if v is not None]
            if xs and d.get("mode") == "lines":
                ex_lo.append(xs)
                ex_la.append(ys)
        ext = _extent(np.concatenate([np.asarray(a, float) for a in ex_lo]),
                      np.concatenate([np.asarray(a, float) for a in ex_la]), pad=0.15, min_span=0.3)
        zc = _coastline_trace((ext[0] - 1, ext[1] + 1, ext[2] - 1, ext[3] + 1), ref)
        figs.append(_fig("zone-%d" % zi, ([zc] if zc else []) + sub, _map_layout(ext, n), height=420))
        zi += 1
    return figs, bool(coast)


# ---------------------------------------------------------------------------------------------
# Dispersion
# ---------------------------------------------------------------------------------------------
def _impact_map(disp, samples):
    """One zoomed map per dispersed object (no trajectory): zone, samples, ellipse, nominal point."""
    figs = []
    for k, o in enumerate(disp.get("objects", []) or []):
        obj = o.get("object")
        if obj not in samples:
            continue
        la, lo = samples[obj]
        ref = float(np.mean(lo))
        c = OBJECT_COLOURS[k % len(OBJECT_COLOURS)]
        data = []
        xs, ys = [_unwrap(lo, ref)], [la]
        for ring in o.get("zone_lat_lon_deg", []) or []:
            zx = _unwrap([v[1] for v in ring] + [ring[0][1]], ref)
            zy = [v[0] for v in ring] + [ring[0][0]]
            xs.append(zx)
            ys.append(zy)
            data.append({"type": "scatter", "mode": "lines", "x": _r(zx), "y": _r(zy), "name": "drop zone of %s" % obj,
                         "fill": "toself", "fillcolor": "rgba(44,160,44,0.12)", "line": {"color": "#2ca02c"}})
        kk = _stride(len(la), MAX_SAMPLES)
        data.append({"type": "scatter", "mode": "markers", "x": _r(_unwrap(lo[::kk], ref)), "y": _r(la[::kk]),
                     "name": "%d impacts" % len(la), "marker": {"size": 3, "color": c, "opacity": 0.5}})
        ell = (o.get("ellipse") or {}).get("outline_lat_lon_deg") or []
        if ell:
            data.append({"type": "scatter", "mode": "lines", "x": _r(_unwrap([v[1] for v in ell], ref)),
                         "y": _r([v[0] for v in ell]), "name": "%g%% ellipse" % (100 * (o["ellipse"].get("probability") or 0)),
                         "line": {"color": "#111", "width": 1.2}})
        nom = o.get("nominal") or {}
        if "latitude_deg" in nom:
            data.append({"type": "scatter", "mode": "markers", "x": [_r(float(_unwrap([nom["longitude_deg"]], ref)[0]))],
                         "y": [_r(nom["latitude_deg"])], "name": "nominal impact",
                         "marker": {"symbol": "x", "size": 10, "color": "#d62728"}})
        ext = _extent(np.concatenate([np.asarray(a, float) for a in xs]), np.concatenate([np.asarray(a, float) for a in ys]),
                      pad=0.15, min_span=0.3)
        coast = _coastline_trace((ext[0] - 1, ext[1] + 1, ext[2] - 1, ext[3] + 1), ref)
        figs.append(_fig("impacts-%d" % k, ([coast] if coast else []) + data, _map_layout(ext, "%s impacts" % obj),
                         height=420))
    return figs


def _dispersion(disp, samples):
    out = ["<h2>Dispersion</h2><p>%s dispersed flights (seed %s), %s failed.</p>" % (
        _esc(disp.get("samples")), _esc(disp.get("seed")), _esc(disp.get("failed_flights", 0)))]
    rows = []
    for o in disp.get("objects", []) or []:
        e = o.get("ellipse") or {}
        rows.append((o.get("object"), _fmt(o.get("impacting_samples")),
                     "%s × %s km (%g%%)" % (_fmt(e.get("semi_major_km")), _fmt(e.get("semi_minor_km")),
                                            100 * (e.get("probability") or 0)),
                     _fmt(e.get("major_axis_azimuth_deg"), "deg"),
                     _fmt(o.get("probability_outside_zone")), _fmt(o.get("probability_on_land")),
                     o.get("impact_model", "")))
    out.append(_table(["object", "impacts", "ellipse semi-axes", "major-axis azimuth", "P(outside zone)",
                       "P(on land)", "impact model"], rows, "num"))
    nrs = disp.get("nominal_range_safety") or []
    if nrs:
        out.append("<h3>Nominal range safety</h3>")
        out.append(_table(["check", "holds", "min margin", "at"],
                          [(c.get("check"), ("yes", "ok") if c.get("holds") else ("no", "bad"),
                            _fmt(c.get("min_margin_m"), "m"), _fmt(c.get("time_s"), "s")) for c in nrs], "num"))
    figs = []
    for k, o in enumerate(disp.get("objects", []) or []):
        obj = o.get("object")
        if obj not in samples:
            continue
        la, lo = samples[obj]
        m = o.get("nominal") or o.get("mean") or {"latitude_deg": float(np.mean(la)), "longitude_deg": float(np.mean(lo))}
        north = (la - m["latitude_deg"]) * 111.195
        east = (_unwrap(lo, m["longitude_deg"]) - m["longitude_deg"]) * 111.195 * math.cos(math.radians(m["latitude_deg"]))
        data = []
        for j, (vals, label) in enumerate(((north, "north of nominal [km]"), (east, "east of nominal [km]"))):
            counts, edges = np.histogram(vals, bins=min(40, max(5, int(len(vals) ** 0.5))))
            data.append({"type": "bar", "x": _r((edges[:-1] + edges[1:]) / 2, 5), "y": counts.tolist(),
                         "width": float(edges[1] - edges[0]), "name": label, "opacity": 0.7,
                         "marker": {"color": COLOURS[j]}})
        figs.append(_fig("hist-%d" % k, data, {"title": {"text": "%s impacts about the nominal point" % obj},
                                               "barmode": "overlay", "xaxis": {"title": {"text": "km"}},
                                               "yaxis": {"title": {"text": "flights"}}}, height=300))
    return "\n".join(out), figs


# ---------------------------------------------------------------------------------------------
# Sweep
# ---------------------------------------------------------------------------------------------
def _sweep(folder):
    with open(os.path.join(folder, "sweep.json")) as f:
        meta = json.load(f)
    rows = []
    p = os.path.join(folder, "sweep.csv")
    if os.path.exists(p):
        with open(p, newline="") as f:
            rows = list(csv.DictReader(f))
    keys = [k["key"] for k in meta.get("keys", [])]
    out = ["<h2>Sweep</h2><p>Mission %s; %s of %s points solved; %s.</p>" % (
        _esc(meta.get("mission")), _esc(meta.get("points_solved")), _esc(len(rows)), _esc(meta.get("order", "")))]
    cols = [c for c in (rows[0].keys() if rows else []) if c not in ("folder", "binding_constraints", "diagnosis")]
    out.append(_table(cols, [[(r[c], "bad" if c == "status" and r[c] not in ("optimal", "acceptable") else "")
                               for c in cols] for r in rows], "num"))

    def num(v):
        try:
            return float(v)
        except (TypeError, ValueError):
            return None

    figs = []
    if keys and rows:
        x = keys[0]
        groups = {}
        for r in rows:
            g = tuple(r.get(k) for k in keys[1:])
            groups.setdefault(g, []).append(r)
        for j, (col, title) in enumerate((("objective_kg", "objective [kg]"), ("liftoff_mass_kg", "lift-off mass [kg]"),
                                          ("iterations", "iterations"))):
            data = []
            for k, (g, rs) in enumerate(groups.items()):
                ok = [r for r in rs if r.get("status") in ("optimal", "acceptable")]
                bad = [r for r in rs if r.get("status") not in ("optimal", "acceptable")]
                label = ", ".join("%s=%s" % (kk, vv) for kk, vv in zip(keys[1:], g)) or col
                data.append({"type": "scatter", "mode": "lines+markers", "x": [num(r[x]) for r in ok],
                             "y": [num(r.get(col)) for r in ok], "name": label,
                             "line": {"color": COLOURS[k % len(COLOURS)]}})
                if bad:
                    data.append({"type": "scatter", "mode": "markers", "x": [num(r[x]) for r in bad],
                                 "y": [num(r.get(col)) for r in bad], "name": "not converged",
                                 "marker": {"symbol": "x", "color": "#d62728", "size": 10}})
            figs.append(_fig("sweep-%d" % j, data, {"title": {"text": title}, "xaxis": {"title": {"text": x}}}))
    return "\n".join(out), figs


# ---------------------------------------------------------------------------------------------
# The page
# ---------------------------------------------------------------------------------------------
CSS = """
body{font-family:system-ui,-apple-system,Segoe UI,Helvetica,Arial,sans-serif;margin:0 auto;max-width:1200px;
padding:0 18px 40px;color:#222;font-size:14px}
h1{font-size:22px;margin:18px 0 6px}h2{font-size:17px;margin:26px 0 8px;border-bottom:1px solid #ddd}
h3{font-size:14px;margin:14px 0 6px}table{border-collapse:collapse;margin:6px 0 12px;font-size:13px}
td,th{border:1px solid #ddd;padding:3px 8px;text-align:left;vertical-align:top}th{background:#f4f4f4}
table.num td{font-variant-numeric:tabular-nums}td.bad{color:#b00;font-weight:bold}td.ok{color:#070}
.status{font-size:16px;margin:8px 0;padding:6px 10px;border-radius:4px;display:inline-block}
.status.ok{background:#e5f5e5}.status.bad{background:#fde8e8}.grid{display:grid;
grid-template-columns:repeat(auto-fill,minmax(360px,1fr));gap:8px}.chart{min-height:260px}
.note{color:#666;font-size:12px}nav a{margin-right:12px}
"""


def _page(title, sections, figs, notes):
    js = _data.find(_data.PLOTLY_FILE)
    if not js:
        raise ReportError("plotly.js not found (%s): run make setup (npm plotly.js-basic-dist-min into "
                          "third_party_data/) or reinstall liftoff" % ", ".join(_data.candidates(_data.PLOTLY_FILE)))
    with open(js, encoding="utf-8") as f:
        plotly = f.read()
    payload = json.dumps(figs, separators=(",", ":"), allow_nan=False).replace("</", "<\\/")
    body = "\n".join(sections)
    return """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><meta name="viewport" content="width=device-width,initial-scale=1">
<title>%s</title><style>%s</style>
<script>%s</script></head><body>
<h1>%s</h1>
%s
<p class="note">%s</p>
<script type="application/json" id="liftoff-figures">%s</script>
<script>
(function(){
  var figs = JSON.parse(document.getElementById('liftoff-figures').textContent);
  var cfg = {responsive: true, displaylogo: false};
  figs.forEach(function(f){
    var el = document.getElementById(f.id);
    if (el) Plotly.newPlot(el, f.data, f.layout, cfg);
  });
  document.body.setAttribute('data-liftoff-charts', String(figs.length));
})();
</script>
</body></html>
""" % (_esc(title), CSS, plotly.replace("</script", "<\\/script"), _esc(title), body, _esc(" ".join(notes)), payload)


def _divs(figs, cls="chart"):
    return "\n".join('<div id="%s" class="%s"></div>' % (f["id"], cls) for f in figs)


def build_report(folder):
    """(title, html) of the report of `folder`; raises ReportError when there is nothing to report."""
    folder = os.fspath(folder)
    if not os.path.isdir(folder):
        raise ReportError("%s: no such directory" % folder)
    sections, figs, notes = [], [], ["Made by liftoff report from %s." % os.path.abspath(folder)]
    if os.path.exists(os.path.join(folder, "sweep.json")):
        body, f = _sweep(folder)
        sections += ['<div class="grid">%s</div>' % _divs(f), body]
        return "liftoff sweep report", _page("Sweep: %s" % os.path.basename(os.path.abspath(folder)), sections, f, notes)
    sub = os.path.join(folder, "simultaneous")
    if os.path.exists(os.path.join(folder, "compare.json")) and os.path.isdir(sub):
        notes.append("A compare folder: the report shows its simultaneous result (%s)." % sub)
        folder = sub
    result = read_result(folder)
    disp, samples = read_dispersion(folder)
    has_traj = os.path.exists(os.path.join(folder, "trajectory.csv"))
    if not result and not disp:
        raise ReportError("%s: nothing to report (no result.json, summary.json, dispersion.json or sweep.json)" % folder)
    if not result and disp:  # a dispersion folder on its own
        result = {"mission": disp.get("mission", "")}
    kind = "optimize" if "status" in result else ("simulate" if "flight_status" in result else "dispersion")
    title = result.get("mission") or os.path.basename(os.path.abspath(folder))
    sections.append('<nav><a href="#tables">tables</a><a href="#checks">checks</a><a href="#profiles">profiles</a>'
                    '<a href="#map-section">map</a>%s</nav>' % ('<a href="#dispersion">dispersion</a>' if disp else ""))
    sections.append(_header(result, kind, os.path.abspath(folder)))
    sections.append('<div id="tables">%s</div>' % _table3(result))
    sections.append('<div id="checks">%s</div>' % _checks(result))
    if has_traj:
        traj = read_trajectory(os.path.join(folder, "trajectory.csv"))
        pf = _profiles(traj, result)
        figs += pf
        sections.append('<h2 id="profiles">Profiles</h2><p class="note">Dashed red: the mission\'s limits; dotted: '
                        'events; shaded: every other phase. Drag to zoom, double-click to reset.</p>'
                        '<div class="grid">%s</div>' % _divs(pf))
        mf, coast = _map(traj, result, disp, samples)
        figs += mf
        if not coast:
            notes.append("Coastlines not available (land-50m.geojson not found: make setup).")
        sections.append('<h2 id="map-section">Ground track and range safety</h2>%s<div class="grid">%s</div>' % (
            _divs(mf[:1]), _divs(mf[1:])))
    elif disp:  # a dispersion folder on its own: its impacts, zones and ellipses on a map
        mf = _impact_map(disp, samples)
        figs += mf
        sections.append('<h2 id="map-section">Impacts</h2><div class="grid">%s</div>' % _divs(mf))
    if disp:
        body, hf = _dispersion(disp, samples)
        figs += hf
        sections.append('<div id="dispersion">%s<div class="grid">%s</div></div>' % (body, _divs(hf)))
    return title, _page(title, sections, figs, notes)


def write_report(folder, out=None):
    """Write the report of `folder` to `out` (default FOLDER/report.html); returns the path."""
    _title, page = build_report(folder)
    out = os.fspath(out) if out else os.path.join(os.fspath(folder), "report.html")
    with open(out, "w", encoding="utf-8") as f:
        f.write(page)
    return out


def main(argv=None):
    """Command line: python3 -m liftoff.report DIR [--out FILE]."""
    ap = argparse.ArgumentParser(prog="liftoff report", description="Write the report.html of a liftoff folder.")
    ap.add_argument("dir")
    ap.add_argument("--out", help="the page to write (default: DIR/report.html)")
    ap.add_argument("--print-as", help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    try:
        path = write_report(a.dir, a.out)
    except (ReportError, OSError, ValueError, KeyError) as exc:
        print("error: %s" % exc, file=sys.stderr)
        return 2
    print(a.print_as or path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
