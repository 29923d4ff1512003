#pragma once
// Coasts between two burns of one stage (a restart: parking orbit, coast, second burn; issue 31).
// The first guess flies the burns before the first such coast to a parking orbit
// (docs/first-guess.md, "Parking orbit, coast and second burn"), and the orbit-target family asks
// the orbit every such coast starts on to clear the atmosphere (kCoastPerigeeFloor_m).
#include <vector>

#include "liftoff/design/problem_spec.hpp"
#include "liftoff/mission/mission.hpp"

namespace liftoff::design {

// Perigee altitude (above the equatorial radius) a restart coast must start with: the target's
// perigee (or insertion) altitude, the lowest the mission accepts for its final orbit, else
// kCoastPerigeeFloor_m: below about 120 km an orbit decays within a revolution. Without the row
// the optimizer takes a "coast" through the ground (multiple shooting flies segments on past an
// impact) and carries 7.7 t to GTO on the Atlas V-like vehicle instead of 5.9 t.
inline constexpr double kCoastPerigeeFloor_m = 120e3;

// Unpowered phases with a burn before and after them of an element burning in both: ascending.
std::vector<int> restart_coasts(const Mission& m);

double coast_perigee_floor(const OrbitTarget& target);

}  // namespace liftoff::design
