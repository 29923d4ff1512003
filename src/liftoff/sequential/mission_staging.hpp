#pragma once
// The staging view of a mission file: serial stages, strap-on booster groups beside the core, the fairing
// booked as the flight drops it, and the loss-free / lossy sizings the sequential method and `liftoff stage`
// use. See docs/sequential.md ("Input") and docs/models/staging.md (sections 4-5).
#include <vector>

#include "liftoff/design/posed_mission.hpp"
#include "liftoff/staging/optimal_staging.hpp"
#include "liftoff/staging/parallel_staging.hpp"

namespace liftoff::sequential {

// How the fairing is dropped by the mission's flight sequence, in terms of one stage's burn.
struct FairingBooking {
  bool present = false;
  double mass_kg = 0.0;
  int stage_index = -1;          // the stage burning when the fairing goes (0-based)
  double time_into_burn_s = 0.0; // seconds of that stage's burn elapsed at jettison
  bool at_burnout = false;       // the jettison follows the stage's burnout (fraction 1)
  // Booster groups (0-based among the groups) whose "until burnout" phases are part of time_into_burn_s, and
  // their burn time at the file's size included there: fairing_spec replaces it by the sized groups' burn time.
  std::vector<int> booster_burnouts;
  double booster_time_at_file_size_s = 0.0;
};

int number_of_stages(const Mission& mission);   // serial stages; throws if none
int number_of_boosters(const Mission& mission); // booster groups

// One StageSpec per serial stage. Throws std::invalid_argument if the mission has no stages.
std::vector<staging::StageSpec> stage_specs(const Mission& mission);
// Stages plus booster groups (group mass flows = count x unit flow; lit_by from the flight sequence).
// Throws std::invalid_argument for a booster group that burns without the first stage or is lit other
// than at lift-off or at the separation of another group.
staging::ParallelVehicle parallel_vehicle(const Mission& mission);
FairingBooking fairing_booking(const Mission& mission);

// The ideal V_f - V_i of the reference: sqrt(GM/(a + h_target)) minus omega_E a cos(latitude).
// Throws std::invalid_argument if the mission has no target altitude.
double ideal_velocity_gain_m_s(const design::PosedMission& mission);

// The fairing spec of a booking for a stage of propellant mass m_p (fraction = t mdot / m_p, <= 1).
// `boosters` (the sized groups, all units): the booster phases before the jettison last as long as the sized
// groups burn; without it, as long as the file's groups.
staging::FairingSpec fairing_spec(const Mission& mission, const FairingBooking& booking, double stage_propellant_kg,
                                  const std::vector<staging::StageSizing>* boosters = nullptr);

// Loss-free optimal staging of the mission's stages (and boosters) for the total ideal delta-v, the fairing
// booked as the flight drops it (the jettison fraction is iterated to consistency with the sized propellant).
staging::ParallelStagingResult loss_free_staging(const Mission& mission, double total_delta_v_m_s);

// Sizing for dv_k = dv_k* + loss_k with dv* the loss-free optimum of `ideal_gain_m_s`, the fairing
// booked consistently with the sized propellant. `dv_star` receives dv_k*.
staging::ParallelStagingResult size_with_losses(const Mission& mission, double ideal_gain_m_s,
                                                const std::vector<double>& losses_m_s,
                                                std::vector<double>* dv_star = nullptr);

// The mission with the sized structural masses written into its elements (per unit for boosters).
void apply_sizing(const staging::ParallelStagingResult& sizing, Mission& mission);

}  // namespace liftoff::sequential
