#include "liftoff/io/iteration_history.hpp"

#include <fmt/format.h>

#include <cmath>

namespace liftoff::io {
namespace {

// A number to 10 significant digits; empty when not finite (no NaN in a result file).
std::string number(double v) { return std::isfinite(v) ? fmt::format("{:.10g}", v) : std::string(); }

}  // namespace

std::string iterations_csv(const design::SolveResult& solve) {
  std::string out = "iteration,objective,primal_infeasibility,dual_infeasibility,barrier_parameter,step_norm,"
                    "primal_step_size,line_search_trials,restoration\n";
  for (const auto& r : solve.history)
    out += fmt::format("{},{},{},{},{},{},{},{},{}\n", r.iteration, number(r.objective), number(r.primal_infeasibility),
                       number(r.dual_infeasibility), number(r.barrier_parameter), number(r.step_norm),
                       number(r.primal_step_size), r.line_search_trials, r.restoration ? 1 : 0);
  return out;
}

}  // namespace liftoff::io
