#pragma once
// Optimal staging (problem P_S) with a thrust-to-weight condition: every stage's mass at ignition is bounded,
//   m_i,k <= M_k = T_k / (psi_k g0),
// so that P_S never sizes a stage heavier than its fixed engine can accelerate at psi_k. Solved exactly by
// enumerating the active bounds (docs/models/staging.md, section 7): with the bounds of the set A held as
// equalities the vehicle splits into segments, each of which is either a P_S of its own (the bottom one) or
// the dual "most delta-v for a given mass" of one (the segments above an active bound).
#include <vector>

#include "liftoff/staging/optimal_staging.hpp"

namespace liftoff::staging {

// max_ignition_mass_kg: one entry per stage (+infinity, or empty vector: no bound). Returns the unbounded
// optimum when it meets the bounds (then bit-identical to optimal_staging). The result's
// `active_ignition_bounds` lists the stages (0-based) held at their bound.
// Throws std::invalid_argument for invalid inputs or when no split meets the bounds.
StagingResult optimal_staging_bounded(const std::vector<StageSpec>& stages, double total_delta_v_m_s,
                                      double payload_mass_kg, const FairingSpec* fairing,
                                      const std::vector<double>& max_ignition_mass_kg);

// The largest total ideal delta-v the stages deliver at the lift-off mass `liftoff_mass_kg` (the inverse of
// optimal_staging's lift-off mass, which increases with the total). Returns 0 when the payload (and fairing)
// alone reach that mass. Exposed for the tests.
double max_delta_v_for_mass(const std::vector<StageSpec>& stages, double liftoff_mass_kg, double payload_mass_kg,
                            const FairingSpec* fairing);

}  // namespace liftoff::staging
