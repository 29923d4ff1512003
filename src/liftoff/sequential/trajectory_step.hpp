#pragma once
// The trajectory step of the sequential method: the max-payload optimisation of one sized (fixed) vehicle,
// with the starts that make it robust (docs/sequential.md, "One iteration", step 3):
//   1. warm start from the optimum of the last vehicle that flew (the previous iteration's);
//   2. cold start from the program's first guess (docs/first-guess.md), as the simultaneous solve starts;
//   3. continuation in the vehicle: the structural masses stepped from that vehicle's (or, in the first
//      iteration, the file's) to the sized ones in
//      `continuation_steps` equal steps, each solve started from the one before.
#include <Eigen/Core>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "liftoff/design/launch_problem.hpp"
#include "liftoff/design/optimize.hpp"
#include "liftoff/design/posed_mission.hpp"

namespace liftoff::sequential {

// A vehicle whose max-payload optimum is known: the mission (objective max_payload) and its optimum x.
struct Anchor {
  design::PosedMission mission;
  Eigen::VectorXd x;
  std::vector<std::string> names;  // the variable names of x (a warm start needs the same layout)
};

struct TrajectoryStep {
  design::OptimizationOutcome outcome;
  std::shared_ptr<const design::LaunchProblem> problem;  // of the last solve (null when none ran)
  std::string threw;             // the exception of the last solve, if it threw
  bool warm_started = false;     // the accepted solve (or the first one) started from the anchor's optimum
  bool cold_restart = false;     // the cold start ran after a warm start failed
  int continuation_steps = 0;    // steps of the vehicle continuation that ran (0: none)
  bool ok() const;               // accepted status and a flight that completes
  Anchor anchor() const;         // this step's vehicle and optimum (valid when ok())
};

// `anchor`: the last vehicle that flew (the previous iteration's), or null. `fallback`: the anchor of the
// continuation when there is none (e.g. the file's vehicle solved on demand); called only when needed.
TrajectoryStep solve_trajectory(const design::PosedMission& vehicle, const Anchor* anchor, const std::function<const Anchor*()>& fallback,
                                design::Solver solver, const design::SolverOptions& options,
                                int continuation_steps = 4);

// The max-payload optimum of `vehicle` from the program's first guess (no warm start); null if not accepted.
std::unique_ptr<Anchor> solve_anchor(const design::PosedMission& vehicle, design::Solver solver, const design::SolverOptions& options);

}  // namespace liftoff::sequential
