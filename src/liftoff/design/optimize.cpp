#include "liftoff/design/optimize.hpp"
#include "liftoff/design/status.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <map>

#include "liftoff/flight/simulate.hpp"
#include "liftoff/outputs/orbital_elements.hpp"

namespace liftoff::design {
namespace {

constexpr double kDeg = constants::deg;

// Acceptance tolerance of a constraint row, in its physical unit (its family's rule).
double tolerance_of(const Constraint& c, const OrbitTarget& o) { return c.family->tolerance(c, o); }

bool within(double v, double lo, double hi, double tol) { return v >= lo - tol && v <= hi + tol; }

}  // namespace

OptimizationOutcome optimize(LaunchProblem& problem, Solver solver, const SolverOptions& options) {
  OptimizationOutcome out;
  const auto t0 = std::chrono::steady_clock::now();
  SolverOptions so = options;
  for (const auto& kv : problem.spec().ipopt_options) so.ipopt_options.insert(kv);  // optimize.ipopt
  out.solve = solve(problem, solver, so);
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const Mission& m = problem.mission();
  out.inputs = problem.inputs_at(out.solve.x);
  out.flight = flight::simulate(m, out.inputs);
  flight::SimulationOptions ref;
  ref.adaptive = true;
  ref.output_step_s = 0.25;
  out.reflown = flight::simulate(m, out.inputs, ref);

  if (out.flight.ok() && out.reflown.ok()) {
    out.insertion_position_error_m = (out.flight.final.r_eci - out.reflown.final.r_eci).norm();
    out.insertion_speed_error_m_s = std::abs(out.flight.final.v_eci.norm() - out.reflown.final.v_eci.norm());
    out.insertion_inclination_error_deg =
        std::abs(outputs::inclination(out.flight.final.r_eci, out.flight.final.v_eci) -
                 outputs::inclination(out.reflown.final.r_eci, out.reflown.final.v_eci)) / kDeg;
  }
  for (const auto& s : out.reflown.samples)
    out.reflown_max_dynamic_pressure_Pa = std::max(out.reflown_max_dynamic_pressure_Pa, s.dynamic_pressure_Pa);

  // Constraint rows: per-sample path constraints are reported as one row (their maximum);
  // on the re-flown trajectory the maximum over its dense samples.
  const auto& cons = problem.constraint_list();
  std::vector<double> values = out.flight.ok() ? problem.constraint_values(out.flight, out.inputs) : std::vector<double>(cons.size(), NAN);
  std::map<std::string, std::size_t> group_row;
  for (std::size_t i = 0; i < cons.size(); ++i) {
    const Constraint& c = cons[i];
    const double tol = tolerance_of(c, problem.spec().orbit);
    const bool ok = std::isfinite(values[i]) && within(values[i], c.lower, c.upper, tol);
    if (c.group.empty() || c.group == "orbit") {
      out.constraints.push_back({c.name, values[i], c.lower, c.upper, ok, NAN, false});
    } else {
      auto it = group_row.find(c.group);
      if (it == group_row.end()) {
        group_row[c.group] = out.constraints.size();
        out.constraints.push_back({c.group, values[i], c.lower, c.upper, ok, NAN, false});
      } else {
        auto& row = out.constraints[it->second];
        // The worst row of the group: the largest against an upper limit, the smallest against a lower one.
        row.value = std::isfinite(c.upper) ? std::max(row.value, values[i]) : std::min(row.value, values[i]);
        row.satisfied = row.satisfied && ok;
      }
    }
  }
  // Re-flown values: orbit and impact rows from its events and final state; path maxima from
  // its dense samples.
  if (out.reflown.ok()) {
    // The evaluator indexes path rows by fixed-step sample; on the dense re-flight each family
    // says what stands for them (path limits: the maxima over all its samples).
    // Padded (a copy) only where it has fewer samples than a row's index.
    flight::FlightResult<double> padded;
    const flight::FlightResult<double>* dense = &out.reflown;
    if (out.reflown.samples.size() < problem.required_samples()) {
      padded = out.reflown;
      padded.samples.resize(problem.required_samples());
      dense = &padded;
    }
    const std::vector<double> all = problem.constraint_values(*dense, out.inputs);
    std::size_t row = 0;
    std::map<std::string, bool> group_done;
    for (std::size_t i = 0; i < cons.size(); ++i) {
      const Constraint& c = cons[i];
      const bool grouped = !(c.group.empty() || c.group == "orbit");
      if (grouped && group_done[c.group]) continue;
      if (grouped) group_done[c.group] = true;
      const double v = c.family->reflown_value(c, ReflownContext{m, problem.spec(), out.reflown, all[i], values[i]});
      auto& r = out.constraints[row++];
      r.reflown_value = v;
      // Path maxima between the optimizer's nodes may exceed the bound slightly: 0.5 % is allowed.
      const double tol = grouped && std::isfinite(c.upper) ? 5e-3 * c.upper : tolerance_of(c, problem.spec().orbit);
      r.reflown_satisfied = within(v, c.lower, c.upper, tol);
    }
  }
  out.reflown_constraints_hold = out.reflown.ok();
  for (const auto& r : out.constraints) {
    if (!r.satisfied) out.violated.push_back(r.name);
    out.reflown_constraints_hold = out.reflown_constraints_hold && r.reflown_satisfied;
  }
  set_status(out);  // design/status.hpp: optimal / acceptable / reflight_failed / ...
  return out;
}

}  // namespace liftoff::design
