#pragma once
// The sequential staging-trajectory method (Koch 2019 as described by Ko et al., sec. II.B, and
// ../shared/reference/README.md section 3), the baseline the simultaneous method is compared with:
//   size the stages by optimal staging for the ideal V_f - V_i plus assumed per-stage losses,
//   optimise the trajectory of that fixed vehicle for maximum payload, take its per-stage losses,
//   repeat until the trajectory's payload agrees with the design payload within a tolerance.
// The update rule, the fairing booking and the loss definition are documented in docs/sequential.md.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "liftoff/mission/mission.hpp"
#include "liftoff/staging/optimal_staging.hpp"

namespace liftoff::sequential {

struct SequentialOptions {
  // Losses assumed by the first sizing, bottom stage first [m/s]. Empty: the default
  // {1500, 300, 100, 100, ...} (one entry per stage). Must have one entry per stage otherwise.
  std::vector<double> initial_losses_m_s;
  int max_iterations = 50;
  double payload_tolerance = 1e-3;   // |payload_opt - payload_design| / payload_design
  int divergence_window = 3;         // the error grows this many iterations in a row: "diverged"
  double relaxation = 1.0;           // loss_new = loss_old + relaxation (loss_traj - loss_old)
  std::string solver;                // empty: the mission's
  int inner_max_iterations = 0;      // 0: the mission's
  bool verbose = false;              // one line per iteration on stderr
  bool inner_verbose = false;        // the solver's iteration log of every trajectory optimisation
};

// How the fairing is dropped by the mission's flight sequence, in terms of one stage's burn.
struct FairingBooking {
  bool present = false;
  double mass_kg = 0.0;
  int stage_index = -1;          // the stage burning when the fairing goes (0-based)
  double time_into_burn_s = 0.0; // seconds of that stage's burn elapsed at jettison
  bool at_burnout = false;       // the jettison follows the stage's burnout (fraction 1)
};

// The staging view of a mission: one StageSpec per stage (boosters are refused).
// Throws std::invalid_argument if the mission has boosters or no stages.
std::vector<staging::StageSpec> stage_specs(const Mission& mission);
FairingBooking fairing_booking(const Mission& mission);

// The ideal V_f - V_i of the reference: sqrt(GM/(a + h_target)) minus omega_E a cos(latitude).
// Throws std::invalid_argument if the mission has no target altitude.
double ideal_velocity_gain_m_s(const Mission& mission);

// The fairing spec of a booking for a stage of propellant mass m_p (fraction = t mdot / m_p, <= 1).
staging::FairingSpec fairing_spec(const Mission& mission, const FairingBooking& booking, double stage_propellant_kg);

// Loss-free optimal staging of the mission's stages for the total ideal delta-v, the fairing booked as
// the flight drops it (the jettison fraction is iterated to consistency with the sized propellant).
staging::StagingResult loss_free_staging(const Mission& mission, double total_delta_v_m_s);

// Sizing for dv_k = dv_k* + loss_k with dv* the loss-free optimum of `ideal_gain_m_s`, the fairing
// booked consistently with the sized propellant. `dv_star` receives dv_k*.
staging::StagingResult size_with_losses(const Mission& mission, double ideal_gain_m_s,
                                        const std::vector<double>& losses_m_s, std::vector<double>* dv_star = nullptr);

struct StageIteration {
  std::string name;
  double ideal_delta_v_m_s = 0;      // dv_k* (loss-free optimum)
  double assumed_loss_m_s = 0;       // loss_k used in the sizing
  double delta_v_m_s = 0;            // dv_k = dv_k* + loss_k
  double structural_mass_kg = 0, propellant_mass_kg = 0, initial_mass_kg = 0;
  double flown_delta_v_m_s = 0;      // ideal increment in the trajectory optimum
  double speed_gain_m_s = 0;         // |v| gained during the stage's phases
  double loss_m_s = 0;               // flown_delta_v - speed_gain (the loss fed back)
  double integrated_loss_m_s = 0;    // eqs. 12-15 total over the stage's phases (for comparison)
};

struct Iteration {
  int index = 0;                      // 1-based
  double ideal_gain_m_s = 0;          // V_f - V_i used for dv*
  double fairing_jettison_fraction = 0;
  double liftoff_mass_kg = 0;         // sized vehicle with the design payload
  double payload_design_kg = 0;
  double payload_optimal_kg = NAN;    // max payload of the trajectory optimisation
  double payload_error = NAN;         // (opt - design) / design
  std::string inner_status;           // the trajectory optimisation's status, or "sizing infeasible"
  int inner_iterations = 0;
  bool cold_restart = false;          // the warm start failed; solved again from the file's steering
  double trajectory_vf_minus_vi_m_s = NAN;
  double wall_time_s = 0;
  std::vector<StageIteration> stages;
};

struct SequentialResult {
  std::string status;                 // converged, diverged, iteration_limit, failed
  std::string message;                // e.g. "converged after iteration 9", "diverged after iteration 6"
  std::vector<Iteration> history;
  double wall_time_s = 0;
  // The final design: the last sized vehicle (with the design payload) and the steering of its
  // trajectory optimum. `final_mission` has the sized structural masses and that steering.
  Mission final_mission;
  nlohmann::json design;              // flight_json of the final vehicle flown with the design payload
  nlohmann::json last_trajectory;     // outcome_json of the last trajectory optimisation (max payload)
  bool design_flown = false;
};

// Runs the loop. The mission's problem must be min_liftoff_mass with every stage sized (the file of
// the simultaneous case). Throws std::invalid_argument for unusable input; solver trouble and
// infeasible sizings end the run with a status instead.
SequentialResult run(const Mission& mission, const SequentialOptions& options = {});

// The compare.json object of a run: the design's result.json fields plus status, iterations,
// wall_time_s, message and history.
nlohmann::json result_json(const SequentialResult& result);
nlohmann::json iteration_json(const Iteration& it);

}  // namespace liftoff::sequential
