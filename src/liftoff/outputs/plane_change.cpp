#include "liftoff/outputs/plane_change.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "liftoff/earth/frames.hpp"
#include "liftoff/flight/steering.hpp"
#include "liftoff/outputs/orbital_elements.hpp"

namespace liftoff::outputs {
namespace {

Eigen::Vector3d orbit_normal(const Eigen::Vector3d& r, const Eigen::Vector3d& v) { return r.cross(v).normalized(); }

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

// a |sin beta| and a (1 - cos beta) of one sample: the thrust's out-of-plane and given-up parts.
std::pair<double, double> out_of_plane_rates(const flight::StepSample<double>& s) {
  if (!(s.thrust_N > 0.0) || !(s.mass_kg > 0.0)) return {0.0, 0.0};
  const Eigen::Vector3d d = flight::direction_from_attitude(earth::geocentric_enu_basis(s.r_eci), s.pitch_rad, s.yaw_rad);
  const double sin_beta = std::clamp(d.dot(orbit_normal(s.r_eci, s.v_eci)), -1.0, 1.0);
  const double a = s.thrust_N / s.mass_kg;
  return {a * std::abs(sin_beta), a * (1.0 - std::sqrt(1.0 - sin_beta * sin_beta))};
}

}  // namespace

double geocentric_latitude(double geodetic_rad, const earth::EarthModel& earth) {
  const Eigen::Vector3d r = earth::ecef_from_geodetic(earth::Geodetic<double>{geodetic_rad, 0.0, 0.0}, earth);
  return std::atan2(r.z(), std::hypot(r.x(), r.y()));
}

double plane_change_needed(double inclination_rad, double geocentric_latitude_rad) {
  const double lat = std::abs(geocentric_latitude_rad);
  return std::max({0.0, lat - inclination_rad, inclination_rad - (constants::pi - lat)});
}

PlaneChangeReport plane_change_report(const flight::FlightResult<double>& fr, const Mission& m) {
  PlaneChangeReport rep;
  rep.launch_geocentric_latitude_rad = geocentric_latitude(m.launch_site.latitude_rad, m.earth);
  for (const auto& p : fr.phases) {
    PhasePlaneChange pc;
    pc.phase = p.name;
    pc.plane_change_rad = angle_between(orbit_normal(p.start.r_eci, p.start.v_eci), orbit_normal(p.end.r_eci, p.end.v_eci));
    pc.inclination_start_rad = inclination(p.start.r_eci, p.start.v_eci);
    pc.inclination_end_rad = inclination(p.end.r_eci, p.end.v_eci);
    rep.phases.push_back(pc);
  }
  for (std::size_t k = 1; k < fr.samples.size(); ++k) {  // trapezoids within a phase
    const auto& s0 = fr.samples[k - 1];
    const auto& s1 = fr.samples[k];
    if (s0.phase != s1.phase || s1.phase < 0 || s1.phase >= int(rep.phases.size())) continue;
    const auto [o0, c0] = out_of_plane_rates(s0);
    const auto [o1, c1] = out_of_plane_rates(s1);
    const double dt = s1.time_s - s0.time_s;
    rep.phases[s1.phase].out_of_plane_delta_v_m_s += 0.5 * (o0 + o1) * dt;
    rep.phases[s1.phase].cost_m_s += 0.5 * (c0 + c1) * dt;
  }
  for (const auto& pc : rep.phases) rep.cost_m_s += pc.cost_m_s;
  for (auto& pc : rep.phases) pc.cost_share = rep.cost_m_s > 0.0 ? pc.cost_m_s / rep.cost_m_s : 0.0;
  const auto el = orbital_elements(fr.final.r_eci, fr.final.v_eci, m.earth.gm_m3_s2);
  rep.needed_rad = plane_change_needed(el.inclination_rad, rep.launch_geocentric_latitude_rad);
  rep.textbook_apogee_delta_v_m_s = std::numeric_limits<double>::quiet_NaN();
  if (std::isfinite(el.apogee_radius_m) && el.semi_major_axis_m > 0.0) {
    const double v_a = std::sqrt(m.earth.gm_m3_s2 * (2.0 / el.apogee_radius_m - 1.0 / el.semi_major_axis_m));
    rep.textbook_apogee_delta_v_m_s = 2.0 * v_a * std::sin(0.5 * rep.needed_rad);
  }
  return rep;
}

}  // namespace liftoff::outputs
