#pragma once
// The sequential staging-trajectory method (Koch 2019 as described by Ko et al., sec. II.B, and
// ../shared/reference/README.md section 3), the baseline the simultaneous method is compared with:
//   size the stages by optimal staging for the ideal V_f - V_i plus assumed per-stage losses,
//   optimise the trajectory of that fixed vehicle for maximum payload, take its per-stage losses,
//   repeat until the trajectory's payload agrees with the design payload within a tolerance.
// The update rule, the fairing booking and the loss definition are documented in docs/sequential.md.
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "liftoff/design/optimize.hpp"
#include "liftoff/design/registry.hpp"
#include "liftoff/mission/mission.hpp"
#include "liftoff/sequential/mission_staging.hpp"

namespace liftoff::sequential {

struct SequentialOptions {
  // Losses assumed by the first sizing, bottom stage first [m/s]. Empty: estimated from a first flight of
  // the file's vehicle with the file's steering (estimate_initial_losses). One entry per stage otherwise.
  std::vector<double> initial_losses_m_s;
  int max_iterations = 50;
  double payload_tolerance = 1e-3;   // |payload_opt - payload_design| / payload_design
  int divergence_window = 3;         // the error grows this many iterations in a row: "diverged"
  double relaxation = 1.0;           // largest loss update factor w: loss_new = loss_old + w (loss_traj - loss_old)
  bool adaptive_relaxation = true;   // halve w when the payload error changes sign, grow it back by 1.5 otherwise
  double min_relaxation = 0.1;       // the adaptive w never goes below this
  int trajectory_backtracks = 3;     // a trajectory step that fails after an update halves the update this often
  int enlargements = 3;              // a trajectory step that fails is retried with a larger vehicle this often
  double enlargement_fraction = 0.05; // enlargement j adds 2^(j-1) times this fraction of dv_k* to every stage's loss
  bool thrust_to_weight = true;      // P_S with the thrust-to-weight condition (mission_staging.hpp ignition_mass_bounds)
  std::optional<design::Solver> solver;  // none: the mission's
  int inner_max_iterations = 0;      // 0: the mission's
  bool verbose = false;              // one line per iteration on stderr
  bool inner_verbose = false;        // the solver's iteration log of every trajectory optimisation
};

// The first sizing's losses: per stage, ideal increment minus speed gained in a flight of the file's vehicle
// with the file's steering (docs/sequential.md, "First losses"); the loss model of that section where the
// flight does not complete. `source` receives "first flight" or "loss model".
std::vector<double> estimate_initial_losses(const design::PosedMission& mission, std::string* source = nullptr);

struct StageIteration {
  std::string name;
  double ideal_delta_v_m_s = 0;      // dv_k* (loss-free optimum)
  bool ignition_mass_bounded = false; // dv_k* held by the thrust-to-weight condition (the stage at its bound)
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
  bool warm_started = false;          // started from the previous iteration's optimum (set_initial_point)
  bool cold_restart = false;          // the warm start failed; solved again from the program's first guess
  int continuation_steps = 0;         // the vehicle continuation ran this many steps (trajectory_step.hpp); 0: not needed
  int backtracks = 0;                 // the loss update was halved this often (sizing infeasible, T/W < 1.1, trajectory failed)
  int enlargements = 0;               // the trajectory step failed this often and the vehicle was enlarged
  double relaxation = NAN;            // the loss update factor applied after this iteration
  double trajectory_vf_minus_vi_m_s = NAN;
  double wall_time_s = 0;
  std::vector<StageIteration> stages;
};

// How the loop ended (compare.json "status"; names in design::EnumNames<SequentialStatus> below).
// not_applicable and unsupported: the loop did not run (apps/cmd_compare.cpp: a fixed vehicle, an input the
// sequential method cannot take).
enum class SequentialStatus { converged, stalled, diverged, iteration_limit, failed, not_applicable, unsupported };
// The step that ended the run (compare.json "stopped_step").
enum class SequentialStep { none, input, sizing, trajectory, convergence_check };

struct SequentialResult {
  SequentialStatus status = SequentialStatus::failed;
  std::string message;                // e.g. "converged after iteration 9", "failed at iteration 2, step ..."
  int stopped_iteration = 0;          // the iteration the loop stopped at (1-based)
  SequentialStep stopped_step = SequentialStep::none;
  std::string cause;                  // why it stopped (empty on convergence)
  std::string initial_losses_source;  // options, first flight or loss model
  std::vector<std::string> boosters_held;  // booster groups P_S drops, held at the file's size (last sizing)
  std::vector<Iteration> history;
  double wall_time_s = 0;
  // The final design: the last sized vehicle (with the design payload) and the steering of its
  // trajectory optimum. `final_mission` has the sized structural masses and that steering.
  Mission final_mission;
  flight::FlightInputs<double> design_inputs;  // the final vehicle flown with the design payload
  flight::FlightResult<double> design_flight;  // (io::sequential_json writes them; valid when design_flown)
  bool design_flown = false;
  // The last trajectory optimisation (max payload) and its problem; null when none was attempted.
  std::shared_ptr<const design::LaunchProblem> last_problem;
  design::OptimizationOutcome last_outcome;
};

// Runs the loop. The mission's problem must be min_liftoff_mass with every stage sized (the file of
// the simultaneous case). Throws std::invalid_argument for unusable input; solver trouble and
// infeasible sizings end the run with a status instead.
SequentialResult run(const design::PosedMission& mission, const SequentialOptions& options = {});

}  // namespace liftoff::sequential

namespace liftoff::design {
template <>
struct EnumNames<sequential::SequentialStatus> {
  using S = sequential::SequentialStatus;
  static constexpr std::array<Named<S>, 7> table{{{S::converged, "converged"},
                                                 {S::stalled, "stalled"},
                                                 {S::diverged, "diverged"},
                                                 {S::iteration_limit, "iteration_limit"},
                                                 {S::failed, "failed"},
                                                 {S::not_applicable, "not_applicable"},
                                                 {S::unsupported, "unsupported"}}};
};
template <>
struct EnumNames<sequential::SequentialStep> {
  using S = sequential::SequentialStep;
  static constexpr std::array<Named<S>, 5> table{{{S::none, ""},
                                                 {S::input, "input"},
                                                 {S::sizing, "sizing"},
                                                 {S::trajectory, "trajectory"},
                                                 {S::convergence_check, "convergence check"}}};
};
}  // namespace liftoff::design
