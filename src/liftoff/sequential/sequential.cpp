#include "liftoff/sequential/sequential.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "liftoff/design/launch_problem.hpp"
#include "liftoff/design/optimize.hpp"
#include "liftoff/flight/simulate.hpp"
#include "liftoff/io/flight_report.hpp"

namespace liftoff::sequential {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

int number_of_stages(const Mission& m) {
  int n = 0;
  for (const auto& e : m.vehicle.elements) {
    if (e.kind == vehicle::ElementKind::booster)
      throw std::invalid_argument(fmt::format("{}: the sequential method and optimal staging handle serial stages only "
                                              "(element '{}' is a booster)", m.source_file, e.name));
    ++n;
  }
  if (n == 0) throw std::invalid_argument(fmt::format("{}: the vehicle has no stages", m.source_file));
  return n;
}

bool burns(const flight::Phase& ph, int e) { return std::find(ph.burning.begin(), ph.burning.end(), e) != ph.burning.end(); }

// Fairing spec for the current estimate of the fairing stage's propellant.
staging::FairingSpec spec_for(const Mission& m, const FairingBooking& b, double mp) {
  return fairing_spec(m, b, mp);
}

double nominal_propellant(const Mission& m, int e) {
  const auto& el = m.vehicle.elements[e];
  return el.propellant_mass_kg(el.structural_mass_kg);
}

}  // namespace

std::vector<staging::StageSpec> stage_specs(const Mission& m) {
  const int n = number_of_stages(m);
  std::vector<staging::StageSpec> specs;
  for (int k = 0; k < n; ++k) {
    const auto& el = m.vehicle.elements[k];
    if (!(el.engine.mass_flow_kg_s > 0))
      throw std::invalid_argument(fmt::format("{}: stage '{}' has no mass flow", m.source_file, el.name));
    specs.push_back({el.name, el.engine.exhaust_velocity_m_s, el.structural_fraction});
  }
  return specs;
}

FairingBooking fairing_booking(const Mission& m) {
  FairingBooking b;
  if (!m.vehicle.fairing || m.vehicle.fairing->mass_kg <= 0) return b;
  const int n = number_of_stages(m);
  b.present = true;
  b.mass_kg = m.vehicle.fairing->mass_kg;
  int pj = -1;
  for (std::size_t p = 0; p < m.phases.size() && pj < 0; ++p)
    for (const auto& ev : m.phases[p].events)
      if (ev.kind == flight::EventKind::jettison_fairing) pj = int(p);
  if (pj < 0) {  // never dropped: carried to the end, i.e. part of the top stage's final mass
    b.stage_index = n - 1;
    b.at_burnout = true;
    return b;
  }
  int stage = -1;
  for (int e : m.phases[pj].burning)
    if (e < n) stage = std::max(stage, e);
  if (stage < 0) {
    // Dropped during a coast: after the burnout of the last stage that burnt before it.
    for (int p = pj; p >= 0 && stage < 0; --p)
      for (int e : m.phases[p].burning)
        if (e < n) stage = std::max(stage, e);
    b.stage_index = stage < 0 ? 0 : stage;
    b.at_burnout = stage >= 0;
    return b;
  }
  b.stage_index = stage;
  for (int p = 0; p <= pj; ++p) {
    const auto& ph = m.phases[p];
    if (!burns(ph, stage)) continue;
    if (ph.duration_kind == flight::DurationKind::burnout) b.at_burnout = true;
    else b.time_into_burn_s += ph.duration_s;  // fixed, or the initial guess of a free phase
  }
  return b;
}

double ideal_velocity_gain_m_s(const Mission& m) {
  if (!m.problem.orbit.altitude_m)
    throw std::invalid_argument(fmt::format("{}: optimize.target_orbit needs an altitude for the sequential method", m.source_file));
  const auto& e = m.earth;
  const double vf = std::sqrt(e.gm_m3_s2 / (e.equatorial_radius_m + *m.problem.orbit.altitude_m));
  const double vi = e.rotation_rad_s * e.equatorial_radius_m * std::cos(m.launch_site.latitude_rad);
  return vf - vi;
}

staging::FairingSpec fairing_spec(const Mission& m, const FairingBooking& b, double mp) {
  staging::FairingSpec f{b.mass_kg, b.stage_index, 1.0};
  if (!b.at_burnout) {
    const double mdot = m.vehicle.elements[b.stage_index].engine.mass_flow_kg_s;
    f.jettison_fraction_of_stage_propellant = mp > 0 ? std::clamp(b.time_into_burn_s * mdot / mp, 0.0, 1.0) : 1.0;
  }
  return f;
}

