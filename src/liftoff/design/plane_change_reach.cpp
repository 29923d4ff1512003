#include "liftoff/design/plane_change_reach.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "liftoff/design/reach.hpp"
#include "liftoff/outputs/plane_change.hpp"

namespace liftoff::design {
namespace {

constexpr double kDeg = constants::deg;

// The target's perigee and apogee radii [m] (the insertion radius twice for a circular target).
std::pair<double, double> apsides(const PosedMission& m) {
  const OrbitTarget& o = m.problem.orbit;
  const double re = m.earth.equatorial_radius_m;
  const double rp = re + (o.perigee_altitude_m ? *o.perigee_altitude_m : o.altitude_m.value_or(0.0));
  double ra = rp;
  if (o.apogee_altitude_m) ra = re + *o.apogee_altitude_m;
  else if (o.semi_major_axis_m) ra = std::max(rp, 2.0 * *o.semi_major_axis_m - rp);
  return {rp, ra};
}

double cheapest_plane_change(double rp, double ra, double di, double mu) {
  const double a = 0.5 * (rp + ra);
  const double v_c = std::sqrt(mu / rp), v_p = std::sqrt(mu * (2.0 / rp - 1.0 / a)), v_a = std::sqrt(mu * (2.0 / ra - 1.0 / a));
  const double combined = std::sqrt(v_c * v_c + v_p * v_p - 2.0 * v_c * v_p * std::cos(di)) - (v_p - v_c);
  const double at_apogee = 2.0 * v_a * std::sin(0.5 * di);
  const double via_escape = 2.0 * (std::sqrt(2.0 * mu / ra) - v_a);
  return std::min({combined, at_apogee, via_escape});
}

}  // namespace

std::optional<PlaneChangeBudget> plane_change_budget(const PosedMission& m) {
  const OrbitTarget& o = m.problem.orbit;
  if (!o.inclination_rad) return std::nullopt;
  const double phi = outputs::geocentric_latitude(m.launch_site.latitude_rad, m.earth);
  PlaneChangeBudget b;
  b.plane_change_rad = outputs::plane_change_needed(*o.inclination_rad, phi);
  if (b.plane_change_rad <= 0.0) return std::nullopt;
  const auto reach = delta_v_reach(m);
  if (!reach) return std::nullopt;
  // reach counts the full rotation speed (an eastward launch); along the best azimuth it is
  // v_site sin(A), sin A = cos i / cos(phi) clipped to [-1, 1] (-1: the westward launch of a retrograde target).
  const double sin_a = std::clamp(std::cos(*o.inclination_rad) / std::cos(phi), -1.0, 1.0);
  b.insertion_m_s = reach->needed_lossless_m_s + reach->site_rotation_m_s * (1.0 - sin_a);
  const auto [rp, ra] = apsides(m);
  b.plane_change_m_s = cheapest_plane_change(rp, ra, b.plane_change_rad, m.earth.gm_m3_s2);
  b.max_ideal_m_s = reach->max_ideal_m_s;
  return b;
}

std::string unreachable_inclination(const PosedMission& m) {
  const auto b = plane_change_budget(m);
  if (!b || b->max_ideal_m_s >= b->insertion_m_s + b->plane_change_m_s) return "";
  const double phi = std::abs(outputs::geocentric_latitude(m.launch_site.latitude_rad, m.earth)) / kDeg;
  return fmt::format(
      "cannot be reached from geocentric latitude {:.2f} deg with these stages: the plane must turn {:.2f} deg beyond the "
      "planes the pad reaches directly (inclinations {:.2f} .. {:.2f} deg), which costs at least {:.0f} m/s by the cheapest "
      "textbook impulsive plane change, on top of the {:.0f} m/s the insertion needs before any loss; the stages give at most "
      "{:.0f} m/s of ideal delta-v (the sum of v_ex ln(1/eps)): choose an inclination in the directly reachable range, or "
      "stages with more delta-v",
      phi, b->plane_change_rad / kDeg, phi, 180.0 - phi, b->plane_change_m_s, b->insertion_m_s, b->max_ideal_m_s);
}

}  // namespace liftoff::design
