#pragma once
// Classical orbital elements from an inertial state (Vallado, Fundamentals of Astrodynamics
// and Applications, algorithm rv2coe), plus cheap smooth functions for optimizer constraints.
//
// Conventions (see docs/models/outputs.md):
// - Angles in [0, 2 pi). Every angle is computed with atan2 of a sine and a cosine component
//   (the same values as Vallado's acos + quadrant checks, but accurate near 0 and pi and
//   never NaN from rounding).
// - Equatorial orbit (i < 1e-9 rad or i > pi - 1e-9 rad): RAAN = 0, raan_defined = false, and
//   the argument of perigee is measured from the ECI x axis in the direction of motion (it is the
//   true longitude of perigee; for a retrograde orbit it is measured clockwise seen from +z,
//   as Vallado does).
// - Circular orbit (e < 1e-9): argument of perigee = 0, argument_of_perigee_defined = false, and
//   the true anomaly is the argument of latitude (measured from the ascending node), or the true
//   longitude (measured from the x axis) if the orbit is also equatorial.
// - Non-elliptic orbit (specific energy >= 0): semi_major_axis_m = -mu / (2 energy), negative for
//   a hyperbola; exactly parabolic (energy == 0.0): +infinity. apogee_radius_m = +infinity for
//   every non-elliptic orbit (writers output it as null). Perigee radius p / (1 + e) and the
//   semilatus rectum are finite for every conic.
// - Rectilinear motion (zero angular momentum): treated as equatorial (i = 0), e from the
//   eccentricity vector, true anomaly 0 or pi. No NaN is produced for any finite state with r != 0.
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "liftoff/earth/constants.hpp"
#include "liftoff/earth/scalar.hpp"