// The jettison fraction depends on the sized propellant of the fairing stage: iterate to consistency.
template <class Sizer>
static staging::StagingResult consistent_sizing(const Mission& m, Sizer&& size) {
  const FairingBooking b = fairing_booking(m);
  if (!b.present) return size(nullptr);
  double mp = nominal_propellant(m, b.stage_index);
  staging::StagingResult r;
  for (int i = 0; i < 100; ++i) {
    const staging::FairingSpec f = spec_for(m, b, mp);
    r = size(&f);
    const double mp_new = r.stages[b.stage_index].propellant_mass_kg;
    const bool done = std::abs(mp_new - mp) <= 1e-11 * std::max(1.0, mp);
    mp = mp_new;
    if (done || b.at_burnout) return r;
  }
  return r;
}

staging::StagingResult loss_free_staging(const Mission& m, double total_dv) {
  const auto specs = stage_specs(m);
  const double pl = m.vehicle.payload_mass_kg;
  return consistent_sizing(m, [&](const staging::FairingSpec* f) { return staging::optimal_staging(specs, total_dv, pl, f); });
}

staging::StagingResult size_with_losses(const Mission& m, double gain, const std::vector<double>& losses,
                                        std::vector<double>* dv_star) {
  const auto specs = stage_specs(m);
  if (losses.size() != specs.size())
    throw std::invalid_argument(fmt::format("{} stage losses given for {} stages", losses.size(), specs.size()));
  const double pl = m.vehicle.payload_mass_kg;
  std::vector<double> star;
  auto r = consistent_sizing(m, [&](const staging::FairingSpec* f) {
    const auto opt = staging::optimal_staging(specs, gain, pl, f);
    star.clear();
    std::vector<double> dv;
    for (std::size_t k = 0; k < specs.size(); ++k) {
      star.push_back(opt.stages[k].delta_v_m_s);
      dv.push_back(star.back() + losses[k]);
    }
    return staging::size_for_stage_delta_v(specs, dv, pl, f);
  });
  if (dv_star) *dv_star = star;
  return r;
}

