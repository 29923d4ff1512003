#include "liftoff/trade/point.hpp"

#include <fmt/format.h>

#include <chrono>

#include "liftoff/design/optimize.hpp"
#include "liftoff/design/status.hpp"
#include "liftoff/io/flight_report.hpp"
#include "liftoff/io/mission_file.hpp"
#include "liftoff/io/outcome_json.hpp"
#include "liftoff/trade/sensitivity.hpp"

namespace liftoff::trade {
namespace {

struct Attempt {
  PointResult r;
  bool solved = false;
};

Attempt attempt(const io::MissionFile& m, const Eigen::VectorXd* warm, const PointOptions& o) {
  Attempt a;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    design::LaunchProblem problem(m);
    if (warm && warm->size() == problem.num_variables()) problem.set_initial_point(*warm);
    design::SolverOptions so;
    so.max_iterations = o.max_iterations > 0 ? o.max_iterations : m.problem.max_iterations;
    so.tolerance = m.problem.tolerance;
    so.verbose = false;
    const std::string solver = o.solver.empty() ? m.problem.solver : o.solver;
    const auto outcome = design::optimize(problem, solver, so);
    nlohmann::json result = io::outcome_json(problem, outcome);
    result["sensitivities"] = sensitivities_json(problem, outcome);
    io::ensure_finite(result);
    a.r.status = outcome.status;
    a.r.iterations = outcome.solve.iterations;
    a.r.x = outcome.solve.x;
    a.r.trajectory_csv = io::trajectory_csv(outcome.flight, m);
    if (!design::accepted(outcome.status)) {
      a.r.diagnosis = outcome.solve.message;
      if (!outcome.violated.empty()) {
        a.r.diagnosis += "; violated:";
        for (const auto& v : outcome.violated) a.r.diagnosis += " " + v + ";";
        a.r.diagnosis.pop_back();
      }
    }
    a.r.result = std::move(result);
    a.solved = design::accepted(outcome.status);
  } catch (const std::exception& e) {  // the initial guess does not fly, a non-finite result, ...
    a.r.status = "failed";
    a.r.diagnosis = e.what();
  }
  a.r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return a;
}

}  // namespace

io::MissionFile mission_with(const YAML::Node& root, const std::string& file, const std::vector<SweepAxis>& axes,
                     const std::vector<double>& values) {
  YAML::Node copy = YAML::Clone(root);
  std::string label;
  for (std::size_t k = 0; k < axes.size(); ++k) {
    set_number(copy, axes[k].key, values[k], file);
    label += fmt::format("{}{}={}", k ? ", " : "", axes[k].key.text, number_text(values[k]));
  }
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << copy;
  try {
    io::MissionFile m = io::parse_mission(out.c_str(), fmt::format("{} [{}]", file, label));
    if (!m.problem.present) throw io::InputError(fmt::format("{}: optimize: missing (required for liftoff sweep)", file));
    return m;
  } catch (const io::InputError& e) {
    throw io::InputError(fmt::format("--set {}: {}", label, e.what()));
  }
}

PointResult solve_point(const io::MissionFile& m, const Eigen::VectorXd* warm, const PointOptions& options) {
  Attempt first = attempt(m, warm, options);
  if (!warm) {
    first.r.start = "default guess";
    first.r.total_iterations = first.r.iterations;
    return first.r;
  }
  first.r.start = "neighbour";
  if (first.solved) {
    first.r.total_iterations = first.r.iterations;
    return first.r;
  }
  Attempt cold = attempt(m, nullptr, options);
  PointResult& kept = cold.r;  // the default guess's attempt, solved or not
  kept.start = "default guess (neighbour failed)";
  kept.total_iterations = first.r.iterations + cold.r.iterations;
  kept.wall_time_s += first.r.wall_time_s;
  if (!cold.solved)
    kept.diagnosis = fmt::format("from the neighbour: {} ({}); from the default guess: {} ({})", first.r.status,
                                 first.r.diagnosis, cold.r.status, cold.r.diagnosis);
  return kept;
}

}  // namespace liftoff::trade
