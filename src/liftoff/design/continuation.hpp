#pragma once
// Continuation when a solve from the first guess does not converge (docs/launchers.md):
//  1. solve the mission from the program's guess; if it converges, that is the answer;
//  2. fixed vehicle, maximum payload P_max to the same orbit (the vehicle as written);
//  3. minimum lift-off mass at payload P_max, started from step 2's optimum (the written vehicle is
//     then a feasible start);
//  4. the payload stepped from P_max to the requested one in `payload_steps` equal steps, each
//     started from the previous optimum (masses, angles, free durations), the structural-mass bounds
//     held at the file's (relative to the file's masses, whatever the start).
// Only min_liftoff_mass missions continue; the others return the first solve.
#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

#include "liftoff/design/optimize.hpp"

namespace liftoff::design {

struct ContinuationStep {
  std::string what;
  std::string status;
  int iterations = 0;
  double wall_time_s = 0.0;
  double payload_kg = 0.0;
  double liftoff_mass_kg = 0.0;
};

struct ContinuationOutcome {
  std::unique_ptr<LaunchProblem> problem;  // the problem of the final solve (for outcome_json)
  OptimizationOutcome outcome;             // the final solve
  bool continued = false;                  // the homotopy ran
  std::vector<ContinuationStep> steps;
  std::vector<std::string> log;            // one line per step, for the terminal
  nlohmann::json to_json() const;
};

struct ContinuationOptions {
  int payload_steps = 4;
  bool enabled = true;
};

ContinuationOutcome solve_with_continuation(const PosedMission& mission, const std::string& solver, const SolverOptions& options,
                                            const ContinuationOptions& continuation = {});

struct Diagnosis;
// What the homotopy found, first among the diagnosis' findings: the best payload of the vehicle as
// written (step 2) and the heaviest payload a sized vehicle reached before a step failed.
void add_continuation_findings(const ContinuationOutcome& continuation, Diagnosis& diagnosis);

// Writes an outcome's masses, angles and free durations into a mission as its new start; the
// structural-mass bound factors are rescaled so that the bounds stay those of `reference`.
void start_from(PosedMission& mission, const OptimizationOutcome& outcome, const PosedMission& reference);

}  // namespace liftoff::design

namespace liftoff::design {
// A start that flies: if `x` does not, the point on the segment from the problem's own start
// (the program's guess) to `x` closest to `x` that flies (bisection, 12 halvings). Returns the
// fraction of the way to `x` that was kept (1: `x` itself flies; 0: only the guess).
double flying_start(LaunchProblem& problem, Eigen::VectorXd x);
}  // namespace liftoff::design
