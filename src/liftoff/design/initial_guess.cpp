#include "liftoff/design/initial_guess.hpp"

#include <algorithm>
#include <cmath>

#include "liftoff/mission/mission.hpp"

namespace liftoff::design {

LaunchAzimuth launch_azimuth(const Mission& m) {
  const auto& o = m.problem.orbit;
  if (!o.inclination_rad) return {constants::pi / 2, constants::pi / 2};
  const double lat = m.launch_site.latitude_rad;
  const double s = std::clamp(std::cos(*o.inclination_rad) / std::cos(lat), -1.0, 1.0);
  double a_inertial = std::asin(s);
  if (m.problem.launch_southward) a_inertial = constants::pi - a_inertial;
  const double h = o.altitude_m.value_or(200e3);
  const double v_orbit = std::sqrt(m.earth.gm_m3_s2 / (m.earth.equatorial_radius_m + h));
  const double v_site = m.earth.rotation_rad_s * m.earth.equatorial_radius_m * std::cos(lat);
  const double a_rel = std::atan2(v_orbit * std::sin(a_inertial) - v_site, v_orbit * std::cos(a_inertial));
  auto wrap = [](double a) { return a < 0 ? a + 2 * constants::pi : a; };
  return {wrap(a_inertial), wrap(a_rel)};
}

void fill_initial_steering(Mission& m) {
  const LaunchAzimuth az = launch_azimuth(m);
  constexpr double kPitchOverEnd = 87.0 * constants::deg;
  constexpr double kUpperStart = 25.0 * constants::deg;
  // Nominal phase times from the nominal masses (burnout phases) and durations.
  std::vector<double> start(m.phases.size()), end(m.phases.size());
  std::vector<double> consumed(m.vehicle.elements.size(), 0.0);
  double t = 0.0;
  for (std::size_t p = 0; p < m.phases.size(); ++p) {
    const auto& ph = m.phases[p];
    double d = ph.duration_s;
    if (ph.duration_kind == flight::DurationKind::burnout) {
      const auto& el = m.vehicle.elements[ph.burnout_element];
      d = (el.propellant_mass_kg(el.structural_mass_kg) - consumed[ph.burnout_element]) / el.engine.mass_flow_kg_s;
    }
    for (int e : ph.burning) consumed[e] += m.vehicle.elements[e].engine.mass_flow_kg_s * d;
    start[p] = t;
    t += std::max(d, 0.0);
    end[p] = t;
  }
  const double t_end = t;
  bool after_turn = false;
  double upper_start = -1.0;
  for (std::size_t p = 0; p < m.phases.size(); ++p) {
    auto& st = m.phases[p].steering;
    if (st.kind == flight::SteeringKind::gravity_turn) after_turn = true;
    if (st.kind != flight::SteeringKind::pitch_yaw) continue;
    const int n = static_cast<int>(st.pitch_rad.size());
    if (after_turn && upper_start < 0.0) upper_start = start[p];
    for (int j = 0; j < n; ++j) {
      if (!std::isnan(st.pitch_rad[j])) continue;
      const double frac = double(j + 1) / n;
      if (!after_turn) {
        st.pitch_rad[j] = constants::pi / 2 - frac * (constants::pi / 2 - kPitchOverEnd);
        st.yaw_rad[j] = az.relative_rad;
      } else {
        const double tj = start[p] + frac * (end[p] - start[p]);
        const double span = std::max(t_end - upper_start, 1.0);
        st.pitch_rad[j] = kUpperStart * (1.0 - (tj - upper_start) / span);
        st.yaw_rad[j] = az.inertial_rad;
      }
    }
  }
}

}  // namespace liftoff::design
