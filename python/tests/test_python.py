"""Tests of the Python module (run by CTest as python.pytest; see python/CMakeLists.txt).

Needs PYTHONPATH=<build>/python and LIFTOFF_SOURCE_DIR=<source tree>."""
import json
import math
import os
import warnings
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import liftoff
import liftoff.kml
import liftoff.plot

SOURCE = os.environ.get("LIFTOFF_SOURCE_DIR", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
REFERENCE = os.path.join(SOURCE, "cases", "kslv2-reference.yaml")
KML = "{http://www.opengis.net/kml/2.2}"


@pytest.fixture(scope="module")
def reference_dir(tmp_path_factory):
    """A simulate result directory of the reference flight (trajectory.csv + summary.json)."""
    d = tmp_path_factory.mktemp("ref")
    run = liftoff.simulate(REFERENCE, out=str(d))
    assert run["ok"], run["message"]
    return str(d)


def test_import_and_docstrings():
    for name in liftoff.__all__:
        obj = getattr(liftoff, name)
        assert obj.__doc__ and obj.__doc__.strip(), name
    assert issubclass(liftoff.InputError, ValueError)
    assert liftoff.plot.plot_result.__doc__ and liftoff.kml.write_kml.__doc__


def test_atmosphere_sea_level():
    a = liftoff.atmosphere(0.0)
    assert a["temperature_K"] == pytest.approx(288.15, abs=1e-9)
    assert a["pressure_Pa"] == pytest.approx(101325.0, abs=1e-6)
    assert a["density_kg_m3"] == pytest.approx(1.225, rel=1e-4)


def test_simulate_reference():
    run = liftoff.simulate(REFERENCE)
    traj, summary = run["trajectory"], run["summary"]
    assert run["ok"]
    n = len(traj["time_s"])
    assert n > 10
    for name, col in traj.items():
        assert isinstance(col, np.ndarray), name
        assert len(col) == n, name
    assert traj["time_s"][-1] == pytest.approx(summary["final_orbit"]["time_s"], abs=1e-5)
    assert np.all(np.diff(traj["time_s"]) >= 0)
    # Mission object, the same flight.
    m = liftoff.load_mission(REFERENCE)
    assert m.name == summary["mission"]
    assert liftoff.simulate(m)["summary"]["final_orbit"]["time_s"] == summary["final_orbit"]["time_s"]


def test_bad_mission_text_raises_input_error():
    with pytest.raises(liftoff.InputError) as e:
        liftoff.parse_mission("name: [unclosed", "bad-mission.yaml")
    assert "bad-mission.yaml" in str(e.value)
    with pytest.raises(liftoff.InputError) as e:
        liftoff.parse_mission("name: x\nvehicle: 3\n", "bad-mission.yaml")
    assert "bad-mission.yaml" in str(e.value)


def test_missing_file_raises_input_error(tmp_path):
    missing = str(tmp_path / "no-such-mission.yaml")
    with pytest.raises(liftoff.InputError) as e:
        liftoff.load_mission(missing)
    assert "no-such-mission.yaml" in str(e.value)
    with pytest.raises(ValueError):  # InputError is a ValueError
        liftoff.simulate(missing)


def test_plain_functions():
    r = [6378137.0 + 100e3, 0.0, 0.0]
    el = liftoff.elements(r, [0.0, 7800.0, 0.0])
    assert el["inclination_deg"] == pytest.approx(0.0, abs=1e-9)
    assert el["semi_major_axis_m"] > 6.4e6
    assert liftoff.iip(r, [0.0, 7900.0, 0.0]) is None  # orbital: no impact
    p = liftoff.iip(r, [0.0, 1000.0, 1000.0])
    assert p is not None and p["time_to_impact_s"] > 0
    g = liftoff.geodetic([6378137.0, 0.0, 0.0])
    assert g["latitude_deg"] == pytest.approx(0.0, abs=1e-9) and g["altitude_m"] == pytest.approx(0.0, abs=1e-6)
    s = liftoff.optimal_staging([{"exhaust_velocity_m_s": 3000.0, "structural_fraction": 0.1}] * 2, 8000.0, 1000.0)
    assert len(s["stages"]) == 2 and s["liftoff_mass_kg"] > 1000.0
    assert sum(st["delta_v_m_s"] for st in s["stages"]) == pytest.approx(8000.0, rel=1e-9)


def test_plot_result_files_and_data(reference_dir, tmp_path):
    out = str(tmp_path / "plots")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # coastline data may be missing here
        files = liftoff.plot.plot_result(reference_dir, out, formats=("png", "svg"))
    for stem in ("profiles", "altitude_downrange", "map"):
        for ext in ("png", "svg"):
            p = os.path.join(out, "%s.%s" % (stem, ext))
            assert p in files
            assert os.path.getsize(p) > 1000, p
    with open(os.path.join(out, "map.png"), "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    # The plotted IIP trace is the result's (NaN while orbital), the impact points the json's.
    traj = liftoff.plot.read_trajectory(os.path.join(reference_dir, "trajectory.csv"))
    m = files.data["map"]
    np.testing.assert_allclose(m["iip_latitude_deg"], traj["iip_latitude_deg"], rtol=0, atol=1e-9)
    np.testing.assert_allclose(m["iip_longitude_deg"], traj["iip_longitude_deg"], rtol=0, atol=1e-9)
    with open(os.path.join(reference_dir, "summary.json")) as f:
        summary = json.load(f)
    expected = [(p["object"], p["latitude_deg"], p["longitude_deg"]) for p in summary["impact_points"]]
    got = [(p["object"], p["latitude_deg"], p["longitude_deg"]) for p in m["impact_points"]]
    assert got == expected and len(got) >= 2
    # The ground track is the vehicle's and the map contains it.
    np.testing.assert_allclose(m["ground_track"][:, 1], traj["latitude_deg"])
    x0, x1, y0, y1 = m["extent"]
    assert y0 <= np.nanmin(traj["latitude_deg"]) and np.nanmax(traj["latitude_deg"]) <= y1
    np.testing.assert_allclose(files.data["profiles"]["altitude_m"], traj["altitude_m"])


def test_plot_map_without_coastlines_warns(reference_dir, tmp_path, monkeypatch):
    import liftoff._data
    monkeypatch.delenv("LIFTOFF_LAND_DATA", raising=False)
    monkeypatch.setattr(liftoff._data, "candidates", lambda name: [str(tmp_path / "nowhere" / name)])
    with pytest.warns(UserWarning, match="coastline"):
        files = liftoff.plot.plot_result(reference_dir, str(tmp_path / "p"), formats=("png",))
    assert files.data["map"]["coastlines"] is None
    assert os.path.getsize(str(tmp_path / "p" / "map.png")) > 1000


def test_iip_bounds_from_constraints():
    result = {"constraints": [{"name": "IIP longitude of stage1 [deg]", "lower": None, "upper": 128.3},
                              {"name": "orbit altitude [m]", "lower": 3e5, "upper": 3e5}]}
    assert liftoff.plot.iip_bounds(result) == [
        {"object": "stage1", "axis": "longitude", "lower": None, "upper": 128.3}]


def test_land_geojson_reading(tmp_path):
    geo = {"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {}, "geometry": {
        "type": "MultiPolygon", "coordinates": [[[[100, 10], [101, 10], [101, 11], [100, 11], [100, 10]]]]}}]}
    p = tmp_path / "t.geojson"
    p.write_text(json.dumps(geo))
    (ring,) = liftoff.plot.read_land(str(p))
    np.testing.assert_allclose(ring, [[100, 10], [101, 10], [101, 11], [100, 11], [100, 10]])
    p.write_text(json.dumps({"type": "Topology", "arcs": [], "objects": {}}))
    with pytest.raises(ValueError, match="TopoJSON"):
        liftoff.plot.read_land(str(p))


