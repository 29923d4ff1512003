#pragma once
// Result files of liftoff dispersion: dispersion.json (statistics per object) and impacts.csv
// (one row per sample and object). Documented in docs/range-safety.md.
#include <nlohmann/json.hpp>

#include <string>

#include "liftoff/io/mission_file.hpp"
#include "liftoff/safety/dispersion.hpp"

namespace liftoff::io {

nlohmann::json dispersion_json(const safety::DispersionResult& r, const MissionFile& m, const safety::DispersionOptions& o);
std::string impacts_csv(const safety::DispersionResult& r, const MissionFile& m, const safety::Zone* land);

}  // namespace liftoff::io
