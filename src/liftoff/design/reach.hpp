#pragma once
// Targets out of reach by construction (issue 23: a diagnosis names the cases that cannot be
// solved, with the input to change). However large the stages grow, a stage of structural
// fraction eps = m_s / (m_s + m_p) gives at most v_ex ln(1 / eps) of ideal delta-v (eq. 23 keeps
// eps fixed when a stage is sized; a payload above it only lowers that), so the sum over the stages
// bounds the vehicle's ideal delta-v. The orbit needs at least its insertion speed less the
// Earth's rotation at the site before any loss (a Hohmann transfer from the surface needs more).
#include <optional>
#include <string>

#include "liftoff/design/posed_mission.hpp"

namespace liftoff::design {

struct DeltaVReach {
  double max_ideal_m_s = 0.0;     // sum of v_ex ln(1/eps) over the serial stages
  double needed_lossless_m_s = 0.0;  // insertion speed - site rotation speed (a lower bound)
  double site_rotation_m_s = 0.0;    // the pad's speed from the Earth's rotation (eastward)
};

// A loss floor well below every ascent we fly: paper Case I loses 1,950 m/s (docs/reference-facts.md),
// the tutorial's launcher 2,426 m/s (docs/tutorial.md).
inline constexpr double kLossFloor_m_s = 1000.0;

// Nullopt when the bound does not apply (strap-on boosters, no insertion speed in the target).
std::optional<DeltaVReach> delta_v_reach(const PosedMission& mission);

// The finding when the bound shows the target out of reach (max < needed + kLossFloor), else "".
std::string out_of_reach_finding(const PosedMission& mission);

}  // namespace liftoff::design
