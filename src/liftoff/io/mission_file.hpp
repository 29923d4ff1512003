#pragma once
// The mission file (YAML), documented key by key in docs/mission-file.md.
#include <string>

#include "liftoff/io/yaml_reader.hpp"
#include "liftoff/mission/mission.hpp"

namespace liftoff::io {

// Reads and validates a mission file; throws InputError naming file, key, line and reason.
Mission load_mission(const std::string& path);
Mission parse_mission(const std::string& yaml_text, const std::string& file_name);

}  // namespace liftoff::io
