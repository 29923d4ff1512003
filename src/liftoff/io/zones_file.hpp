#pragma once
// Range-safety keys of the mission file (docs/range-safety.md): optimize.impact_points[].zone,
// optimize.keep_out and dispersions; GeoJSON zone files; the Natural Earth land polygons.
#include <yaml-cpp/yaml.h>

#include <string>

#include "liftoff/io/yaml_reader.hpp"
#include "liftoff/io/mission_file.hpp"
#include "liftoff/safety/zones.hpp"

namespace liftoff::io {

// Reads the range-safety keys of a parsed mission root into m.problem.safety (the phases and vehicle
// must already be parsed). Throws InputError naming file, key, line and reason.
void parse_safety(const YamlReader& rd, const YAML::Node& root, MissionFile& m);

// A GeoJSON file (Polygon, MultiPolygon, Feature or FeatureCollection of them) as one zone.
safety::Zone load_geojson_zone(const std::string& path);

// All land (Natural Earth 1:50m, the npm world-atlas land-50m.json TopoJSON the maps use),
// decoded once and cached. Antarctica (vertices within 0.1 deg of a pole: a ring along the
// antimeridian that is no polygon on the sphere) is left out. `path` empty: found as
// $LIFTOFF_LAND_DATA, else third_party_data/node_modules/world-atlas/land-50m.json in the
// start directory or any parent of it, else in the current directory or any parent.
const safety::Zone& land_zone(const std::string& path = "", const std::string& start = "");

// The TopoJSON decoder (exposed for tests): every polygon of object `object`.
safety::Zone decode_topojson(const std::string& text, const std::string& object, const std::string& what);

}  // namespace liftoff::io
