#include "liftoff/sequential/sequential.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "liftoff/design/launch_problem.hpp"
#include "liftoff/earth/constants.hpp"
#include "liftoff/design/optimize.hpp"
#include "liftoff/design/status.hpp"
#include "liftoff/flight/simulate.hpp"
#include "liftoff/sequential/trajectory_step.hpp"

namespace liftoff::sequential {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Per-stage speed-budget losses of a flight: ideal increment minus |v| gained over the phases the flight
// books to the stage (stage_of_record; boosters count to the core they burn beside).
void stage_losses(const flight::FlightResult<double>& fl, int n, std::vector<StageIteration>* stages) {
  for (const auto& pr : fl.phases) {
    const int k = pr.stage_of_record;
    if (k < 0 || k >= n) continue;
    auto& s = (*stages)[k];
    s.flown_delta_v_m_s += pr.ideal_delta_v_m_s;
    s.speed_gain_m_s += pr.end.v_eci.norm() - pr.start.v_eci.norm();
    s.integrated_loss_m_s += (pr.end.losses - pr.start.losses).total_m_s();
  }
  for (auto& s : *stages) s.loss_m_s = s.flown_delta_v_m_s - s.speed_gain_m_s;
}

// A sized vehicle below this lift-off thrust-to-weight makes the update step back (halved towards the last losses).
constexpr double kMinLiftoffThrustToWeight = 1.1;

// Vacuum thrust over weight of the elements burning in the first phase (a sized vehicle below 1 cannot fly).
double liftoff_thrust_to_weight(const Mission& m, double liftoff_mass_kg) {
  if (m.phases.empty()) return 0;
  double thrust = 0;
  for (int e : m.phases.front().burning) {
    const auto& el = m.vehicle.elements[e];
    thrust += el.total_mass_flow_kg_s() * el.engine.exhaust_velocity_m_s;
  }
  return thrust / (liftoff_mass_kg * constants::g0_m_s2);
}

std::string violated_list(const design::OptimizationOutcome& out) {
  if (out.violated.empty()) return "";
  std::string s;
  for (std::size_t i = 0; i < out.violated.size() && i < 4; ++i) s += (i ? ", " : "") + out.violated[i];
  if (out.violated.size() > 4) s += fmt::format(" and {} more", out.violated.size() - 4);
  return "; violated: " + s;
}

}  // namespace

std::vector<double> estimate_initial_losses(const design::PosedMission& mission, std::string* source) {
  const int n = number_of_stages(mission);
  std::vector<StageIteration> st(n);
  bool ok = false;
  try {
    const auto fl = flight::simulate(mission, flight::nominal_inputs(mission));
    // Only a flight that comes near the target orbit measures its losses: within 5 % of the ideal V_f - V_i
    // and 100 km of the target altitude.
    const double ideal = ideal_velocity_gain_m_s(mission);
    const double gained = fl.final.v_eci.norm() - fl.initial.v_eci.norm();
    const bool near_orbit = std::abs(gained - ideal) < 0.05 * ideal &&
                            std::abs(fl.final.r_eci.norm() - mission.earth.equatorial_radius_m - *mission.problem.orbit.altitude_m) < 100e3;
    if (fl.ok() && near_orbit) {
      stage_losses(fl, n, &st);
      ok = true;
      for (const auto& s : st) ok = ok && std::isfinite(s.loss_m_s) && s.loss_m_s >= 0;
    }
  } catch (const std::exception&) {
    ok = false;
  }
  std::vector<double> losses;
  if (ok) {
    for (const auto& s : st) losses.push_back(s.loss_m_s);
    if (source) *source = "first flight";
    return losses;
  }
  // Loss model (docs/sequential.md): 18 % of the ideal V_f - V_i on the first stage (gravity and drag of the
  // atmospheric ascent), 4 % on each stage above.
  const double gain = ideal_velocity_gain_m_s(mission);
  for (int k = 0; k < n; ++k) losses.push_back((k == 0 ? 0.18 : 0.04) * gain);
  if (source) *source = "loss model";
  return losses;
}

