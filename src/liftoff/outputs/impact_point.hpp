#pragma once
// Instantaneous impact point (IIP): where the vehicle would hit the ground if its engines were
// cut now. Analytic, non-iterative algorithm of Ahn and Roh (2012, J. Guidance, Control, and
// Dynamics 35(2)) as given in the reference notes (section 2): after cut-off the vehicle flies a
// Kepler orbit (no drag, no J2) to a sphere of radius R while the Earth turns under it.
//
// Conventions (see docs/models/outputs.md):
// - Inputs are the ECI position r_eci [m], the inertial velocity v_eci [m/s] and the time since
//   lift-off time_s [s] (ECI coincides with ECEF at t = 0).
// - std::nullopt means "no impact point" (written as null): the state is not above the impact
//   surface (r0 <= R), or it never comes down to R (perigee above R: negative discriminant), or
//   it is not on an elliptic trajectory (L = v0^2 r0 / GM >= 2), or its angular momentum is
//   exactly zero (purely radial motion, for which the range equation is degenerate).
// - The central angle phi in (0, 2 pi) is the angle travelled from now to impact, taken on the
//   descending crossing of R (phi = atan2(sin phi, cos phi), not asin, so phi > 90 deg is right).
// - Longitude is Earth-fixed: atan2(u_y, u_x) - omega_E (t + t_f), wrapped to (-pi, pi].
// - u_impact_eci is the unit vector to the impact point in ECI axes (inertial space, where the
//   vehicle will be at impact).
// - Smooth in the state away from the no-impact boundaries: the only branches are on values, and
//   they select between formulas that agree (angle wrapping).
#include <cmath>
#include <optional>

#include "liftoff/earth/constants.hpp"
#include "liftoff/earth/earth_model.hpp"
#include "liftoff/earth/scalar.hpp"
#include "liftoff/outputs/orbital_elements.hpp"

namespace liftoff::outputs {

template <class T>
struct ImpactPoint {
  T latitude_rad;       // geocentric (analytic_iip) or geodetic (ellipsoid / numerical variants)
  T longitude_rad;      // Earth-fixed, (-pi, pi]
  T time_to_impact_s;   // t_f [s] from the given state
  T central_angle_rad;  // phi [rad], angle between r now and r at impact, in (0, 2 pi)
  Vec3<T> u_impact_eci;  // unit vector of the impact position, ECI axes
};

namespace detail {

// The Kepler part of the algorithm: central angle, time of flight and impact direction to the
// sphere of radius R (R may depend on the state, hence of type T).
template <class T>
struct KeplerImpact {
  T central_angle_rad;
  T time_of_flight_s;
  Vec3<T> u_impact;
};

template <class T>
std::optional<KeplerImpact<T>> kepler_impact(const Vec3<T>& r, const Vec3<T>& v, double gm,
                                             const T& R) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  constexpr double two_pi = 2.0 * constants::pi;

  const T r0 = sqrt(T(r.squaredNorm()));
  if (!(value_of(r0) > value_of(R))) return std::nullopt;
  const T v0_2 = v.squaredNorm();
  const T v0 = sqrt(v0_2);
  const Vec3<T> h = r.cross(v);
  const T h2 = h.squaredNorm();
  if (!(value_of(h2) > 0.0)) return std::nullopt;
  const T L = v0_2 * r0 / gm;
  if (!(value_of(L) < 2.0)) return std::nullopt;

  const T r0v0 = r0 * v0;
  const T sin_g = r.dot(v) / r0v0;       // sin g0
  const T cos_g = sqrt(h2) / r0v0;        // cos g0 = |r x v| / (r0 v0) > 0
  const T k = gm * r0 / h2;               // 1 / (L cos^2 g0) = r0 / p
  // Range equation c1 sin(phi) + c2 cos(phi) = c3.
  const T c1 = -sin_g / cos_g;
  const T c2 = 1.0 - k;
  const T c3 = r0 / R - k;
  const T a2 = c1 * c1 + c2 * c2;
  const T disc = a2 - c3 * c3;  // the reference's discriminant is c2^2 * disc
  if (!(value_of(disc) >= 0.0)) return std::nullopt;
  const T s = sqrt(disc);
  // Descending crossing (r0/r increasing with phi). Equal to the reference's
  // [c1 c3 + sqrt(c1^2 c3^2 - (c1^2+c2^2)(c3^2-c2^2))] / (c1^2+c2^2) when c2 < 0 (horizontal
  // speed below circular), and also right when c2 >= 0; cos phi = (c3 - c1 sin phi) / c2
  // rewritten without the division by c2.
  const T sin_phi = (c1 * c3 - c2 * s) / a2;
  const T cos_phi = (c2 * c3 + c1 * s) / a2;
  T phi = atan2s(sin_phi, cos_phi);
  if (value_of(phi) <= 0.0) phi += two_pi;

  const T cos_g_phi = cos_g * cos_phi - sin_g * sin_phi;  // cos(g0 + phi)
  KeplerImpact<T> out;
  out.central_angle_rad = phi;
  const T coef_r = cos_g_phi / cos_g;
  const T coef_v = sin_phi / cos_g;
  const T inv_r0 = 1.0 / r0, inv_v0 = 1.0 / v0;
  out.u_impact = Vec3<T>(coef_r * inv_r0 * r.x() + coef_v * inv_v0 * v.x(),
                         coef_r * inv_r0 * r.y() + coef_v * inv_v0 * v.y(),
                         coef_r * inv_r0 * r.z() + coef_v * inv_v0 * v.z());

