#pragma once
// The mission file (YAML), documented key by key in docs/mission-file.md.
#include <string>

#include "liftoff/io/yaml_reader.hpp"
#include "liftoff/design/posed_mission.hpp"

namespace liftoff::io {

// What a mission file declares: the Mission that flies, and the problem posed on it (the
// optimize section and the range-safety keys, in `problem`; `problem.present` is false
// without an optimize section).
using MissionFile = design::PosedMission;

// Reads and validates a mission file; throws InputError naming file, key, line and reason.
MissionFile load_mission(const std::string& path);
MissionFile parse_mission(const std::string& yaml_text, const std::string& file_name);

}  // namespace liftoff::io
