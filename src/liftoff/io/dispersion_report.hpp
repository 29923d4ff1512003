#pragma once
// Result files of liftoff dispersion: dispersion.json (statistics per object) and impacts.csv
// (one row per sample and object). Documented in docs/range-safety.md.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "liftoff/io/mission_file.hpp"
#include "liftoff/safety/dispersion.hpp"

namespace liftoff::io {

nlohmann::json dispersion_json(const safety::DispersionResult& r, const MissionFile& m, const safety::DispersionOptions& o);
std::string impacts_csv(const safety::DispersionResult& r, const MissionFile& m, const safety::Zone* land);

// An interrupted run's state (docs/range-safety.md, "Interrupted runs"), the only files it writes:
// dispersion.partial.json (what it is a run of: the SHA-256 of its inputs, samples, seed, flights done)
// and flown_samples.csv (one row per finished flight, numbers to 17 significant digits, so that a resumed
// run reads back the very doubles and its output is the uninterrupted run's, byte for byte).
inline constexpr const char* kDispersionStateFile = "dispersion.partial.json";
inline constexpr const char* kFlownSamplesFile = "flown_samples.csv";
nlohmann::json dispersion_state_json(const safety::DispersionResult& r, const std::string& inputs_sha256,
                                     const safety::DispersionOptions& o);
std::string flown_samples_csv(const safety::DispersionResult& r);
// The flights of flown_samples.csv, one entry per sample (flown = false where absent); InputError naming
// `file` and the line when a row is not one this program wrote for `samples` samples of `objects` (the
// dropped objects' names, flight order).
std::vector<safety::FlownSample> flown_samples_from_csv(const std::string& text, const std::string& file, int samples,
                                                        const std::vector<std::string>& objects);

}  // namespace liftoff::io
