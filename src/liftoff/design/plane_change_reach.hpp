#pragma once
// Targets whose plane the pad does not reach directly (issue 31). From geocentric latitude phi a
// launch reaches the inclinations [phi, 180 deg - phi] by its azimuth alone; any other inclination
// needs a plane change di (outputs/plane_change.hpp), flown by yaw steering (a dog-leg) or by
// a later burn. Such a target is refused only when no vehicle with these stages could fly it:
// when the stages' largest ideal delta-v (design/reach.hpp: the sum of v_ex ln(1/eps), whatever
// their size and payload) is below the insertion speed less the site's rotation along the best
// azimuth plus the cheapest textbook impulsive plane change of di, with no loss counted:
//   combined with the insertion at perigee, from a circular orbit at the perigee altitude,
//     sqrt(v_c^2 + v_p^2 - 2 v_c v_p cos di) - (v_p - v_c)  (the combined manoeuvre: law of cosines),
//   alone at the target's apogee, 2 v_a sin(di / 2)  (Vallado, Fundamentals of Astrodynamics; Curtis, Orbital Mechanics),
//   by way of an escape orbit and back (the plane turned for nothing far away), 2 (v_esc,a - v_a).
// docs/mission-file.md ("target_orbit") and docs/first-guess.md ("Coasts and plane changes").
#include <optional>
#include <string>

#include "liftoff/design/posed_mission.hpp"

namespace liftoff::design {

struct PlaneChangeBudget {
  double plane_change_rad = 0.0;      // di beyond the directly reachable planes
  double plane_change_m_s = 0.0;      // the cheapest of the three textbook manoeuvres
  double insertion_m_s = 0.0;         // insertion speed less the site's rotation along the azimuth
  double max_ideal_m_s = 0.0;         // the stages' largest ideal delta-v
};

// Nullopt when the target needs no plane change or the bound does not apply (strap-on boosters,
// no insertion radius and speed in the target: design/reach.hpp).
std::optional<PlaneChangeBudget> plane_change_budget(const PosedMission& mission);

// Why the target's inclination cannot be reached with these stages, "" when it can.
std::string unreachable_inclination(const PosedMission& mission);

}  // namespace liftoff::design
