// Orbit insertion (paper eq. 24) and element targets, on the state at the end of the last phase.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "liftoff/design/coasts.hpp"
#include "liftoff/design/constraints/family.hpp"
#include "liftoff/earth/frames.hpp"

namespace liftoff::design {
namespace {

constexpr double kFarElementTolerance = 1e-4;  // relative, of the apogee radius or the semi-major axis

constexpr double kDeg = constants::deg;

// A radius-like element X (the apogee radius, the semi-major axis) is infinite for a parabola and
// undefined beyond it, which trial orbits reach (a GTO's first guess may escape): such a row had no
// value and IPOPT stopped at iteration 0 (issue 23, random launchers). The row is evaluated from the
// smooth inverse 1/X instead, as X_t - X_t^2 (1/X - 1/X_t) - offset: equal to X - offset at the
// target X_t and to first order about it (second order: (X - X_t)^2 / X_t, 0.2 m at 3 km off a GTO's
// apogee), finite for every orbit, growing towards X_t (1 + ...) for escaping ones.
template <class T>
T inverse_surrogate(const T& inverse, double target, double offset) {
  return T(target - offset) - target * target * (inverse - 1.0 / target);
}

template <class T>
T energy(const Vec3<T>& r, const Vec3<T>& v, double gm) {
  return 0.5 * v.squaredNorm() - gm / r.norm();
}

enum Quantity {
  altitude, flight_path_angle, inertial_speed, circular_speed, inclination, semi_major_axis, eccentricity,
  raan, argument_of_perigee, perigee_altitude, apogee_altitude, coast_perigee_altitude
};

class OrbitTargets final : public FamilyOf<OrbitTargets> {
 public:
  std::string_view name() const override { return "orbit targets"; }

  void declare(const DeclareContext& ctx, std::vector<Constraint>& rows) const override {
    const OrbitTarget& o = ctx.spec.orbit;
    auto eq = [&](Quantity k, double target, double scale, const char* name) {
      Constraint c;
      c.family = this;
      c.kind = k;
      c.scale = scale;
      c.lower = c.upper = target;
      c.name = name;
      c.group = "orbit";
      c.reads = RowReads::final_state;
      rows.push_back(c);
    };
    if (o.altitude_m) eq(altitude, *o.altitude_m, 1e3, "orbit altitude [m]");
    if (o.flight_path_angle_rad) eq(flight_path_angle, *o.flight_path_angle_rad, kDeg, "orbit flight-path angle [rad]");
    if (o.inertial_speed_m_s) eq(inertial_speed, *o.inertial_speed_m_s, 10.0, "orbit inertial speed [m/s]");
    if (o.circular_speed) eq(circular_speed, 0.0, 10.0, "orbit speed - circular speed [m/s]");
    if (o.inclination_rad) eq(inclination, *o.inclination_rad, kDeg, "orbit inclination [rad]");
    if (o.semi_major_axis_m) eq(semi_major_axis, *o.semi_major_axis_m, 1e3, "orbit semi-major axis [m]");
    if (o.eccentricity) eq(eccentricity, *o.eccentricity, 1e-3, "orbit eccentricity");
    if (o.raan_rad) eq(raan, *o.raan_rad, kDeg, "orbit RAAN [rad]");
    if (o.argument_of_perigee_rad) eq(argument_of_perigee, *o.argument_of_perigee_rad, kDeg, "orbit argument of perigee [rad]");
    if (o.perigee_altitude_m) eq(perigee_altitude, *o.perigee_altitude_m, 1e3, "orbit perigee altitude [m]");
    if (o.apogee_altitude_m) eq(apogee_altitude, *o.apogee_altitude_m, 1e3, "orbit apogee altitude [m]");
    declare_coasts(ctx, rows);
  }

  // A restart coast starts on an orbit that clears the atmosphere (design/coasts.hpp): one row on
  // the first sample of each such coast (its orbit is fixed there but for the drag).
  void declare_coasts(const DeclareContext& ctx, std::vector<Constraint>& rows) const {
    for (int p : restart_coasts(ctx.mission)) {
      const auto& smp = ctx.first.samples;
      const auto it = std::find_if(smp.begin(), smp.end(), [&](const auto& s) { return s.phase == p; });
      if (it == smp.end()) continue;
      Constraint c;
      c.family = this;
      c.kind = coast_perigee_altitude;
      c.index = c.at = int(it - smp.begin());
      c.component = p;
      c.scale = 1e3;
      c.lower = coast_perigee_floor(ctx.spec.orbit);
      c.upper = std::numeric_limits<double>::infinity();
      c.name = fmt::format("perigee altitude at the start of {} [m]", ctx.mission.phases[p].name);
      c.group = "orbit";
      c.reads = RowReads::sample;
      rows.push_back(c);
    }
  }

