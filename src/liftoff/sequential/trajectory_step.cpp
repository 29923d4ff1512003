#include "liftoff/sequential/trajectory_step.hpp"

#include <exception>

#include "liftoff/design/status.hpp"

namespace liftoff::sequential {
namespace {

std::vector<std::string> variable_names(const design::LaunchProblem& p) {
  std::vector<std::string> names;
  for (int i = 0; i < p.num_variables(); ++i) names.push_back(p.variable_name(i));
  return names;
}

// The previous optimum as the starting point of this problem, clamped into its bounds (same layout only).
bool warm_start(design::LaunchProblem& problem, const Eigen::VectorXd& x, const std::vector<std::string>& names) {
  if (x.size() != problem.num_variables() || names != variable_names(problem)) return false;
  Eigen::VectorXd lo, hi;
  problem.variable_bounds(lo, hi);
  problem.set_initial_point(x.cwiseMax(lo).cwiseMin(hi));
  return true;
}

// One solve of `m`, from `start` when given (and of the same layout), else from the program's guess.
void solve_once(const design::PosedMission& m, const Eigen::VectorXd* x, const std::vector<std::string>* names,
                design::Solver solver, const design::SolverOptions& so, TrajectoryStep& step, bool* warm) {
  step.threw.clear();
  try {
    auto problem = std::make_shared<design::LaunchProblem>(m);
    const bool w = x != nullptr && warm_start(*problem, *x, *names);
    if (warm) *warm = w;
    step.outcome = design::optimize(*problem, solver, so);
    step.problem = problem;
  } catch (const std::exception& e) {
    step.outcome = design::OptimizationOutcome{};
    step.outcome.status = "failed";
    step.threw = e.what();
  }
}

}  // namespace

bool TrajectoryStep::ok() const { return design::accepted(outcome.status) && outcome.flight.ok(); }

Anchor TrajectoryStep::anchor() const {
  Anchor a;
  if (problem) {
    a.mission = problem->posed();
    a.x = outcome.solve.x;
    a.names = variable_names(*problem);
  }
  return a;
}

TrajectoryStep solve_trajectory(const design::PosedMission& vehicle, const Anchor* anchor, const std::function<const Anchor*()>& fallback,
                                design::Solver solver, const design::SolverOptions& so, int continuation_steps) {
  TrajectoryStep step;
  // 1. Warm start from the last vehicle that flew.
  bool tried_warm = false;
  bool cold_done = false;
  if (anchor != nullptr) {
    solve_once(vehicle, &anchor->x, &anchor->names, solver, so, step, &tried_warm);
    step.warm_started = tried_warm;
    if (step.ok()) return step;
    cold_done = !tried_warm;  // another layout: that solve started from the program's guess
  }
  // 2. Cold start from the program's first guess, the simultaneous solve's start.
  if (!cold_done) {
    solve_once(vehicle, nullptr, nullptr, solver, so, step, nullptr);
    step.cold_restart = tried_warm;
    if (step.ok()) {
      step.warm_started = false;
      return step;
    }
  }
  // 3. Continuation in the vehicle from the last vehicle that flew, else from the fallback (computed only now).
  if (anchor == nullptr && fallback) anchor = fallback();
  if (anchor == nullptr || continuation_steps < 1) return step;
  const auto& from = anchor->mission.vehicle.elements;
  const auto& to = vehicle.vehicle.elements;
  if (from.size() != to.size()) return step;
  Eigen::VectorXd x = anchor->x;
  std::vector<std::string> names = anchor->names;
  TrajectoryStep cont;
  for (int j = 1; j <= continuation_steps; ++j) {
    const double t = double(j) / continuation_steps;
    design::PosedMission mj = vehicle;
    for (std::size_t e = 0; e < to.size(); ++e)
      mj.vehicle.elements[e].structural_mass_kg = from[e].structural_mass_kg + t * (to[e].structural_mass_kg - from[e].structural_mass_kg);
    solve_once(mj, &x, &names, solver, so, cont, nullptr);
    cont.continuation_steps = j;
    if (!cont.ok()) break;
    x = cont.outcome.solve.x;
    names = variable_names(*cont.problem);
  }
  if (cont.ok()) {
    cont.warm_started = true;
    cont.cold_restart = step.cold_restart;
    return cont;
  }
  step.continuation_steps = cont.continuation_steps;
  return step;
}

std::unique_ptr<Anchor> solve_anchor(const design::PosedMission& vehicle, design::Solver solver, const design::SolverOptions& so) {
  TrajectoryStep step;
  solve_once(vehicle, nullptr, nullptr, solver, so, step, nullptr);
  if (!step.ok()) return nullptr;
  return std::make_unique<Anchor>(step.anchor());
}

}  // namespace liftoff::sequential