namespace {

// The loop's state across iterations: the working vehicle, the losses, the solver settings, the anchors
// of the trajectory steps and the history of the payload error (docs/sequential.md).
struct Loop {
  Loop(const design::PosedMission& m, const SequentialOptions& o) : mission(m), opt(o) {}
  const design::PosedMission& mission;
  const SequentialOptions& opt;
  std::vector<staging::StageSpec> specs;
  int n = 0;                          // stages
  SequentialResult res;
  std::vector<double> losses, prev_losses;  // assumed per-stage losses, this and the last update
  double design_payload = 0;
  FairingBooking booking;
  double gain = 0;                    // V_f - V_i of the next sizing
  design::PosedMission work;          // the vehicle being sized, max payload
  design::SolverOptions so;
  design::Solver solver{};
  bool sized_once = false;
  int growing = 0, same_sign = 0;
  double prev_abs_error = NAN, prev_error = NAN;
  double w = 1.0;                     // the loss update factor
  // The last vehicle that flew and its optimum (warm start and continuation anchor of the next trajectory step);
  // before the first, the file's vehicle, solved only if a trajectory step needs a continuation anchor.
  std::unique_ptr<Anchor> anchor;
  design::PosedMission file_vehicle;
  std::unique_ptr<Anchor> file_anchor;
  bool file_anchor_tried = false;
  std::shared_ptr<const design::LaunchProblem> good_problem;  // the last accepted trajectory step
  design::OptimizationOutcome good_outcome;