  // Time of free flight (Bate, Mueller and White form). The atan2 arguments of the reference,
  // (sqrt(2/L - 1), cos g0 cot(phi/2) - sin g0), are multiplied by sin(phi/2) > 0.
  const T half = 0.5 * phi;
  const T sh = sin(half), ch = cos(half);
  const T q = 2.0 / L - 1.0;
  const T sq = sqrt(q);
  const T one_minus_cos = 1.0 - cos_phi;
  const T term1 = (sin_g / cos_g * one_minus_cos + (1.0 - L) * sin_phi) /
                  ((2.0 - L) * (one_minus_cos * k + coef_r));
  const T term2 = 2.0 * cos_g / (L * q * sq) * atan2s(T(sq * sh), T(cos_g * ch - sin_g * sh));
  out.time_of_flight_s = r0 / (v0 * cos_g) * (term1 + term2);
  return out;
}

template <class T>
T earth_fixed_longitude(const Vec3<T>& u, const T& time_s, const T& tof_s, double omega) {
  return wrap_pi(T(atan2s(u.y(), u.x()) - omega * (time_s + tof_s)));
}

// Geocentric radius of the ellipsoid along the direction u (unit vector).
template <class T>
T ellipsoid_radius_along(const Vec3<T>& u, const earth::EarthModel& earth) {
  using std::sqrt;
  const double a = earth.equatorial_radius_m, b = earth.polar_radius_m();
  return 1.0 / sqrt(T((u.x() * u.x() + u.y() * u.y()) / (a * a) + u.z() * u.z() / (b * b)));
}

}  // namespace detail

namespace detail {
// The impact point of a Kepler solution: latitude of the direction u with tan(lat) =
// u_z / ((1 - e2) rho) (e2 = 0: geocentric; e2 of the ellipsoid: geodetic of its surface point),
// Earth-fixed longitude at the time of impact.
template <class T>
ImpactPoint<T> impact_point_from(const KeplerImpact<T>& k, const T& time_s, const earth::EarthModel& earth,
                                 double e2) {
  const Vec3<T>& u = k.u_impact;
  ImpactPoint<T> p;
  p.latitude_rad = atan2s(u.z(), T((1.0 - e2) * safe_sqrt(T(u.x() * u.x() + u.y() * u.y()))));
  p.longitude_rad = earth_fixed_longitude(u, time_s, k.time_of_flight_s, earth.rotation_rad_s);
  p.time_to_impact_s = k.time_of_flight_s;
  p.central_angle_rad = k.central_angle_rad;
  p.u_impact_eci = u;
  return p;
}
}  // namespace detail

// Analytic IIP on the sphere of radius impact_radius_m (e.g. earth.equatorial_radius_m, or a
// radius plus an impact altitude). Uses earth.gm_m3_s2 and earth.rotation_rad_s only (the shape
// and J2 are ignored). Latitude is geocentric.
template <class T>
std::optional<ImpactPoint<T>> analytic_iip(const Vec3<T>& r_eci, const Vec3<T>& v_eci,
                                           const T& time_s, const earth::EarthModel& earth,
                                           double impact_radius_m) {
  using std::sqrt;
  const auto k = detail::kepler_impact(r_eci, v_eci, earth.gm_m3_s2, T(impact_radius_m));
  if (!k) return std::nullopt;
  return detail::impact_point_from(*k, time_s, earth, 0.0);  // geocentric latitude
}

// Analytic IIP on the ellipsoid: R = the geocentric radius of the ellipsoid along the impact
// direction, by a fixed-point iteration started from the radius under the current position
// (kIipEllipsoidIterations updates, a fixed count so the result is a smooth function of the
// state), then a last evaluation with the final R. Latitude is geodetic (of the ellipsoid point
// in the impact direction). For flattening 0 this equals analytic_iip with R = a.
inline constexpr int kIipEllipsoidIterations = 3;

template <class T>
std::optional<ImpactPoint<T>> analytic_iip_ellipsoid(const Vec3<T>& r_eci, const Vec3<T>& v_eci,
                                                     const T& time_s,
                                                     const earth::EarthModel& earth) {
  using std::sqrt;
  const T r0 = sqrt(T(r_eci.squaredNorm()));
  const Vec3<T> u0 = r_eci / r0;
  T R = detail::ellipsoid_radius_along(u0, earth);
  std::optional<detail::KeplerImpact<T>> k;
  for (int it = 0; it <= kIipEllipsoidIterations; ++it) {
    k = detail::kepler_impact(r_eci, v_eci, earth.gm_m3_s2, R);
    if (!k) return std::nullopt;
    if (it < kIipEllipsoidIterations) R = detail::ellipsoid_radius_along(k->u_impact, earth);
  }
  return detail::impact_point_from(*k, time_s, earth, earth.eccentricity_squared());  // geodetic
}

// Compiled once in impact_point.cpp for double and liftoff::AD.
extern template std::optional<ImpactPoint<double>> analytic_iip<double>(
    const Vec3<double>&, const Vec3<double>&, const double&, const earth::EarthModel&, double);
extern template std::optional<ImpactPoint<AD>> analytic_iip<AD>(const Vec3<AD>&, const Vec3<AD>&,
                                                                 const AD&,
                                                                 const earth::EarthModel&, double);
extern template std::optional<ImpactPoint<double>> analytic_iip_ellipsoid<double>(
    const Vec3<double>&, const Vec3<double>&, const double&, const earth::EarthModel&);
extern template std::optional<ImpactPoint<AD>> analytic_iip_ellipsoid<AD>(
    const Vec3<AD>&, const Vec3<AD>&, const AD&, const earth::EarthModel&);

}  // namespace liftoff::outputs
