#include "liftoff/io/sequential_json.hpp"

#include <cmath>

#include "liftoff/io/flight_report.hpp"
#include "liftoff/io/outcome_json.hpp"

namespace liftoff::io {

nlohmann::json sequential_iteration_json(const sequential::Iteration& it) {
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
                      {"trajectory_warm_started", it.warm_started},
                      {"trajectory_cold_restart", it.cold_restart},
                      {"trajectory_continuation_steps", it.continuation_steps},
                      {"vehicle_enlargements", it.enlargements},
                      {"update_backtracks", it.backtracks},
                      {"relaxation", num(it.relaxation)},
                      {"trajectory_vf_minus_vi_m_s", num(it.trajectory_vf_minus_vi_m_s)},
                      {"wall_time_s", num(it.wall_time_s)}};
  j["stages"] = nlohmann::json::array();
  for (const auto& s : it.stages)
    j["stages"].push_back({{"name", s.name},
                           {"ideal_delta_v_m_s", num(s.ideal_delta_v_m_s)},
                           {"ignition_mass_bounded", s.ignition_mass_bounded},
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

nlohmann::json sequential_json(const sequential::SequentialResult& r) {
  nlohmann::json j = r.design_flown ? flight_json(r.design_flight, r.final_mission, r.design_inputs) : nlohmann::json::object();
  j["status"] = std::string(design::name_of(r.status));
  j["method"] = "sequential";
  j["message"] = r.message;
  j["iterations"] = int(r.history.size());
  j["stopped_iteration"] = r.stopped_iteration;
  j["stopped_step"] = std::string(design::name_of(r.stopped_step));
  j["cause"] = r.cause;
  j["initial_losses_source"] = r.initial_losses_source;
  j["boosters_held_at_file_size"] = r.boosters_held;
  j["wall_time_s"] = r.wall_time_s;
  j["design_flown_with_design_payload"] = r.design_flown;
  if (r.last_problem) {
    const nlohmann::json last = outcome_json(*r.last_problem, r.last_outcome);
    nlohmann::json t = {{"status", last.value("status", "")}};
    for (const char* key : {"payload_mass_kg", "liftoff_mass_kg", "constraints", "violated_constraints", "verification", "solver"})
      if (last.contains(key)) t[key] = last[key];
    j["last_trajectory_optimization"] = t;
  }
  j["history"] = nlohmann::json::array();
  for (const auto& it : r.history) j["history"].push_back(sequential_iteration_json(it));
  return j;
}

}  // namespace liftoff::io
