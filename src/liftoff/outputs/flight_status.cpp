#include "liftoff/outputs/flight_status.hpp"

#include <algorithm>
#include <cmath>

#include "liftoff/earth/frames.hpp"
#include "liftoff/flight/steering.hpp"
#include "liftoff/mission/mission.hpp"

namespace liftoff::outputs {

FlightStatus flight_status(const flight::StepSample<double>& s, const Mission& m) {
  FlightStatus f;
  f.time_s = s.time_s;
  f.phase = s.phase;
  f.r_eci = s.r_eci;
  f.v_eci = s.v_eci;
  const Vec3d r_ecef = earth::ecef_from_eci(s.r_eci, s.time_s, m.earth);
  const auto geo = earth::geodetic_from_ecef(r_ecef, m.earth);
  f.altitude_m = geo.altitude_m;
  f.latitude_rad = geo.latitude_rad;
  f.longitude_rad = geo.longitude_rad;
  const Vec3d v_rel = earth::relative_velocity_eci(s.r_eci, s.v_eci, m.earth);
  f.inertial_speed_m_s = s.v_eci.norm();
  f.relative_speed_m_s = v_rel.norm();
  f.dynamic_pressure_Pa = s.dynamic_pressure_Pa;
  f.mach = s.mach;
  const earth::EnuBasis<double> b = earth::geocentric_enu_basis(s.r_eci);
  f.flight_path_angle_rad = std::asin(std::clamp(b.up.dot(s.v_eci) / f.inertial_speed_m_s, -1.0, 1.0));
  if (f.relative_speed_m_s > 1e-6) {
    f.relative_flight_path_angle_rad = std::asin(std::clamp(b.up.dot(v_rel) / f.relative_speed_m_s, -1.0, 1.0));
    f.azimuth_rad = std::atan2(b.east.dot(v_rel), b.north.dot(v_rel));
    if (f.azimuth_rad < 0) f.azimuth_rad += 2 * constants::pi;
    // Aerodynamic angles in body axes: x along the thrust, y = x cross up (right), z = x cross y.
    const Vec3d x = flight::direction_from_attitude(b, s.pitch_rad, s.yaw_rad);
    Vec3d y = x.cross(b.up);
    if (y.norm() > 1e-9) {
      y.normalize();
      const Vec3d z = x.cross(y);
      const Vec3d u = v_rel / f.relative_speed_m_s;
      f.alpha_rad = std::atan2(u.dot(z), u.dot(x));
      f.sideslip_rad = std::asin(std::clamp(u.dot(y), -1.0, 1.0));
    }
  }
  f.pitch_rad = s.pitch_rad;
  f.yaw_rad = s.yaw_rad < 0 ? s.yaw_rad + 2 * constants::pi : s.yaw_rad;
  f.thrust_N = s.thrust_N;
  f.drag_N = s.drag_N;
  f.mass_kg = s.mass_kg;
  f.axial_acceleration_m_s2 = s.axial_acceleration_m_s2;
  f.losses = s.losses;
  f.iip = impact_point_of(s.r_eci, s.v_eci, s.time_s, m.earth);
  f.elements = orbital_elements(s.r_eci, s.v_eci, m.earth.gm_m3_s2);
  return f;
}

}  // namespace liftoff::outputs
