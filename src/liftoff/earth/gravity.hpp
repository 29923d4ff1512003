#pragma once
// Gravity: central term plus the J2 zonal perturbation (paper eq. 19).
#include "liftoff/earth/earth_model.hpp"
#include "liftoff/earth/scalar.hpp"

namespace liftoff::earth {

// Gravitational acceleration [m/s^2] at r (ECI or ECEF: J2 is symmetric about z).
// a_J2 = -(3/2) J2 GM a^2 / r^5 [x(1-5z^2/r^2), y(1-5z^2/r^2), z(3-5z^2/r^2)].
template <class T>
Vec3<T> gravity_acceleration(const Vec3<T>& r, const EarthModel& earth) {
  using std::sqrt;
  const T r2 = r.squaredNorm();
  const T rn = sqrt(r2);
  const T r3 = r2 * rn;
  Vec3<T> g = (-earth.gm_m3_s2 / r3) * r;
  if (earth.j2 != 0.0) {
    const double a = earth.equatorial_radius_m;
    const T k = -1.5 * earth.j2 * earth.gm_m3_s2 * a * a / (r3 * r2);
    const T z2r2 = 5.0 * r.z() * r.z() / r2;
    g.x() += k * r.x() * (1.0 - z2r2);
    g.y() += k * r.y() * (1.0 - z2r2);
    g.z() += k * r.z() * (3.0 - z2r2);
  }
  return g;
}

}  // namespace liftoff::earth
