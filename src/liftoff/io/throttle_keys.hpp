#pragma once
// Throttle keys (issue 11, docs/models/throttle.md): an element's `throttle: {min, max}` and a
// phase's `throttle: {relative_thrust: [...]}`.
#include <yaml-cpp/yaml.h>

#include <string>

#include "liftoff/io/yaml_reader.hpp"
#include "liftoff/mission/mission.hpp"

namespace liftoff::io {

// Reads `throttle` of the element at `path` into e (nothing when absent); a solid motor (a
// thrust profile, or engine sizing of a solid) refuses it. Call after the thrust profile is read.
void parse_throttle_range(const YamlReader& rd, const YAML::Node& el, const std::string& path, vehicle::Element& e);

// Reads `throttle` of the phase at `path` into ph (nothing when absent).
void parse_phase_throttle(const YamlReader& rd, const YAML::Node& n, const std::string& path, mission::Phase& ph);

// Once the flight is parsed: every phase with throttle nodes burns a throttleable element, and
// its nodes lie within the range of its throttleable burning elements.
void check_throttle(const YamlReader& rd, const YAML::Node& root, const Mission& m);

}  // namespace liftoff::io
