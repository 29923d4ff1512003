#include "liftoff/design/reach.hpp"

#include <fmt/format.h>

#include <cmath>

namespace liftoff::design {

std::optional<DeltaVReach> delta_v_reach(const PosedMission& m) {
  const OrbitTarget& o = m.problem.orbit;
  const double mu = m.earth.gm_m3_s2;
  const double h = o.altitude_m ? *o.altitude_m : o.perigee_altitude_m ? *o.perigee_altitude_m : NAN;
  if (!std::isfinite(h)) return std::nullopt;
  const double r = m.earth.equatorial_radius_m + h;
  double v = NAN;
  if (o.inertial_speed_m_s) v = *o.inertial_speed_m_s;
  else if (o.semi_major_axis_m) v = std::sqrt(mu * (2.0 / r - 1.0 / *o.semi_major_axis_m));
  else if (o.apogee_altitude_m && o.perigee_altitude_m)
    v = std::sqrt(mu * (2.0 / r - 2.0 / (2.0 * m.earth.equatorial_radius_m + *o.apogee_altitude_m + *o.perigee_altitude_m)));
  else if (o.circular_speed) v = std::sqrt(mu / r);
  if (!std::isfinite(v)) return std::nullopt;
  DeltaVReach reach;
  for (const auto& e : m.vehicle.elements) {
    if (e.kind == vehicle::ElementKind::booster) return std::nullopt;  // parallel staging: the bound is not this sum
    reach.max_ideal_m_s += e.engine.exhaust_velocity_m_s * std::log(1.0 / e.structural_fraction);
  }
  const double v_site = m.earth.rotation_rad_s * m.earth.equatorial_radius_m * std::cos(m.launch_site.latitude_rad);
  reach.site_rotation_m_s = v_site;
  reach.needed_lossless_m_s = v - v_site;
  return reach;
}

std::string out_of_reach_finding(const PosedMission& m) {
  const auto reach = delta_v_reach(m);
  if (!reach || reach->max_ideal_m_s >= reach->needed_lossless_m_s + kLossFloor_m_s) return "";
  return fmt::format(
      "the target is out of reach by construction: however large the stages grow, their structural fractions and exhaust "
      "velocities give at most {:.0f} m/s of ideal delta-v (the sum of v_ex ln(1/eps)), and the orbit needs {:.0f} m/s before "
      "any loss, about {:.0f} m/s with the smallest losses flown ({:.0f} m/s): lower the structural fractions "
      "(structural_mass_kg / propellant_mass_kg), raise the exhaust velocities, or add a stage",
      reach->max_ideal_m_s, reach->needed_lossless_m_s, reach->needed_lossless_m_s + kLossFloor_m_s, kLossFloor_m_s);
}

}  // namespace liftoff::design
