#pragma once
// Solve P_I for a mission and verify the optimum by flying it again with the adaptive
// integrator (Dymos' practice): the report states the mismatch and whether every
// constraint still holds on the re-flown trajectory.
#include <string>

#include "liftoff/design/launch_problem.hpp"
#include "liftoff/flight/records.hpp"

namespace liftoff::design {

struct ConstraintReport {
  std::string name;
  double value = 0, lower = 0, upper = 0;  // physical units (display units in JSON)
  bool satisfied = false;
  double reflown_value = 0;
  bool reflown_satisfied = false;
};

struct OptimizationOutcome {
  std::string status;  // design/status.hpp: optimal, acceptable, reflight_failed, infeasible, stagnated, iteration_limit, failed
  std::string status_reason;  // why, in one sentence (empty when optimal)
  SolveResult solve;
  double wall_time_s = 0.0;
  flight::FlightInputs<double> inputs;
  flight::FlightResult<double> flight;    // fixed-step flight of the optimum
  flight::FlightResult<double> reflown;   // adaptive re-flight
  std::vector<ConstraintReport> constraints;
  double insertion_position_error_m = 0, insertion_speed_error_m_s = 0, insertion_inclination_error_deg = 0;
  double reflown_max_dynamic_pressure_Pa = 0;
  bool reflown_constraints_hold = false;
  std::vector<std::string> violated;
};

OptimizationOutcome optimize(LaunchProblem& problem, Solver solver, const SolverOptions& options);

}  // namespace liftoff::design