SequentialResult run(const Mission& mission, const SequentialOptions& opt) {
  const auto t_start = Clock::now();
  if (!mission.problem.present || mission.problem.objective != design::Objective::min_liftoff_mass)
    throw std::invalid_argument(fmt::format("{}: the sequential method needs an optimize section with objective "
                                            "min_liftoff_mass (the simultaneous case)", mission.source_file));
  const auto specs = stage_specs(mission);
  const int n = int(specs.size());
  std::vector<double> losses = opt.initial_losses_m_s;
  if (losses.empty()) {
    const double defaults[] = {1500.0, 300.0, 100.0};
    for (int k = 0; k < n; ++k) losses.push_back(k < 3 ? defaults[k] : 100.0);
  }
  if (int(losses.size()) != n)
    throw std::invalid_argument(fmt::format("{} initial stage losses given for {} stages", losses.size(), n));
  for (double l : losses)
    if (!std::isfinite(l)) throw std::invalid_argument("initial stage losses must be finite");
  if (opt.max_iterations < 1) throw std::invalid_argument("the iteration limit must be at least 1");
  if (!(opt.relaxation > 0 && opt.relaxation <= 1)) throw std::invalid_argument("the relaxation must lie in (0, 1]");

  const double design_payload = mission.vehicle.payload_mass_kg;
  const FairingBooking booking = fairing_booking(mission);
  double gain = ideal_velocity_gain_m_s(mission);

  Mission work = mission;
  work.problem.objective = design::Objective::max_payload;
  work.problem.sized_elements.clear();
  design::SolverOptions so;
  so.max_iterations = opt.inner_max_iterations > 0 ? opt.inner_max_iterations : mission.problem.max_iterations;
  so.tolerance = mission.problem.tolerance;
  so.verbose = opt.inner_verbose;
  const std::string solver = opt.solver.empty() ? mission.problem.solver : opt.solver;

  SequentialResult res;
  bool sized_once = false;
  int growing = 0;
  double prev_abs_error = NAN;
  for (int it = 1; it <= opt.max_iterations; ++it) {
    const auto t0 = Clock::now();
    Iteration rec;
    rec.index = it;
    rec.ideal_gain_m_s = gain;
    rec.payload_design_kg = design_payload;
    // (a) Sizing.
    staging::StagingResult sized;
    std::vector<double> dv_star;
    try {
      sized = size_with_losses(mission, gain, losses, &dv_star);
    } catch (const std::invalid_argument& e) {
      rec.inner_status = "sizing infeasible";
      rec.wall_time_s = seconds_since(t0);
      res.history.push_back(rec);
      res.status = "diverged";
      res.message = fmt::format("diverged after iteration {}: the sizing is infeasible ({})", it, e.what());
      break;
    }
    rec.liftoff_mass_kg = sized.liftoff_mass_kg;
    if (booking.present)
      rec.fairing_jettison_fraction =
          fairing_spec(mission, booking, sized.stages[booking.stage_index].propellant_mass_kg).jettison_fraction_of_stage_propellant;
    for (int k = 0; k < n; ++k) {
      StageIteration s;
      s.name = specs[k].name;
      s.ideal_delta_v_m_s = dv_star[k];
      s.assumed_loss_m_s = losses[k];
      s.delta_v_m_s = sized.stages[k].delta_v_m_s;
      s.structural_mass_kg = sized.stages[k].structural_mass_kg;
      s.propellant_mass_kg = sized.stages[k].propellant_mass_kg;
      s.initial_mass_kg = sized.stages[k].initial_mass_kg;
      rec.stages.push_back(s);
      work.vehicle.elements[k].structural_mass_kg = sized.stages[k].structural_mass_kg;
    }
    work.vehicle.payload_mass_kg = design_payload;
    sized_once = true;
    res.final_mission = work;

    // (b) Trajectory optimisation of the fixed vehicle for maximum payload.
    // A warm start that does not end optimal is retried once from the file's initial steering.
    design::OptimizationOutcome out;
    std::string error;
    for (int attempt = 0; attempt < 2; ++attempt) {
      Mission trial = work;
      if (attempt == 1) {
        if (it == 1) break;  // the first iteration already starts from the file's steering
        for (std::size_t p = 0; p < trial.phases.size(); ++p) {
          trial.phases[p].steering = mission.phases[p].steering;
          trial.phases[p].duration_s = mission.phases[p].duration_s;
        }
        rec.cold_restart = true;
      }
      try {
        design::LaunchProblem problem(trial);
        out = design::optimize(problem, solver, so);
        res.last_trajectory = design::outcome_json(problem, out);
        error.clear();
      } catch (const std::exception& e) {
        error = e.what();
        out.status = "failed";
      }
      if (out.status == "optimal" && out.flight.ok()) break;
    }
    if (!error.empty()) {
      rec.inner_status = "failed";
      rec.wall_time_s = seconds_since(t0);
      res.history.push_back(rec);
      res.status = "failed";
      res.message = fmt::format("failed at iteration {}: the trajectory optimisation threw: {}", it, error);
      break;
    }
    rec.inner_status = out.status;
    rec.inner_iterations = out.solve.iterations;
    if (out.status != "optimal" || !out.flight.ok()) {
      rec.wall_time_s = seconds_since(t0);
      res.history.push_back(rec);
      res.status = "failed";
      res.message = fmt::format("failed at iteration {}: the trajectory optimisation ended '{}' ({})", it, out.status,
                                out.solve.message);
      break;
    }
    rec.payload_optimal_kg = out.inputs.payload_mass_kg;
    rec.payload_error = (rec.payload_optimal_kg - design_payload) / design_payload;
    const auto& fl = out.flight;
    rec.trajectory_vf_minus_vi_m_s = fl.final.v_eci.norm() - fl.initial.v_eci.norm();

    // (c) Per-stage losses of that trajectory: ideal increment minus the speed actually gained
    // over the phases the flight books to the stage (coasts included).
    for (std::size_t p = 0; p < fl.phases.size(); ++p) {
      const auto& pr = fl.phases[p];
      const int k = pr.stage_of_record;
      if (k < 0 || k >= n) continue;
      auto& s = rec.stages[k];
      s.flown_delta_v_m_s += pr.ideal_delta_v_m_s;
      s.speed_gain_m_s += pr.end.v_eci.norm() - pr.start.v_eci.norm();
      s.integrated_loss_m_s += (pr.end.losses - pr.start.losses).total_m_s();
    }
    for (auto& s : rec.stages) s.loss_m_s = s.flown_delta_v_m_s - s.speed_gain_m_s;

    // Warm start of the next trajectory optimisation: the steering (and free durations) of this optimum.
    for (std::size_t p = 0; p < work.phases.size(); ++p) {
      auto& ph = work.phases[p];
      if (ph.steering.kind == flight::SteeringKind::pitch_yaw) {
        ph.steering.pitch_rad = out.inputs.pitch_rad[p];
        ph.steering.yaw_rad = out.inputs.yaw_rad[p];
      }
      if (ph.duration_kind == flight::DurationKind::free) ph.duration_s = out.inputs.duration_s[p];
    }
    res.final_mission = work;
    rec.wall_time_s = seconds_since(t0);
    res.history.push_back(rec);
    if (opt.verbose)
      std::fprintf(stderr, "sequential %3d: lift-off %.1f kg, payload %.2f kg (error %+.4f %%), losses", it,
                   rec.liftoff_mass_kg, rec.payload_optimal_kg, 100 * rec.payload_error);
    if (opt.verbose) {
      for (const auto& s : rec.stages) std::fprintf(stderr, " %.1f", s.loss_m_s);
      std::fprintf(stderr, " m/s, %.2f s\n", rec.wall_time_s);
    }

    // (d) Stopping rules.
    const double abs_error = std::abs(rec.payload_error);
    if (abs_error < opt.payload_tolerance) {
      res.status = "converged";
      res.message = fmt::format("converged after iteration {}", it);
      break;
    }
    growing = (std::isfinite(prev_abs_error) && abs_error > prev_abs_error) ? growing + 1 : 0;
    prev_abs_error = abs_error;
    if (growing >= opt.divergence_window) {
      res.status = "diverged";
      res.message = fmt::format("diverged after iteration {}: the payload error grew {} iterations in a row", it, growing);
      break;
    }
    if (it == opt.max_iterations) {
      res.status = "iteration_limit";
      res.message = fmt::format("no convergence in {} iterations", it);
      break;
    }
    // Update rule: the next sizing uses this trajectory's V_f - V_i and (relaxed) per-stage losses.
    gain = rec.trajectory_vf_minus_vi_m_s;
    for (int k = 0; k < n; ++k) losses[k] += opt.relaxation * (rec.stages[k].loss_m_s - losses[k]);
  }

  // The final design: the last sized vehicle flown with the design payload and its optimum's steering.
  if (sized_once) {
    const auto inputs = flight::nominal_inputs(res.final_mission);
    const auto flight = flight::simulate(res.final_mission, inputs);
    if (flight.ok()) {
      res.design = io::flight_json(flight, res.final_mission, inputs);
      res.design_flown = true;
    }
  }
  res.wall_time_s = seconds_since(t_start);
  return res;
}

