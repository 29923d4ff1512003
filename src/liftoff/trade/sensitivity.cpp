#include "liftoff/trade/sensitivity.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>

#include "liftoff/design/status.hpp"
#include "liftoff/earth/constants.hpp"
#include "liftoff/flight/simulate.hpp"

namespace liftoff::trade {
namespace {

using design::Constraint;
using design::LaunchProblem;
using design::Objective;

// Display unit of a physical unit written in a constraint name: factor = display per SI.
struct DisplayUnit {
  const char* si;
  const char* shown;
  double per_si;  // display value = SI value * per_si
};
constexpr DisplayUnit kUnits[] = {
    {"[m]", "km", 1e-3}, {"[rad]", "deg", 1.0 / constants::deg}, {"[Pa]", "kPa", 1e-3},
    {"[Pa rad]", "Pa deg", 1.0 / constants::deg}, {"[m/s]", "m/s", 1.0}, {"[m/s^2]", "m/s^2", 1.0},
    {"[kg]", "kg", 1.0}, {"[s]", "s", 1.0}, {"[rad/s]", "deg/s", 1.0 / constants::deg}, {"[W/m^2]", "W/m^2", 1.0}};

DisplayUnit unit_of(const std::string& name) {
  for (const auto& u : kUnits)
    if (name.find(u.si) != std::string::npos) return u;
  return {"", "1", 1.0};
}

std::string shown_name(std::string name, const DisplayUnit& u) {
  const auto p = u.si[0] ? name.find(u.si) : std::string::npos;
  if (p != std::string::npos) name.replace(p, std::string(u.si).size(), fmt::format("[{}]", u.shown));
  return name;
}

// The objective in physical units: its value, and sign (+1 minimised, -1 maximised).
struct ObjectiveQuantity {
  double value = 0.0, sign = 1.0;
};

ObjectiveQuantity objective_quantity(const design::ProblemSpec& spec, const flight::FlightResult<double>& f,
                                     const flight::FlightInputs<double>& in) {
  switch (spec.objective) {
    case Objective::min_liftoff_mass: return {f.liftoff_mass_kg, 1.0};
    case Objective::max_payload: return {in.payload_mass_kg, -1.0};
    case Objective::max_final_mass: return {f.final.mass_kg, -1.0};
  }
  return {};
}

// Lagrangian Q + sum mu_i g_i at x for the mission with payload `payload_kg` (NaN if the rows
// do not line up with the optimum's).
double lagrangian_at_payload(const LaunchProblem& base, const Eigen::VectorXd& x, const std::vector<double>& mu,
                             double payload_kg) {
  Mission m = base.mission();
  m.vehicle.payload_mass_kg = payload_kg;
  const LaunchProblem p(m, base.spec());
  if (p.constraint_list().size() != mu.size() || p.num_variables() != x.size()) return NAN;
  const auto in = p.inputs_at(x);
  const auto f = flight::simulate(p.mission(), in);
  if (!f.ok()) return NAN;
  const auto g = p.constraint_values(f, in);
  double l = objective_quantity(p.spec(), f, in).value;
  for (std::size_t i = 0; i < mu.size(); ++i) l += mu[i] * g[i];
  return l;
}

}  // namespace

std::vector<Sensitivity> sensitivities(const LaunchProblem& problem, const design::OptimizationOutcome& o) {
  std::vector<Sensitivity> out;
  const auto& lambda = o.solve.constraint_multipliers;
  const auto& cons = problem.constraint_list();
  if (!design::accepted(o.status) || lambda.size() != static_cast<long>(cons.size()) || !o.flight.ok()) return out;
  const Mission& m = problem.mission();
  const ObjectiveQuantity q = objective_quantity(problem.spec(), o.flight, o.inputs);
  // The solver minimises f = sign * Q / F; F from the two values at the optimum.
  const double f_scaled = o.solve.objective;
  if (!(std::abs(f_scaled) > 0.0)) return out;
  const double F = q.value / (q.sign * f_scaled);
  const std::string qunit = "kg";

  // Physical multipliers mu_i (Q + sum mu_i g_i is stationary); d Q* / d b_i = -mu_i.
  std::vector<double> mu(cons.size());
  for (std::size_t i = 0; i < cons.size(); ++i) mu[i] = q.sign * F * lambda(long(i)) / cons[i].scale;

  // Rows of one group (a path limit on every sample) share one bound: their prices add up.
  std::map<std::string, std::size_t> group_entry;
  std::vector<double> lambda_sum;
  for (std::size_t i = 0; i < cons.size(); ++i) {
    const Constraint& c = cons[i];
    // Continuity defects are the transcription's, not bounds the user set: no price.
    if (!c.family->priced()) continue;
    const bool grouped = !(c.group.empty() || c.group == "orbit");
    const std::string name = grouped ? c.group : c.name;
    const bool equality = c.lower == c.upper;
    const DisplayUnit u = unit_of(name);
    std::size_t k = out.size();
    if (grouped && group_entry.count(name)) k = group_entry[name];
    if (k == out.size()) {
      Sensitivity s;
      s.constraint = shown_name(name, u);
      s.equality = equality;
      s.bound_unit = u.shown;
      s.unit = fmt::format("{}/{}", qunit, u.shown);
      out.push_back(s);
      lambda_sum.push_back(0.0);
      if (grouped) group_entry[name] = k;
    }
    // Upper bound active when lambda > 0 (IPOPT), lower when lambda < 0.
    const double l = lambda(long(i));
    const double bound = equality ? c.lower : (l >= 0 ? c.upper : c.lower);
    out[k].bound = std::isfinite(bound) ? bound * u.per_si : out[k].bound;
    out[k].derivative += -mu[i] / u.per_si;
    lambda_sum[k] += std::abs(l);
  }
  // Keep targets and limits whose multiplier is not the interior-point residue.
  std::vector<Sensitivity> active;
  for (std::size_t k = 0; k < out.size(); ++k)
    if (out[k].equality || lambda_sum[k] > 1e-6 * std::abs(f_scaled)) active.push_back(out[k]);

  // Payload: a parameter, not a bound; d Q* / d m_PL = d L / d m_PL at the optimum.
  if (problem.spec().objective != Objective::max_payload) {
    const double p0 = m.vehicle.payload_mass_kg;
    const double h = std::max(1.0, 1e-3 * p0);
    try {
      const double lp = lagrangian_at_payload(problem, o.solve.x, mu, p0 + h);
      const double lm = lagrangian_at_payload(problem, o.solve.x, mu, p0 - h);
      if (std::isfinite(lp) && std::isfinite(lm))
        active.push_back({"payload mass [kg]", p0, "kg", (lp - lm) / (2 * h), qunit + "/kg", true});
    } catch (const std::exception&) {
      // A perturbed payload whose initial guess does not fly: no entry.
    }
  }
  return active;
}

nlohmann::json sensitivities_json(const std::vector<Sensitivity>& s) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& e : s)
    j.push_back({{"constraint", e.constraint}, {"bound", e.bound}, {"bound_unit", e.bound_unit},
                 {"derivative", e.derivative}, {"unit", e.unit}, {"kind", e.equality ? "target" : "limit"}});
  return j;
}

nlohmann::json sensitivities_json(const LaunchProblem& problem, const design::OptimizationOutcome& outcome) {
  return sensitivities_json(sensitivities(problem, outcome));
}

std::string sensitivities_table(const nlohmann::json& list, const std::string& objective_name) {
  if (!list.is_array() || list.empty()) return "";
  std::string t = fmt::format("\n  price of each constraint (d {} / d bound, first order):\n", objective_name);
  for (const auto& e : list)
    t += fmt::format("    {:<44} {:>12.6g} {:<6} {:>+14.6g} {}\n", e["constraint"].get<std::string>(), e["bound"].get<double>(),
                     e["bound_unit"].get<std::string>(), e["derivative"].get<double>(), e["unit"].get<std::string>());
  return t;
}

}  // namespace liftoff::trade
