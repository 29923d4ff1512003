#pragma once
// Physics and cross-field consistency of a parsed mission: what the form checks of
// mission_file.cpp cannot see (a stage that never burns, one that burns after its burn-out,
// a fixed burn longer than the propellant lasts, stages dropped out of order, a flight that
// would take absurdly many integration steps, an impact bound on an object never dropped).
#include <yaml-cpp/yaml.h>

#include "liftoff/io/yaml_reader.hpp"
#include "liftoff/io/mission_file.hpp"

namespace liftoff::io {

// Throws InputError (file, line, key, reason) at the first inconsistency.
// The order of separations (serial stages leave from the bottom), checked first.
void check_separation_order(const YamlReader& rd, const YAML::Node& root, const Mission& m);
// The rest, once the optimize section is parsed.
void check_mission(const YamlReader& rd, const YAML::Node& root, const MissionFile& m);

}  // namespace liftoff::io
