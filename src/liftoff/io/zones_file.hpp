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

// The land polygons' file name: Natural Earth 1:50m as the npm package world-atlas ships it
// (land-50m.json, TopoJSON), converted once to GeoJSON by `make setup` (topojson-client's topo2geo).
inline constexpr const char* kLandFileName = "land-50m.geojson";

// All land (Natural Earth 1:50m, the GeoJSON above, which the maps draw too), read once and
// cached. Antarctica (vertices within 0.1 deg of a pole: a ring along the antimeridian that is no
// polygon on the sphere) is left out. `path` empty: found by find_land_data(start).
const safety::Zone& land_zone(const std::string& path = "", const std::string& start = "");

// Where the land polygons are, "" if nowhere: $LIFTOFF_LAND_DATA; else the file given to
// set_default_land_data (the Python package gives its own copy); else beside the installed program
// (<prefix>/share/liftoff/ for <prefix>/bin/liftoff, <pkg>/data/ for the pip-installed <pkg>/bin/liftoff);
// else third_party_data/ in the start directory or any parent of it, else in the working directory
// or any parent.
std::string find_land_data(const std::string& start = "");
void set_default_land_data(const std::string& file);

}  // namespace liftoff::io
