#pragma once
// Where a result came from: the program's version, the result layout's schema_version, the
// SHA-256 of the mission file as read, and the solver's name and version (docs/result-json.md).
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <string_view>

#include "liftoff/design/registry.hpp"
#include "liftoff/mission/mission.hpp"

namespace liftoff::io {

// Lower-case hex SHA-256 of the bytes (OpenSSL EVP).
std::string sha256_hex(std::string_view bytes);

// "3.11.9" for ipopt (from IpoptConfig.h), NLopt's nlopt::version() for slsqp.
std::string solver_version(design::Solver solver);

// The text `liftoff --version` prints: the program, then the solvers it was built with.
std::string version_text();

// Adds schema_version, program {name, version}, mission_file {path, sha256} and, when `solver`
// is given, solver.name / solver.version to a result document.
void add_provenance(nlohmann::json& result, const Mission& mission, std::optional<design::Solver> solver);

}  // namespace liftoff::io