def test_plot_compare_missing_files(tmp_path, reference_dir):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        assert list(liftoff.plot.plot_compare(str(tmp_path))) == []
        os.makedirs(tmp_path / "simultaneous")
        import shutil
        shutil.copy(os.path.join(reference_dir, "trajectory.csv"), tmp_path / "simultaneous" / "trajectory.csv")
        files = liftoff.plot.plot_compare(str(tmp_path), formats=("png",))
    assert files == [str(tmp_path / "compare.png")] and os.path.getsize(files[0]) > 1000


def test_write_kml(reference_dir, tmp_path):
    path = str(tmp_path / "flight.kml")
    assert liftoff.kml.write_kml(reference_dir, path) == path
    root = ET.parse(path).getroot()
    assert root.tag == KML + "kml"
    names = [pm.findtext(KML + "name") for pm in root.iter(KML + "Placemark")]
    with open(os.path.join(reference_dir, "summary.json")) as f:
        summary = json.load(f)
    for p in summary["impact_points"]:
        assert p["object"] in names
    assert "Trajectory" in names
    traj = next(pm for pm in root.iter(KML + "Placemark") if pm.findtext(KML + "name") == "Trajectory")
    ls = traj.find(KML + "LineString")
    assert ls.findtext(KML + "altitudeMode") == "absolute"
    coords = ls.findtext(KML + "coordinates").split()
    assert len(coords) == len(liftoff.plot.read_trajectory(os.path.join(reference_dir, "trajectory.csv"))["time_s"])
    lon, lat, alt = map(float, coords[-1].split(","))
    assert alt == pytest.approx(summary["final_orbit"]["altitude_m"], abs=1.0)
    # The animated flight (gx:Track): one <when> and one <gx:coord> per instant of trajectory.csv, the
    # times T+t after the launch epoch, increasing, the last coordinate the final altitude.
    gx = "{http://www.google.com/kml/ext/2.2}"
    track = next(root.iter(gx + "Track"))
    when = [w.text for w in track.iter(KML + "when")]
    tcoords = [c.text.split() for c in track.iter(gx + "coord")]
    times = liftoff.plot.read_trajectory(os.path.join(reference_dir, "trajectory.csv"))["time_s"]
    times = np.unique(times)  # a phase boundary's two rows are one instant
    assert len(when) == len(tcoords) == len(times) > 10
    import datetime
    t0 = datetime.datetime(2000, 1, 1, tzinfo=datetime.timezone.utc)
    secs = [(datetime.datetime.fromisoformat(w.replace("Z", "+00:00")) - t0).total_seconds() for w in when]
    np.testing.assert_allclose(secs, times, atol=1e-3)
    assert all(b > a for a, b in zip(secs, secs[1:]))
    assert float(tcoords[-1][2]) == pytest.approx(summary["final_orbit"]["altitude_m"], abs=1.0)