nlohmann::json iteration_json(const Iteration& it) {
  auto num = [](double v) -> nlohmann::json { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json j = {{"iteration", it.index},
                      {"ideal_vf_minus_vi_m_s", num(it.ideal_gain_m_s)},
                      {"fairing_jettison_fraction", num(it.fairing_jettison_fraction)},
                      {"liftoff_mass_kg", num(it.liftoff_mass_kg)},
                      {"payload_design_kg", num(it.payload_design_kg)},
                      {"payload_optimal_kg", num(it.payload_optimal_kg)},
                      {"payload_error", num(it.payload_error)},
                      {"trajectory_status", it.inner_status},
                      {"trajectory_solver_iterations", it.inner_iterations},
                      {"trajectory_cold_restart", it.cold_restart},
                      {"trajectory_vf_minus_vi_m_s", num(it.trajectory_vf_minus_vi_m_s)},
                      {"wall_time_s", num(it.wall_time_s)}};
  j["stages"] = nlohmann::json::array();
  for (const auto& s : it.stages)
    j["stages"].push_back({{"name", s.name},
                           {"ideal_delta_v_m_s", num(s.ideal_delta_v_m_s)},
                           {"assumed_loss_m_s", num(s.assumed_loss_m_s)},
                           {"delta_v_m_s", num(s.delta_v_m_s)},
                           {"structural_mass_kg", num(s.structural_mass_kg)},
                           {"propellant_mass_kg", num(s.propellant_mass_kg)},
                           {"initial_mass_kg", num(s.initial_mass_kg)},
                           {"flown_delta_v_m_s", num(s.flown_delta_v_m_s)},
                           {"speed_gain_m_s", num(s.speed_gain_m_s)},
                           {"loss_m_s", num(s.loss_m_s)},
                           {"integrated_loss_m_s", num(s.integrated_loss_m_s)}});
  return j;
}

nlohmann::json result_json(const SequentialResult& r) {
  nlohmann::json j = r.design_flown ? r.design : nlohmann::json::object();
  j["status"] = r.status;
  j["method"] = "sequential";
  j["message"] = r.message;
  j["iterations"] = int(r.history.size());
  j["wall_time_s"] = r.wall_time_s;
  j["design_flown_with_design_payload"] = r.design_flown;
  if (!r.last_trajectory.is_null()) {
    nlohmann::json t = {{"status", r.last_trajectory.value("status", "")}};
    for (const char* key : {"payload_mass_kg", "liftoff_mass_kg", "constraints", "violated_constraints", "verification", "solver"})
      if (r.last_trajectory.contains(key)) t[key] = r.last_trajectory[key];
    j["last_trajectory_optimization"] = t;
  }
  j["history"] = nlohmann::json::array();
  for (const auto& it : r.history) j["history"].push_back(iteration_json(it));
  return j;
}

}  // namespace liftoff::sequential