namespace liftoff::outputs {

template <class T>
struct OrbitalElements {
  T semi_major_axis_m;          // a [m]; negative for a hyperbola, +inf for a parabola
  T eccentricity;               // e [-]
  T inclination_rad;            // i [rad], [0, pi]
  T raan_rad;                   // right ascension of the ascending node [rad], 0 if undefined
  T argument_of_perigee_rad;    // omega [rad]; longitude of perigee if equatorial; 0 if circular
  T true_anomaly_rad;           // nu [rad]; argument of latitude / true longitude if circular
  T perigee_radius_m;           // p / (1 + e) [m]
  T apogee_radius_m;            // a (1 + e) [m]; +inf for non-elliptic orbits
  T semilatus_rectum_m;         // p = h^2 / mu [m]
  T specific_energy_J_kg;       // v^2/2 - mu/r [J/kg]
  bool raan_defined;            // false for equatorial orbits
  bool argument_of_perigee_defined;  // false for circular orbits
};

inline constexpr double kEquatorialInclinationTolerance = 1e-9;  // [rad]
inline constexpr double kCircularEccentricityTolerance = 1e-9;   // [-]

namespace detail {

// atan2 for double and for liftoff::AD. Eigen's AutoDiff atan2 returns a heap-allocated
// dynamic derivative vector; this one keeps liftoff::DerivativeVector (stack). The derivative
// at (0, 0) is set to zero instead of NaN.
inline double atan2s(double y, double x) { return std::atan2(y, x); }

inline AD atan2s(const AD& y, const AD& x) {
  const double yv = y.value(), xv = x.value();
  const double h2 = xv * xv + yv * yv;
  const auto& dy = y.derivatives();
  const auto& dx = x.derivatives();
  AD out;
  out.value() = std::atan2(yv, xv);
  const Eigen::Index n = dy.size() > dx.size() ? dy.size() : dx.size();
  if (h2 == 0.0) {
    out.derivatives() = DerivativeVector::Zero(n);
  } else if (dy.size() == dx.size()) {
    out.derivatives() = (dy * xv - dx * yv) / h2;
  } else if (dy.size() == 0) {
    out.derivatives() = dx * (-yv / h2);
  } else {
    out.derivatives() = dy * (xv / h2);
  }
  return out;
}

// sqrt that returns 0 with zero derivative at exactly 0 (AutoDiff would give NaN derivatives).
template <class T>
T safe_sqrt(const T& x) {
  using std::sqrt;
  if (value_of(x) <= 0.0) return T(0.0) * x;  // keeps the derivative vector size, all zeros
  return sqrt(x);
}

// Wrap to [0, 2 pi). The shift is a constant, so derivatives pass through unchanged.
template <class T>
T wrap_two_pi(const T& x) {
  constexpr double two_pi = 2.0 * constants::pi;
  double k = std::floor(value_of(x) / two_pi);
  T y = x - two_pi * k;
  if (value_of(y) >= two_pi) y -= two_pi;
  if (value_of(y) < 0.0) y += two_pi;
  return y;
}

// Wrap to (-pi, pi].
template <class T>
T wrap_pi(const T& x) {
  constexpr double pi = constants::pi, two_pi = 2.0 * constants::pi;
  double k = std::ceil((value_of(x) - pi) / two_pi);
  T y = x - two_pi * k;
  if (value_of(y) > pi) y -= two_pi;
  if (value_of(y) <= -pi) y += two_pi;
  return y;
}

}  // namespace detail

// Inclination [rad] in [0, pi]: acos(h_z / |h|), computed as atan2(|h_xy|, h_z) (same value,
// accurate near 0 and pi, never NaN). Smooth except at i = 0 and i = pi, where no function of
// the inclination angle is differentiable; constrain cos i = h_z / |h| there instead.
template <class T>
T inclination(const Vec3<T>& r, const Vec3<T>& v) {
  const Vec3<T> h = r.cross(v);
  const T hxy = detail::safe_sqrt(T(h.x() * h.x() + h.y() * h.y()));
  return detail::atan2s(hxy, h.z());
}

// Flight-path angle [rad] above the local horizontal (geocentric): asin(r.v / (|r||v|)),
// computed as atan2(r.v, |r x v|) (same value, never NaN, 0 for v = 0).
template <class T>
T flight_path_angle(const Vec3<T>& r, const Vec3<T>& v) {
  const Vec3<T> h = r.cross(v);
  return detail::atan2s(T(r.dot(v)), detail::safe_sqrt(T(h.squaredNorm())));
}

template <class T>
OrbitalElements<T> orbital_elements(const Vec3<T>& r_eci, const Vec3<T>& v_eci, double gm_m3_s2) {
  using detail::atan2s;
  using detail::safe_sqrt;
  using detail::wrap_two_pi;
  constexpr double pi = constants::pi;
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double mu = gm_m3_s2;

  const Vec3<T>& r = r_eci;
  const Vec3<T>& v = v_eci;
  const T rn = safe_sqrt(T(r.squaredNorm()));
  const T v2 = v.squaredNorm();
  const T rv = r.dot(v);
  const Vec3<T> h = r.cross(v);
  const T h2 = h.squaredNorm();
  const T hn = safe_sqrt(h2);
  const T radial_coeff = (v2 - mu / rn) / mu;
  const T velocity_coeff = rv / mu;
  const Vec3<T> e_vec = radial_coeff * r - velocity_coeff * v;  // eccentricity vector
  const T e = safe_sqrt(T(e_vec.squaredNorm()));

  OrbitalElements<T> el;
  el.specific_energy_J_kg = 0.5 * v2 - mu / rn;
  el.eccentricity = e;
  el.semilatus_rectum_m = h2 / mu;
  const double energy = value_of(el.specific_energy_J_kg);
  el.semi_major_axis_m = energy != 0.0 ? T(-mu / (2.0 * el.specific_energy_J_kg)) : T(inf);
  el.perigee_radius_m = el.semilatus_rectum_m / (1.0 + e);
  el.apogee_radius_m = energy < 0.0 ? T(el.semi_major_axis_m * (1.0 + e)) : T(inf);

  // Inclination and node.
  const T hxy = safe_sqrt(T(h.x() * h.x() + h.y() * h.y()));
  el.inclination_rad = atan2s(hxy, h.z());
  const double i_val = value_of(el.inclination_rad);
  const bool equatorial = i_val < kEquatorialInclinationTolerance ||
                          i_val > pi - kEquatorialInclinationTolerance;
  const bool circular = value_of(e) < kCircularEccentricityTolerance;

  // Orbit normal (z for rectilinear motion, where h = 0).
  const Vec3<T> h_hat = value_of(hn) > 0.0 ? Vec3<T>(h / hn) : Vec3<T>(T(0.0), T(0.0), T(1.0));
  // Reference direction in the orbit plane: ascending node, or the x axis if equatorial.
  Vec3<T> node;
  if (!equatorial) {
    node = Vec3<T>(-h.y() / hxy, h.x() / hxy, T(0.0));
    el.raan_rad = wrap_two_pi(atan2s(T(h.x()), T(-h.y())));
    el.raan_defined = true;
  } else {
    node = Vec3<T>(T(1.0), T(0.0), T(0.0));
    el.raan_rad = T(0.0);
    el.raan_defined = false;
  }

  if (!circular) {
    // Angle from the node (or x) to perigee, and from perigee to r, in the direction of motion.
    el.argument_of_perigee_rad =
        wrap_two_pi(atan2s(T(h_hat.dot(node.cross(e_vec))), T(node.dot(e_vec))));
    el.argument_of_perigee_defined = true;
    el.true_anomaly_rad = wrap_two_pi(atan2s(T(h_hat.dot(e_vec.cross(r))), T(e_vec.dot(r))));
  } else {
    el.argument_of_perigee_rad = T(0.0);
    el.argument_of_perigee_defined = false;
    // Argument of latitude (inclined) or true longitude (equatorial).
    el.true_anomaly_rad = wrap_two_pi(atan2s(T(h_hat.dot(node.cross(r))), T(node.dot(r))));
  }
  return el;
}

}  // namespace liftoff::outputs
