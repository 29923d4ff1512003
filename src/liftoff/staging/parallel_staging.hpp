#pragma once
// Optimal staging (problem P_S) and top-down sizing of a vehicle with strap-on booster groups that burn
// beside the first stage (the core): parallel staging. The serial stages above the core are sized by
// optimal_staging / size_for_stage_delta_v; the core and its boosters form the "lower block", whose ideal
// increment is the sum of the rocket-equation increments of its burn segments (each with the effective
// exhaust velocity of the burning set). Equations and searches: docs/models/staging.md, section 5.
#include <vector>

#include "liftoff/staging/bounded_staging.hpp"
#include "liftoff/staging/optimal_staging.hpp"

namespace liftoff::staging {

// One group of identical strap-on boosters (all units together). It ignites with the core (lit_by = -1) or
// when the group `lit_by` separates, burns at its fixed mass flow and is dropped at its burnout.
struct BoosterSpec {
  std::string name;
  double exhaust_velocity_m_s;  // c > 0
  double structural_fraction;   // eps in (0,1)
  double mass_flow_kg_s;        // of the whole group, > 0
  int lit_by = -1;              // -1: at lift-off; else the index of an earlier group whose separation lights it
  double fixed_propellant_kg = -1;  // >= 0: the group is held at this propellant (all units), not sized
};

// The core: stage 0 of `stages`, burning at a fixed mass flow from lift-off.
struct ParallelVehicle {
  std::vector<StageSpec> stages;   // serial stages, bottom (the core) first
  double core_mass_flow_kg_s = 0;  // > 0
  std::vector<BoosterSpec> boosters;
  // Bounds on the serial stages' masses at ignition (the thrust-to-weight condition, bounded_staging.hpp), one
  // per stage; empty: none. Stage 0's (lift-off) is not applied by P_S.
  std::vector<double> max_ignition_mass_kg;
};

// The result: `stages` as for the serial case (stage 0's delta_v_m_s is the ideal increment of the whole
// lower block, booster segments included, and its mass_ratio m_i/m_f of the block; its initial mass includes
// the boosters), `boosters` one entry per group with the group's total masses (initial_mass_kg: the vehicle
// at the group's ignition; delta_v_m_s: the ideal increment of the segments it burns in).
struct ParallelStagingResult {
  StagingResult serial;
  std::vector<StageSizing> boosters;
  double core_propellant_at_last_separation_kg = 0;  // core propellant left when the last group drops
  std::vector<std::string> held_groups;  // groups held at a given size (BoosterSpec::fixed_propellant_kg), not sized
};

// Loss-free optimum of P_S: minimum lift-off mass for the total ideal delta-v. The fairing may be dropped by
// any stage (by the core: at `jettison_fraction_of_stage_propellant` of the core's propellant).
// Throws std::invalid_argument for invalid or infeasible inputs.
ParallelStagingResult optimal_staging_parallel(const ParallelVehicle& vehicle, double total_delta_v_m_s,
                                               double payload_mass_kg, const FairingSpec* fairing = nullptr);

// Sizing for given per-stage increments (stage 0: the lower block). The stages above are sized top-down as in
// the serial case; the boosters take the split of the lower block that minimises its mass for its increment.
ParallelStagingResult size_parallel_for_stage_delta_v(const ParallelVehicle& vehicle,
                                                      const std::vector<double>& stage_delta_v_m_s,
                                                      double payload_mass_kg, const FairingSpec* fairing = nullptr);

// The ideal increment of the lower block for given propellant masses (group totals), the mass L above the
// core (everything the core lifts except a fairing it drops itself) and that fairing (mass 0 when none).
// Returns NaN when a booster group would still burn after the core's burnout. Exposed for the tests.
double lower_block_delta_v(const ParallelVehicle& vehicle, double core_propellant_kg,
                           const std::vector<double>& booster_propellant_kg, double mass_above_kg,
                           double core_fairing_kg, double core_fairing_fraction);

}  // namespace liftoff::staging