def test_cli_plot_and_kml(reference_dir, tmp_path):
    cli = os.environ.get("LIFTOFF_CLI")
    if not cli or not os.path.exists(cli):
        pytest.skip("LIFTOFF_CLI not set (run through CTest)")
    import subprocess
    out = str(tmp_path / "cli")
    r = subprocess.run([cli, "plot", reference_dir, "--out", out], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert os.path.getsize(os.path.join(out, "map.png")) > 1000
    assert not os.path.exists(os.path.join(out, "map.svg"))  # PNG only by default (docs/plots.md)
    r = subprocess.run([cli, "kml", reference_dir, "--out", os.path.join(out, "f.kml")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    ET.parse(os.path.join(out, "f.kml"))
    r = subprocess.run([cli, "plot", str(tmp_path / "missing")], capture_output=True, text=True)
    assert r.returncode == 2 and "missing" in r.stderr


def test_plot_limit_lines_time_marks_and_insertion(reference_dir, tmp_path):
    import shutil
    d = tmp_path / "r"
    shutil.copytree(reference_dir, d)
    summary = d / "summary.json"
    res = json.loads(summary.read_text())
    res["constraints"] = [{"name": "max dynamic pressure [Pa]", "lower": None, "upper": 40000.0},
                          {"name": "max axial acceleration [g]", "lower": None, "upper": 5.0}]
    summary.write_text(json.dumps(res))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        files = liftoff.plot.plot_result(str(d), str(tmp_path / "p"), formats=("png",))
    lim = files.data["profiles"]["limits"]
    assert lim["dynamic_pressure_Pa"][0] == 40000.0
    assert lim["axial_acceleration_m_s2"][0] == pytest.approx(5 * 9.80665)
    m = files.data["map"]
    traj = liftoff.plot.read_trajectory(str(d / "trajectory.csv"))
    assert m["insertion"][0] == pytest.approx(traj["time_s"][-1])
    assert [round(v[0]) for v in m["time_marks"][:2]] == [50, 100]



def test_plot_drop_zone_panels(reference_dir, tmp_path):
    import shutil
    d = tmp_path / "r"
    shutil.copytree(reference_dir, d)
    summary = d / "summary.json"
    res = json.loads(summary.read_text())
    ip = res["impact_points"][0]
    la, lo = ip["latitude_deg"], ip["longitude_deg"]
    ring = [[la - 1, lo - 1], [la - 1, lo + 1], [la + 1, lo + 1], [la + 1, lo - 1]]
    res["zones"] = [{"name": "drop zone of %s" % ip["object"], "kind": "drop zone", "outline_lat_lon_deg": [ring]}]
    summary.write_text(json.dumps(res))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        files = liftoff.plot.plot_result(str(d), str(tmp_path / "p"), formats=("png",))
    assert str(tmp_path / "p" / "drop_zones.png") in files
    (panel,) = files.data["drop_zones"]["panels"]
    x0, x1, y0, y1 = panel["extent"]
    assert panel["object"] == ip["object"] and y0 < la - 1 and y1 > la + 1
