#include "liftoff/design/segment_guess.hpp"

#include <algorithm>
#include <cmath>

#include "liftoff/mission/mission.hpp"

namespace liftoff::design {

void fill_unreached_starts(const Mission& m, const OrbitTarget& o, const std::vector<double>& times, double t_f, int anchor,
                           std::vector<StartState>& starts) {
  const Eigen::Vector3d r_a = starts[anchor].head<3>(), v_a = starts[anchor].tail<3>();
  const double t_a = times[anchor];
  const double gm = m.earth.gm_m3_s2, re = m.earth.equatorial_radius_m;
  double radius_t = r_a.norm() + 200e3;
  if (o.altitude_m) radius_t = re + *o.altitude_m;
  else if (o.perigee_altitude_m) radius_t = re + *o.perigee_altitude_m;
  else if (o.semi_major_axis_m) radius_t = *o.semi_major_axis_m;
  double speed_t = std::sqrt(gm / radius_t);
  if (o.inertial_speed_m_s) speed_t = *o.inertial_speed_m_s;
  else if (o.semi_major_axis_m) speed_t = std::sqrt(std::max(0.0, gm * (2.0 / radius_t - 1.0 / *o.semi_major_axis_m)));

  const Eigen::Vector3d u_r = r_a.normalized();
  Eigen::Vector3d normal = r_a.cross(v_a);
  if (normal.norm() < 1e-6 * r_a.norm() * std::max(1.0, v_a.norm())) normal = r_a.cross(Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d u_h = normal.normalized().cross(u_r);
  const double r0 = r_a.norm(), vh0 = std::max(0.0, v_a.dot(u_h));
  const double span = std::max(t_f - t_a, 1.0);
  for (std::size_t k = anchor + 1; k < starts.size(); ++k) {
    const double f = std::clamp((times[k] - t_a) / span, 0.0, 1.0);
    const double radius = r0 + (radius_t - r0) * (2.0 * f - f * f);
    const double vh = vh0 + f * (speed_t - vh0);
    const double vr = 2.0 * (1.0 - f) * (radius_t - r0) / span;
    const double theta = (times[k] - t_a) * 0.5 * (vh0 + vh) / (0.5 * (r0 + radius));
    const Eigen::Vector3d dir = std::cos(theta) * u_r + std::sin(theta) * u_h;
    const Eigen::Vector3d hor = -std::sin(theta) * u_r + std::cos(theta) * u_h;
    starts[k].head<3>() = radius * dir;
    starts[k].tail<3>() = vr * dir + vh * hor;
  }
}

}  // namespace liftoff::design
