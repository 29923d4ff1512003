#pragma once
// The `steering` key of a phase (docs/mission-file.md): a law's bare name (vertical, gravity_turn,
// hold), the pitch/yaw node map, or `{law: name, ...}` with the keys the law declares
// (flight/steering/). Bad values exit 2 with file, key and line.
#include <yaml-cpp/yaml.h>

#include <string>

#include "liftoff/io/yaml_reader.hpp"
#include "liftoff/mission/phase.hpp"

namespace liftoff::io {

mission::Steering parse_steering(const YamlReader& rd, const YAML::Node& s, const std::string& path);

// The forms `steering` accepts, for error messages.
std::string steering_forms();

}  // namespace liftoff::io