  const Anchor* fallback() {
    if (!file_anchor_tried) {
      file_anchor_tried = true;
      file_anchor = solve_anchor(file_vehicle, solver, so);
    }
    return file_anchor.get();
  }
  void stop(int it, SequentialStatus status, SequentialStep step, const std::string& cause) {
    res.status = status;
    res.stopped_iteration = it;
    res.stopped_step = step;
    res.cause = cause;
    res.message = status == SequentialStatus::converged
                      ? fmt::format("converged after iteration {}", it)
                      : fmt::format("{} at iteration {}, step '{}': {}", design::name_of(status), it, design::name_of(step), cause);
  }
  // The update halved back towards the last losses.
  void halve_update() {
    for (int k = 0; k < n; ++k) losses[k] = prev_losses[k] + 0.5 * (losses[k] - prev_losses[k]);
  }
};

// The checks of the input and the loop's starting state: the first losses, the max-payload working mission
// and the solver settings of its trajectory steps.
void start_loop(Loop& L) {
  const design::PosedMission& mission = L.mission;
  const SequentialOptions& opt = L.opt;
  if (!mission.problem.present || mission.problem.objective != design::Objective::min_liftoff_mass)
    throw std::invalid_argument(fmt::format("{}: the sequential method needs an optimize section with objective "
                                            "min_liftoff_mass (the simultaneous case)", mission.source_file));
  L.specs = stage_specs(mission);
  if (number_of_boosters(mission) > 0) (void)parallel_vehicle(mission);  // refuses what it cannot stage
  L.n = int(L.specs.size());
  if (opt.max_iterations < 1) throw std::invalid_argument("the iteration limit must be at least 1");
  if (!(opt.relaxation > 0 && opt.relaxation <= 1)) throw std::invalid_argument("the relaxation must lie in (0, 1]");
  L.losses = opt.initial_losses_m_s;
  L.res.initial_losses_source = "options";
  if (L.losses.empty()) L.losses = estimate_initial_losses(mission, &L.res.initial_losses_source);
  if (int(L.losses.size()) != L.n)
    throw std::invalid_argument(fmt::format("{} initial stage losses given for {} stages", L.losses.size(), L.n));
  for (double l : L.losses)
    if (!std::isfinite(l)) throw std::invalid_argument("initial stage losses must be finite");

  L.design_payload = mission.vehicle.payload_mass_kg;
  L.booking = fairing_booking(mission);
  L.gain = ideal_velocity_gain_m_s(mission);
  L.work = mission;
  L.work.problem.objective = design::Objective::max_payload;
  L.work.problem.sized_elements.clear();
  L.work.vehicle.payload_mass_kg = L.design_payload;
  L.so.max_iterations = opt.inner_max_iterations > 0 ? opt.inner_max_iterations : mission.problem.max_iterations;
  L.so.tolerance = mission.problem.tolerance;
  L.so.verbose = opt.inner_verbose;
  L.solver = opt.solver.value_or(mission.problem.solver);
  L.w = opt.relaxation;
  L.file_vehicle = L.work;
}

// What one iteration's sizing and trajectory step produced.
struct Attempt {
  design::OptimizationOutcome out;
  std::string threw;
  std::vector<double> dv_star;
  staging::ParallelStagingResult sized;
  bool sizing_ok = false;
  std::string sizing_error;
  int trajectory_backtracks = 0;
  bool edge_stop = false;  // stopped at the feasible edge of what the trajectory step flies
};

// (a) Sizing with the current losses; an infeasible sizing (or one below the lift-off thrust-to-weight)
// is retried with the update halved back towards the last losses.
void size_vehicle(Loop& L, Iteration& rec, Attempt& a) {
  a.sizing_ok = false;
  for (int back = 0; back < 6 && !a.sizing_ok; ++back) {
    try {
      a.sized = size_with_losses(L.mission, L.gain, L.losses, &a.dv_star, L.opt.thrust_to_weight);
      Mission trial = L.work;
      apply_sizing(a.sized, trial);
      const double twr = liftoff_thrust_to_weight(trial, a.sized.serial.liftoff_mass_kg);
      a.sizing_ok = twr >= kMinLiftoffThrustToWeight || L.prev_losses.empty();
      if (!a.sizing_ok)
        a.sizing_error = fmt::format("vacuum thrust-to-weight {:.3f} at {:.0f} kg", twr, a.sized.serial.liftoff_mass_kg);
    } catch (const std::invalid_argument& e) {
      a.sizing_error = e.what();
    }
    if (a.sizing_ok || L.prev_losses.empty()) break;
    ++rec.backtracks;
    L.halve_update();
  }
}

// After a failed trajectory step: halve the update, stop at the feasible edge, or enlarge the vehicle.
// Returns whether to try again.
bool retry_after_failure(Loop& L, int it, Iteration& rec, Attempt& a) {
  const SequentialOptions& opt = L.opt;
  // Halving applies once the loop has met the edge of what the trajectory step flies, i.e. after an earlier
  // enlargement: an update that crosses that edge again is halved instead of enlarging the vehicle, which made
  // Minotaur I cycle (2- and 3-cycles); before any enlargement the vehicle is enlarged as before (Case II).
  bool recent_enlargement = false;
  for (const auto& h : L.res.history) recent_enlargement = recent_enlargement || h.enlargements > 0;
  if (!L.prev_losses.empty() && recent_enlargement && a.trajectory_backtracks < opt.trajectory_backtracks) {
    ++a.trajectory_backtracks;
    ++rec.backtracks;
    L.halve_update();
    if (opt.verbose)
      std::fprintf(stderr, "sequential %3d: trajectory step ended '%s' for a %.1f kg vehicle; halving the update\n", it,
                   a.out.status.c_str(), a.sized.serial.liftoff_mass_kg);
    return true;
  }
  // The halvings are used up and the last vehicle that flew carried more than the design payload: the loop
  // stops at that feasible edge ("stalled") instead of enlarging, which restarted the cycle (Minotaur I).
  if (!L.prev_losses.empty() && recent_enlargement && opt.trajectory_backtracks > 0 && std::isfinite(L.prev_error) &&
      L.prev_error > 0) {
    a.edge_stop = true;
    return false;
  }
  if (rec.enlargements >= opt.enlargements) return false;
  // The sized vehicle cannot fly the orbit under the constraints: enlarge it (more assumed loss).
  // Geometric steps (f, 2f, 4f, ... of dv_k*): a vehicle far too small for its losses (a low thrust-to-weight
  // upper stage) is reached in a few steps, a nearly right one is not grown much.
  ++rec.enlargements;
  const double step_fraction = opt.enlargement_fraction * std::ldexp(1.0, rec.enlargements - 1);
  for (int k = 0; k < L.n; ++k) L.losses[k] += step_fraction * a.dv_star[k];
  if (opt.verbose)
    std::fprintf(stderr, "sequential %3d: trajectory step ended '%s' for a %.1f kg vehicle; enlarging it\n", it,
                 a.out.status.c_str(), a.sized.serial.liftoff_mass_kg);
  return true;
}

// (a) Sizing, then (b) the trajectory of the fixed vehicle for maximum payload. A sizing that is
// infeasible is retried with the update halved back towards the last losses; a trajectory step that
// does not end optimal is retried from the file's steering, then with a larger vehicle.
// A trajectory step that fails after an update first halves that update (towards the last vehicle that
// flew), up to opt.trajectory_backtracks times; then, or in the first iteration, the vehicle is enlarged.
Attempt size_and_fly(Loop& L, int it, Iteration& rec) {
  Attempt a;
  for (;;) {
    size_vehicle(L, rec, a);
    if (!a.sizing_ok) break;
    apply_sizing(a.sized, L.work);
    L.sized_once = true;
    const double twr = liftoff_thrust_to_weight(L.work, a.sized.serial.liftoff_mass_kg);
    if (twr <= 1.0) {
      a.out = design::OptimizationOutcome{};
      a.out.status = "not attempted";
      a.threw = fmt::format("the sized vehicle cannot lift off: vacuum thrust-to-weight {:.3f} at {:.0f} kg", twr,
                            a.sized.serial.liftoff_mass_kg);
      break;
    }
    // The vehicle continuation only in iteration 1 (from the file's vehicle), where no earlier steering exists;
    // later iterations keep the warm and cold starts (a continuation there found poor local optima on Case II).
    const TrajectoryStep step = it == 1 ? solve_trajectory(L.work, nullptr, [&L] { return L.fallback(); }, L.solver, L.so)
                                        : solve_trajectory(L.work, L.anchor.get(), nullptr, L.solver, L.so, 0);
    a.out = step.outcome;
    a.threw = step.threw;
    if (step.problem) {
      L.res.last_problem = step.problem;
      L.res.last_outcome = a.out;
    }
    rec.warm_started = step.warm_started;
    rec.cold_restart = step.cold_restart;
    rec.continuation_steps = step.continuation_steps;
    if (step.ok()) {
      L.anchor = std::make_unique<Anchor>(step.anchor());
      L.good_problem = step.problem;
      L.good_outcome = a.out;
      break;
    }
    if (!retry_after_failure(L, it, rec, a)) break;
  }
  return a;
}

// The sized stages of the iteration into its record.
void record_sizing(const Loop& L, const Attempt& a, Iteration& rec) {
  const auto& serial = a.sized.serial;
  rec.liftoff_mass_kg = serial.liftoff_mass_kg;
  if (L.booking.present)
    rec.fairing_jettison_fraction =
        fairing_spec(L.mission, L.booking, serial.stages[L.booking.stage_index].propellant_mass_kg, &a.sized.boosters)
            .jettison_fraction_of_stage_propellant;
  for (int k = 0; k < L.n; ++k) {
    StageIteration s;
    s.name = L.specs[k].name;
    s.ideal_delta_v_m_s = a.dv_star[k];
    s.ignition_mass_bounded = std::find(serial.active_ignition_bounds.begin(), serial.active_ignition_bounds.end(), k) !=
                              serial.active_ignition_bounds.end();
    s.assumed_loss_m_s = L.losses[k];
    s.delta_v_m_s = serial.stages[k].delta_v_m_s;
    s.structural_mass_kg = serial.stages[k].structural_mass_kg;
    s.propellant_mass_kg = serial.stages[k].propellant_mass_kg;
    s.initial_mass_kg = serial.stages[k].initial_mass_kg;
    rec.stages.push_back(s);
  }
}

// The stops of an iteration whose sizing or trajectory step failed; true when the loop stopped.
bool stopped_by_failure(Loop& L, int it, Iteration& rec, const Attempt& a, Clock::time_point t0) {
  const auto& out = a.out;
  if (!a.sizing_ok) {
    rec.inner_status = "sizing infeasible";
    rec.wall_time_s = seconds_since(t0);
    L.res.history.push_back(rec);
    L.stop(it, SequentialStatus::diverged, SequentialStep::sizing, fmt::format("the stages cannot deliver the required delta-v ({})", a.sizing_error));
    return true;
  }
  rec.inner_status = out.status;
  rec.inner_iterations = out.solve.iterations;
  if (a.edge_stop) {
    rec.wall_time_s = seconds_since(t0);
    L.res.history.push_back(rec);
    L.res.last_problem = L.good_problem;  // the final design stays the last vehicle that flew
    L.res.last_outcome = L.good_outcome;
    L.stop(it, SequentialStatus::stalled, SequentialStep::trajectory,
           fmt::format("the update towards the design payload sizes vehicles the trajectory step cannot fly (last tried "
                       "{:.0f} kg, '{}', after {} halving(s) of the update back to the last losses); the last vehicle that "
                       "flew (iteration {}) carries {:+.3f} % of the design payload (tolerance {:.3f} %), a feasible design",
                       rec.liftoff_mass_kg, out.status, a.trajectory_backtracks, it - 1, 100 * L.prev_error,
                       100 * L.opt.payload_tolerance));
    return true;
  }
  if (design::accepted(out.status) && out.flight.ok()) return false;
  rec.wall_time_s = seconds_since(t0);
  L.res.history.push_back(rec);
  L.res.final_mission = L.work;
  const std::string tried =
      fmt::format("{}{}{} halving(s) of the update and {} enlargement(s) of the vehicle",
                  rec.cold_restart ? "a cold restart, " : "",
                  rec.continuation_steps > 0 ? fmt::format("a vehicle continuation (failed at step {}), ", rec.continuation_steps) : "",
                  rec.backtracks, rec.enlargements);
  if (out.status == "not attempted")
    L.stop(it, SequentialStatus::diverged, SequentialStep::trajectory, a.threw);
  else if (!a.threw.empty())
    L.stop(it, SequentialStatus::failed, SequentialStep::trajectory, fmt::format("the max-payload optimisation of the {:.0f} kg vehicle threw: {} (after {})",
                                                   rec.liftoff_mass_kg, a.threw, tried));
  else
    L.stop(it, SequentialStatus::failed, SequentialStep::trajectory,
           fmt::format("the max-payload optimisation of the {:.0f} kg vehicle ended '{}' after {} solver iterations ({}){}"
                       " (after {})", rec.liftoff_mass_kg, out.status, out.solve.iterations, out.solve.message,
                       violated_list(out), tried));
  return true;
}

// (c) An accepted trajectory: its payload error and per-stage losses, and the design's steering (that of
// this optimum, for the final re-flight with the design payload).
void take_trajectory(Loop& L, const design::OptimizationOutcome& out, Iteration& rec) {
  rec.payload_optimal_kg = out.inputs.payload_mass_kg;
  rec.payload_error = (rec.payload_optimal_kg - L.design_payload) / L.design_payload;
  const auto& fl = out.flight;
  rec.trajectory_vf_minus_vi_m_s = fl.final.v_eci.norm() - fl.initial.v_eci.norm();
  stage_losses(fl, L.n, &rec.stages);
  Mission flown = L.work;
  for (std::size_t p = 0; p < flown.phases.size(); ++p) {
    auto& ph = flown.phases[p];
    if (p < out.inputs.steering.size()) ph.steering.values = out.inputs.steering[p];
    if (ph.duration_kind == mission::DurationKind::free && p < out.inputs.duration_s.size())
      ph.duration_s = out.inputs.duration_s[p];
  }
  L.res.final_mission = flown;
}

// (e) Adaptive damping: the payload error changed sign (an overshoot): halve w; two iterations on the same
// side: grow it back by 1.5, up to the option's value.
void update_relaxation(Loop& L, const Iteration& rec) {
  const SequentialOptions& opt = L.opt;
  if (opt.adaptive_relaxation && std::isfinite(L.prev_error)) {
    if ((rec.payload_error > 0) != (L.prev_error > 0)) {
      L.w = std::max(opt.min_relaxation, 0.5 * L.w);
      L.same_sign = 0;
    } else if (++L.same_sign >= 2) {
      L.w = std::min(opt.relaxation, 1.5 * L.w);
    }
  }
  // A vehicle that had to be enlarged lies next to a size the trajectory step could not fly: the update from
  // it is halved too, so the loop approaches that edge instead of jumping back over it (a limit cycle).
  if (opt.adaptive_relaxation && rec.enlargements > 0) L.w = std::max(opt.min_relaxation, 0.5 * L.w);
}

// (d) The stopping rules after an accepted trajectory, then the update of the losses; true when the loop stopped.
bool stopped_or_updated(Loop& L, int it, Iteration& rec, Clock::time_point t0) {
  const SequentialOptions& opt = L.opt;
  const double abs_error = std::abs(rec.payload_error);
  const bool done = abs_error < opt.payload_tolerance;
  // Changes below 1 % of the tolerance are no movement: growth is counted above it, a fixed point below it.
  const double still = 0.01 * opt.payload_tolerance;
  L.growing = (std::isfinite(L.prev_abs_error) && abs_error > L.prev_abs_error + still) ? L.growing + 1 : 0;
  const bool stalled = !done && std::isfinite(L.prev_error) && std::abs(rec.payload_error - L.prev_error) < still;
  update_relaxation(L, rec);
  rec.relaxation = L.w;
  rec.wall_time_s = seconds_since(t0);
  L.res.history.push_back(rec);
  if (opt.verbose) {
    std::fprintf(stderr, "sequential %3d: lift-off %.1f kg, payload %.2f kg (error %+.4f %%), losses", it,
                 rec.liftoff_mass_kg, rec.payload_optimal_kg, 100 * rec.payload_error);
    for (const auto& s : rec.stages) std::fprintf(stderr, " %.1f", s.loss_m_s);
    std::fprintf(stderr, " m/s, w %.3f, %.2f s\n", L.w, rec.wall_time_s);
  }
  if (done) {
    L.stop(it, SequentialStatus::converged, SequentialStep::convergence_check, "");
    return true;
  }
  L.prev_abs_error = abs_error;
  L.prev_error = rec.payload_error;
  if (stalled) {
    L.stop(it, SequentialStatus::stalled, SequentialStep::convergence_check,
           fmt::format("the loop reached a fixed point {:+.3f} % from the design payload (tolerance {:.3f} %): at these "
                       "losses the sized vehicle and the flown one differ (the staging model's booking of the flight)",
                       100 * rec.payload_error, 100 * opt.payload_tolerance));
    return true;
  }
  if (L.growing >= opt.divergence_window) {
    L.stop(it, SequentialStatus::diverged, SequentialStep::convergence_check,
           fmt::format("the payload error grew {} iterations in a row (now {:+.3f} %, w = {:.3f})", L.growing,
                       100 * rec.payload_error, L.w));
    return true;
  }
  if (it == opt.max_iterations) {
    L.stop(it, SequentialStatus::iteration_limit, SequentialStep::convergence_check,
           fmt::format("no convergence in {} iterations (payload error {:+.3f} %)", it, 100 * rec.payload_error));
    return true;
  }
  // Update rule: the next sizing uses this trajectory's V_f - V_i and (damped) per-stage losses.
  L.gain = rec.trajectory_vf_minus_vi_m_s;
  L.prev_losses = L.losses;
  for (int k = 0; k < L.n; ++k) L.losses[k] += L.w * (rec.stages[k].loss_m_s - L.losses[k]);
  return false;
}

// One iteration of the loop: (a) sizing, (b) trajectory, (c) its losses, (d) the stopping rules and the
// update. True when the loop stopped.
bool iterate(Loop& L, int it) {
  const auto t0 = Clock::now();
  Iteration rec;
  rec.index = it;
  rec.ideal_gain_m_s = L.gain;
  rec.payload_design_kg = L.design_payload;
  const Attempt a = size_and_fly(L, it, rec);
  if (a.sizing_ok) {
    L.res.boosters_held = a.sized.held_groups;
    record_sizing(L, a, rec);
  }
  if (L.sized_once && L.res.final_mission.vehicle.elements.empty()) L.res.final_mission = L.work;
  if (stopped_by_failure(L, it, rec, a, t0)) return true;
  take_trajectory(L, a.out, rec);
  return stopped_or_updated(L, it, rec, t0);
}

}  // namespace

SequentialResult run(const design::PosedMission& mission, const SequentialOptions& opt) {
  const auto t_start = Clock::now();
  Loop L(mission, opt);
  start_loop(L);
  for (int it = 1; it <= opt.max_iterations; ++it)
    if (iterate(L, it)) break;
  SequentialResult& res = L.res;
  // The final design: the last sized vehicle flown with the design payload and its optimum's steering.
  if (L.sized_once) {
    const auto inputs = flight::nominal_inputs(res.final_mission);
    const auto flight = flight::simulate(res.final_mission, inputs);
    if (flight.ok()) {
      res.design_inputs = inputs;
      res.design_flight = flight;
      res.design_flown = true;
    }
  }
  res.wall_time_s = seconds_since(t_start);
  return std::move(res);
}

}  // namespace liftoff::sequential
