#pragma once
// Why a design failed, in plain words: the best payload the vehicle as written can carry to the
// orbit, stages whose thrust-to-weight at ignition is below 1, the constraints that stay violated
// and by how much, and the bounds that hold the optimum (those the user did not set are flagged).
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "liftoff/design/optimize.hpp"

namespace liftoff::design {

struct IgnitionThrust {
  std::string phase;         // the phase at whose start the elements ignite
  std::string elements;      // those igniting
  double time_s = 0.0;
  double thrust_to_weight = 0.0;  // total thrust / (mass g0) at that instant (sea level at lift-off)
};

struct BoundHold {
  std::string variable;
  std::string side;          // "lower" or "upper"
  double value = 0.0;        // display units (kg, s, deg)
  bool default_bound = true; // a bound the user did not set (design::ProblemSpec defaults)
  std::string key;           // the mission-file key that sets it
};

struct Diagnosis {
  std::vector<std::string> findings;          // plain-word sentences, most telling first
  std::optional<double> best_payload_kg;      // fixed-vehicle max_payload to the same orbit
  std::string best_payload_status;            // its solve's status
  std::vector<IgnitionThrust> ignitions;
  std::vector<ConstraintReport> violated;
  std::vector<BoundHold> bounds;
  nlohmann::json to_json() const;
};

// Thrust-to-weight at every ignition of a flight (lift-off included).
std::vector<IgnitionThrust> ignition_thrust_to_weight(const Mission& mission, const flight::FlightResult<double>& flight);

// The variables of an outcome that end on a bound (within 1e-6 of the span).
std::vector<BoundHold> bounds_holding(const LaunchProblem& problem, const OptimizationOutcome& outcome);

// One warning per variable that ends on a bound the user did not set (a program default): the
// optimum may be the default's, not the design's (result.json bound_warnings, the terminal).
std::vector<std::string> default_bound_warnings(const std::vector<BoundHold>& held);

// The best payload of the vehicle as the file writes it (stages not sized) to the mission's orbit:
// a max_payload solve from the program's guess. nullopt when that solve does not converge either.
std::optional<double> best_payload_kg(const PosedMission& mission, const std::string& solver, const SolverOptions& options,
                                      std::string* status = nullptr, OptimizationOutcome* outcome = nullptr);

// The whole diagnosis; `solve_best_payload` runs the extra fixed-vehicle solve (skipped for max_payload).
Diagnosis diagnose(const LaunchProblem& problem, const OptimizationOutcome& outcome, const std::string& solver,
                   const SolverOptions& options, bool solve_best_payload = true);

}  // namespace liftoff::design