  template <class T>
  T value_of(const Constraint& c, const EvalContext<T>& ctx) const {
    using std::asin; using std::sqrt;
    const auto& m = ctx.mission;
    const Vec3<T>& r = ctx.flight.final.r_eci;
    const Vec3<T>& v = ctx.flight.final.v_eci;
    switch (Quantity(c.kind)) {
      case altitude: return earth::geodetic_from_ecef(earth::ecef_from_eci(r, ctx.flight.final.time_s, m.earth), m.earth).altitude_m;
      case flight_path_angle: return asin(r.dot(v) / (r.norm() * v.norm()));
      case inertial_speed: return v.norm();
      case circular_speed: return v.norm() - sqrt(m.earth.gm_m3_s2 / r.norm());
      case inclination: return outputs::inclination(r, v);
      case semi_major_axis: return inverse_surrogate(T(-2.0 * energy(r, v, m.earth.gm_m3_s2) / m.earth.gm_m3_s2), c.lower, 0.0);
      case eccentricity: return ctx.elements().eccentricity;
      case raan: return ctx.elements().raan_rad;
      case argument_of_perigee: return ctx.elements().argument_of_perigee_rad;
      case perigee_altitude: return ctx.elements().perigee_radius_m - m.earth.equatorial_radius_m;
      case coast_perigee_altitude: {
        const auto& s = ctx.flight.samples.at(c.index);
        return outputs::orbital_elements(s.r_eci, s.v_eci, m.earth.gm_m3_s2).perigee_radius_m - m.earth.equatorial_radius_m;
      }
      case apogee_altitude:  // 1/r_a = (1 - e) / p, finite for any orbit with angular momentum
        return inverse_surrogate(T((1.0 - ctx.elements().eccentricity) / ctx.elements().semilatus_rectum_m),
                                 c.lower + m.earth.equatorial_radius_m, m.earth.equatorial_radius_m);
    }
    return T(0.0);
  }

  // The coast's row on the dense re-flight: its first sample there (the samples differ).
  double reflown_value(const Constraint& c, const ReflownContext& ctx) const override {
    if (Quantity(c.kind) != coast_perigee_altitude) return ctx.dense_value;
    const auto& smp = ctx.reflown.samples;
    const auto it = std::find_if(smp.begin(), smp.end(), [&](const auto& s) { return s.phase == c.component; });
    if (it == smp.end()) return -std::numeric_limits<double>::infinity();
    return outputs::orbital_elements(it->r_eci, it->v_eci, ctx.mission.earth.gm_m3_s2).perigee_radius_m -
           ctx.mission.earth.equatorial_radius_m;
  }

  double tolerance(const Constraint& c, const OrbitTarget& o) const override {
    switch (Quantity(c.kind)) {
      case altitude: case perigee_altitude: case coast_perigee_altitude: return o.altitude_tolerance_m;
      // Far from the insertion point an orbit element amplifies the flight's integration error: a
      // GTO's apogee moves about 60 km per m/s at insertion, so the fixed-step flight's 0.05 m/s is
      // 3 km there (issue 23, random launchers). Met within 1e-4 of the radius (GTO apogee 4.2 km,
      // LEO semi-major axis 0.7 km: tighter than the 1 m/s speed tolerance implies).
      case semi_major_axis: return std::max(o.altitude_tolerance_m, kFarElementTolerance * c.lower);
      case apogee_altitude: return std::max(o.altitude_tolerance_m, kFarElementTolerance * (constants::wgs84_a_m + c.lower));
      case flight_path_angle: case inclination: case raan: case argument_of_perigee: return o.angle_tolerance_rad;
      case inertial_speed: case circular_speed: return o.speed_tolerance_m_s;
      case eccentricity: return 1e-4;
    }
    return 0.0;
  }
};

}  // namespace

const ConstraintFamily& orbit_targets() {
  static const OrbitTargets family;
  return family;
}

}  // namespace liftoff::design
