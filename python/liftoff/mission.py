"""liftoff.Mission: a validated mission that can be read, copied with changes and pickled.

A Mission keeps the text it was read from (the YAML file's bytes, or the JSON of a dict) and
the C++ mission validated from it. ``mission.to_dict()`` (or ``mission["vehicle.payload_mass_kg"]``)
reads it; ``mission.replace(**{"vehicle.payload_mass_kg": 3500})`` returns a new, re-validated
Mission; pickling stores the text, so an unpickled Mission is the same mission (same
``source_sha256``) in another process.
"""
import copy
import json
import os

from . import _liftoff


def _split(path):
    parts = []
    for p in path.replace("]", "").replace("[", ".").split("."):
        if p == "":
            raise KeyError("empty part in the key path %r" % path)
        parts.append(p)
    return parts


def _child(node, part, path, create=False):
    """The key `part` of a dict, or a list item by index or by its name/phase field."""
    if isinstance(node, list):
        if part.lstrip("-").isdigit():
            return int(part)
        for i, item in enumerate(node):
            if isinstance(item, dict) and part in (item.get("name"), item.get("phase")):
                return i
        raise KeyError("%s: no item %r (give an index or a name)" % (path, part))
    if isinstance(node, dict):
        if part not in node and not create:
            raise KeyError("%s: no key %r (keys: %s)" % (path, part, ", ".join(node)))
        return part
    raise KeyError("%s: %r is not a map or a list" % (path, part))


def get_path(data, path):
    """The value at a dotted key path ('vehicle.stages.0.propellant_mass_kg', 'vehicle.stages.stage1.name')."""
    node = data
    for part in _split(path):
        node = node[_child(node, part, path)]
    return node


def set_path(data, path, value):
    """Sets (or, for value None, removes) the value at a dotted key path; creates missing maps."""
    parts = _split(path)
    node = data
    for part in parts[:-1]:
        key = _child(node, part, path, create=True)
        if isinstance(node, dict) and key not in node:
            node[key] = {}
        node = node[key]
    key = _child(node, parts[-1], path, create=True)
    if value is None:
        if isinstance(node, dict):
            node.pop(key, None)
        else:
            del node[key]
    else:
        node[key] = copy.deepcopy(value)


class Mission(_liftoff.Mission):
    """A validated mission (docs/mission-file.md). Create it with liftoff.load_mission(path),
    parse_mission(text, file_name) or mission_from_dict(d); read it with to_dict() or
    mission["a.b.c"]; change it with replace(**{"a.b.c": value}) (a new Mission). Pickles.

    It is the C++ mission (a subclass of liftoff._liftoff.Mission), so every function of the
    extension takes it as it is; it also keeps the text it was validated from."""

    def __init__(self, text, file_name="<string>", _core=None):
        if isinstance(text, str):
            text = text.encode("utf-8")
        core = _core if _core is not None else _liftoff.parse_mission(bytes(text), file_name)
        _liftoff.Mission.__init__(self, core)
        self._text = bytes(text)
        self._file = file_name
        self._data = None

    # Reading -----------------------------------------------------------------------------------
    @property
    def core(self):
        """The C++ mission the solvers take (this object itself: kept for older callers)."""
        return self

    @property
    def text(self):
        """The text as read (bytes)."""
        return self._text

    def to_dict(self):
        """The mission file as Python objects (a copy; numbers typed as the loader reads them)."""
        if self._data is None:
            self._data = _liftoff.yaml_to_json(self._text, self._file)
        return copy.deepcopy(self._data)

    def __getitem__(self, path):
        """mission["vehicle.payload_mass_kg"], mission["vehicle.stages.stage1.propellant_mass_kg"]."""
        return copy.deepcopy(get_path(self.to_dict(), path))

    # Copying with changes ---------------------------------------------------------------------
    def replace(self, changes=None, **kwargs):
        """A new Mission with the given key paths set (value None removes the key), validated
        like a file (InputError names this mission's file). Paths are dotted; list items by index
        or by name: replace(**{"vehicle.stages.stage1.propellant_mass_kg": 130000})."""
        data = self.to_dict()
        for path, value in {**(changes or {}), **kwargs}.items():
            set_path(data, path, value)
        return Mission(json.dumps(data, indent=1), self._file)

    # Pickling, copying, display ------------------------------------------------------------
    def __reduce__(self):
        return (Mission, (self._text, self._file))

    def __copy__(self):
        return self

    def __deepcopy__(self, memo):
        return self

    def __eq__(self, other):
        return isinstance(other, Mission) and self._text == other._text and self._file == other._file

    def __hash__(self):
        return hash((self._text, self._file))

    def __repr__(self):
        return "<liftoff.Mission %r from %s>" % (self.name, self.source_file)

    def _repr_html_(self):
        import html
        d = self.to_dict()
        v = d.get("vehicle") or {}
        rows = [("mission", self.name), ("file", self.source_file),
                ("payload mass", "%s kg" % v.get("payload_mass_kg")),
                ("stages", ", ".join(s.get("name", "?") for s in v.get("stages") or [])),
                ("phases", ", ".join(p.get("phase", "?") for p in d.get("flight") or [] if isinstance(p, dict))
                 if isinstance(d.get("flight"), list) else str(d.get("flight")))]
        return "<b>liftoff mission</b><table>%s</table>" % "".join(
            "<tr><td>%s</td><td>%s</td></tr>" % (html.escape(str(a)), html.escape(str(b))) for a, b in rows)


def load_mission(path):
    """load_mission(path) -> Mission

    Read and validate a mission file (YAML, docs/mission-file.md). Raises InputError naming the
    file, key, line and reason."""
    path = os.fsdecode(path)
    core = _liftoff.load_mission(path)  # InputError if it cannot be opened or is invalid
    with open(path, "rb") as f:
        text = f.read()
    return Mission(text, path, _core=core)


def parse_mission(text, file_name="<string>"):
    """parse_mission(text, file_name='<string>') -> Mission

    Validate a mission given as YAML (or JSON, which is YAML) text; file_name is used in error
    messages. Raises InputError."""
    return Mission(text, file_name)


def mission_from_dict(data, name="<dict>"):
    """Build a Mission from Python objects laid out as the mission file (docs/mission-file.md).

    ``data`` is a dict with the same keys as the YAML file; it is validated exactly like a file
    (JSON is YAML), and error messages name ``name`` as the file. Raises InputError."""
    return Mission(json.dumps(data, indent=1), name)
