#pragma once
// Frames. ECI: Earth-centred inertial, z along the rotation axis, coincides with
// ECEF at t = 0 (lift-off). ECEF: Earth-fixed. Geodetic: latitude, longitude [rad],
// height above the ellipsoid [m]. Local: east-north-up at a point.
// Naming: r_eci, v_eci (inertial velocity, ECI axes), v_rel_eci (velocity relative
// to the rotating Earth, ECI axes), r_ecef.
#include <algorithm>

#include "liftoff/earth/earth_model.hpp"
#include "liftoff/earth/scalar.hpp"

namespace liftoff::earth {

template <class T>
struct Geodetic {
  T latitude_rad;
  T longitude_rad;
  T altitude_m;
};

// Rotation ECI -> ECEF after time t: the Earth has turned by omega*t about z.
template <class T>
Vec3<T> ecef_from_eci(const Vec3<T>& r_eci, const T& time_s, const EarthModel& earth) {
  using std::cos; using std::sin;
  const T angle = earth.rotation_rad_s * time_s;
  const T c = cos(angle), s = sin(angle);
  return Vec3<T>(c * r_eci.x() + s * r_eci.y(), -s * r_eci.x() + c * r_eci.y(), r_eci.z());
}

template <class T>
Vec3<T> eci_from_ecef(const Vec3<T>& r_ecef, const T& time_s, const EarthModel& earth) {
  using std::cos; using std::sin;
  const T angle = earth.rotation_rad_s * time_s;
  const T c = cos(angle), s = sin(angle);
  return Vec3<T>(c * r_ecef.x() - s * r_ecef.y(), s * r_ecef.x() + c * r_ecef.y(), r_ecef.z());
}

// Velocity relative to the rotating Earth (and its atmosphere), in ECI axes: v - omega x r.
template <class T>
Vec3<T> relative_velocity_eci(const Vec3<T>& r_eci, const Vec3<T>& v_eci, const EarthModel& earth) {
  const double w = earth.rotation_rad_s;
  return Vec3<T>(v_eci.x() + w * r_eci.y(), v_eci.y() - w * r_eci.x(), v_eci.z());
}

// Geodetic -> ECEF (exact).
template <class T>
Vec3<T> ecef_from_geodetic(const Geodetic<T>& g, const EarthModel& earth) {
  using std::cos; using std::sin; using std::sqrt;
  const double a = earth.equatorial_radius_m, e2 = earth.eccentricity_squared();
  const T sl = sin(g.latitude_rad), cl = cos(g.latitude_rad);
  const T n = a / sqrt(1.0 - e2 * sl * sl);  // prime-vertical radius of curvature
  return Vec3<T>((n + g.altitude_m) * cl * cos(g.longitude_rad),
                 (n + g.altitude_m) * cl * sin(g.longitude_rad),
                 (n * (1.0 - e2) + g.altitude_m) * sl);
}

// ECEF -> geodetic, closed form of Vermeille (2004, J. Geodesy 78), exact for any
// point outside the evolute near the centre; reduces to the sphere for f = 0.
// The shared part: k and sqrt(d^2 + z^2) of Vermeille's solution (ellipsoid only).
template <class T>
struct VermeilleTerms {
  T k, d, dz;
};

template <class T>
VermeilleTerms<T> vermeille_terms(const T& rho2, const T& z, const EarthModel& earth) {
  using std::sqrt; using std::cbrt;
  const double a = earth.equatorial_radius_m, e2 = earth.eccentricity_squared(), e4 = e2 * e2;
  const T rho = sqrt(rho2);
  const T p = rho2 / (a * a);
  const T q = (1.0 - e2) / (a * a) * z * z;
  const T r = (p + q - e4) / 6.0;
  const T s = e4 * p * q / (4.0 * r * r * r);
  // On the equatorial plane (z = 0) s = 0, where sqrt's own derivative is infinite (times ds = 0:
  // NaN for an AD scalar) though the height's is not: t + 1/t, all that u reads, is flat in t at
  // t = 1, so the root may carry a zero derivative there. The same value (0) for double.
  const T root = s == 0.0 ? T(0.0 * s) : T(sqrt(s * (2.0 + s)));
  const T t = cbrt(T(1.0 + s + root));
  const T u = r * (1.0 + t + 1.0 / t);
  const T v = sqrt(u * u + e4 * q);
  const T w = e2 * (u + v - q) / (2.0 * v);
  const T k = sqrt(u + v + w * w) - w;
  const T d = k * rho / (k + e2);
  return {k, d, T(sqrt(d * d + z * z))};
}

template <class T>
Geodetic<T> geodetic_from_ecef(const Vec3<T>& r_ecef, const EarthModel& earth) {
  using std::atan2; using std::sqrt;
  const double a = earth.equatorial_radius_m, e2 = earth.eccentricity_squared();
  const T x = r_ecef.x(), y = r_ecef.y(), z = r_ecef.z();
  const T rho2 = x * x + y * y;
  Geodetic<T> g;
  g.longitude_rad = atan2(y, x);
  if (e2 == 0.0) {
    // Sphere: the closed form degenerates (s = 0 puts sqrt(s) at its singular point, so its
    // derivative is NaN); the spherical relations are exact and smooth.
    g.latitude_rad = atan2(z, T(sqrt(rho2)));
    g.altitude_m = sqrt(rho2 + z * z) - a;
    return g;
  }
  const VermeilleTerms<T> v = vermeille_terms(rho2, z, earth);
  g.latitude_rad = 2.0 * atan2(z, v.d + v.dz);
  g.altitude_m = (v.k + e2 - 1.0) / v.k * v.dz;
  return g;
}

// The height above the ellipsoid alone (the flight's atmosphere needs nothing else): the same
// arithmetic as geodetic_from_ecef(...).altitude_m, without its two arc tangents. It reads z and
// x^2 + y^2 only, so r may be in any frame whose z axis is the rotation axis (ECEF or ECI).
template <class T>
T geodetic_height(const T& rho2, const T& z, const EarthModel& earth) {
  using std::sqrt;
  const double a = earth.equatorial_radius_m, e2 = earth.eccentricity_squared();
  if (e2 == 0.0) return sqrt(rho2 + z * z) - a;
  const VermeilleTerms<T> v = vermeille_terms(rho2, z, earth);
  return (v.k + e2 - 1.0) / v.k * v.dz;
}

template <class T>
T geodetic_altitude(const Vec3<T>& r, const EarthModel& earth) {
  return geodetic_height(T(r.x() * r.x() + r.y() * r.y()), T(r.z()), earth);
}

// The optimizer's AD scalar (preaccumulation): the height's two partial derivatives, by x^2 + y^2
// and by z, from Vermeille's arithmetic on a 2-entry fixed-size AD scalar, chained once onto the
// derivative vectors of r; instead of carrying the flight's whole derivative vector through some
// 40 operations. The same height (the same double operations); derivatives equal to rounding
// (tests/unit/test_earth.cpp checks both against the generic AD path and central differences).
inline AD geodetic_altitude(const Vec3<AD>& r, const EarthModel& earth) {
  using Local = Eigen::AutoDiffScalar<Eigen::Vector2d>;
  const double x = r.x().value(), y = r.y().value();
  const Local h = geodetic_height(Local(x * x + y * y, Eigen::Vector2d(1.0, 0.0)),
                                  Local(r.z().value(), Eigen::Vector2d(0.0, 1.0)), earth);
  const double dh_drho2 = h.derivatives()(0), dh_dz = h.derivatives()(1);
  int n = 0;
  for (int i = 0; i < 3; ++i) n = std::max(n, static_cast<int>(r(i).derivatives().size()));
  DerivativeVector d = DerivativeVector::Zero(n);
  const double chain[3] = {2.0 * x * dh_drho2, 2.0 * y * dh_drho2, dh_dz};
  for (int i = 0; i < 3; ++i)
    if (r(i).derivatives().size() == n) d += chain[i] * r(i).derivatives();
  return AD(h.value(), d);
}

// Local east-north-up unit vectors at a geodetic point, in ECEF axes.
template <class T>
struct EnuBasis {
  Vec3<T> east, north, up;
};

template <class T>
EnuBasis<T> enu_basis(const T& latitude_rad, const T& longitude_rad) {
  using std::cos; using std::sin;
  const T sl = sin(latitude_rad), cl = cos(latitude_rad);
  const T so = sin(longitude_rad), co = cos(longitude_rad);
  EnuBasis<T> b;
  b.east = Vec3<T>(-so, co, T(0.0));
  b.north = Vec3<T>(-sl * co, -sl * so, cl);
  b.up = Vec3<T>(cl * co, cl * so, sl);
  return b;
}

// Local horizontal basis at a position (geocentric: up along r), valid in any
// frame whose z axis is the rotation axis (ECI or ECEF). Used for attitude angles.
template <class T>
EnuBasis<T> geocentric_enu_basis(const Vec3<T>& r) {
  EnuBasis<T> b;
  b.up = r / r.norm();
  const Vec3<T> zhat(T(0.0), T(0.0), T(1.0));
  Vec3<T> east = zhat.cross(b.up);
  b.east = east / east.norm();
  b.north = b.up.cross(b.east);
  return b;
}

}  // namespace liftoff::earth
