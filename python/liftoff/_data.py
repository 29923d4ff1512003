"""Where the package's data files are: the land polygons and plotly.js (docs/install.md, "Data files").

Looked up in this order: the environment ($LIFTOFF_LAND_DATA for the land file); the package's own
data/ folder (``pip install .`` puts them there); the install's share/liftoff/ (``cmake --install``
writes its path, relative to the package, into _paths.py); third_party_data/ of the source tree
(the build tree's _paths.py names it, or the package is python/liftoff of a checkout).
"""
import os

LAND_FILE = "land-50m.geojson"
PLOTLY_FILE = "plotly-basic.min.js"
# Where `make setup` leaves each file inside third_party_data/.
_IN_THIRD_PARTY = {
    LAND_FILE: LAND_FILE,
    PLOTLY_FILE: os.path.join("node_modules", "plotly.js-basic-dist-min", PLOTLY_FILE),
}
_HERE = os.path.dirname(os.path.abspath(__file__))


def _paths():
    try:
        from . import _paths as p  # build tree (SOURCE_DIR) or cmake --install (DATA_DIR)
        return p
    except ImportError:
        return None


def source_dir():
    """The source tree the package was built from, or None (an installed package has none)."""
    env = os.environ.get("LIFTOFF_SOURCE_DIR")
    if env:
        return env
    p = _paths()
    if p is not None and getattr(p, "SOURCE_DIR", None):
        return p.SOURCE_DIR
    up = os.path.dirname(os.path.dirname(_HERE))  # python/liftoff of a checkout
    if os.path.isdir(os.path.join(up, "third_party_data")):
        return up
    return None


def candidates(name):
    """Every place looked at for the data file `name`, in order."""
    out = [os.path.join(_HERE, "data", name)]
    p = _paths()
    if p is not None and getattr(p, "DATA_DIR", None):
        out.append(os.path.normpath(os.path.join(_HERE, p.DATA_DIR, name)))
    src = source_dir()
    if src:
        out.append(os.path.join(src, "third_party_data", _IN_THIRD_PARTY.get(name, name)))
    return out


def find(name):
    """Path of the data file `name`, or None if it is nowhere."""
    if name == LAND_FILE and os.environ.get("LIFTOFF_LAND_DATA"):
        return os.environ["LIFTOFF_LAND_DATA"]
    for c in candidates(name):
        if os.path.isfile(c):
            return c
    return None


def land_file():
    """The Natural Earth land polygons (GeoJSON), or None."""
    return find(LAND_FILE)


def read_land(path=None):
    """The land polygons' rings: a list of (N, 2) arrays of (longitude, latitude) [deg]."""
    import json
    import numpy as np
    path = path or land_file()
    if not path:
        return []
    with open(path) as f:
        g = json.load(f)
    rings = []

    def walk(x):
        t = x.get("type")
        if t == "FeatureCollection":
            for f in x.get("features", []):
                walk(f)
        elif t == "Feature":
            if x.get("geometry"):
                walk(x["geometry"])
        elif t == "GeometryCollection":
            for h in x.get("geometries", []):
                walk(h)
        elif t == "Polygon":
            rings.extend(np.asarray(r, dtype=float).reshape(-1, 2) for r in x["coordinates"])
        elif t == "MultiPolygon":
            for poly in x["coordinates"]:
                rings.extend(np.asarray(r, dtype=float).reshape(-1, 2) for r in poly)
        elif t == "LineString":
            rings.append(np.asarray(x["coordinates"], dtype=float).reshape(-1, 2))
        elif t == "MultiLineString":
            rings.extend(np.asarray(r, dtype=float).reshape(-1, 2) for r in x["coordinates"])
        elif t == "Topology":
            raise ValueError("%s is TopoJSON; liftoff reads the GeoJSON that make setup converts it to (%s)"
                             % (path, LAND_FILE))

    walk(g)
    return rings
