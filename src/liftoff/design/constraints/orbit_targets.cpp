// Orbit insertion (paper eq. 24) and element targets, on the state at the end of the last phase.
#include <fmt/format.h>

#include <cmath>

#include "liftoff/design/constraints/family.hpp"
#include "liftoff/earth/frames.hpp"

namespace liftoff::design {
namespace {

constexpr double kDeg = constants::deg;

enum Quantity {
  altitude, flight_path_angle, inertial_speed, circular_speed, inclination, semi_major_axis, eccentricity,
  raan, argument_of_perigee, perigee_altitude, apogee_altitude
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
      case semi_major_axis: return ctx.elements().semi_major_axis_m;
      case eccentricity: return ctx.elements().eccentricity;
      case raan: return ctx.elements().raan_rad;
      case argument_of_perigee: return ctx.elements().argument_of_perigee_rad;
      case perigee_altitude: return ctx.elements().perigee_radius_m - m.earth.equatorial_radius_m;
      case apogee_altitude: return ctx.elements().apogee_radius_m - m.earth.equatorial_radius_m;
    }
    return T(0.0);
  }

  double tolerance(const Constraint& c, const OrbitTarget& o) const override {
    switch (Quantity(c.kind)) {
      case altitude: case semi_major_axis: case perigee_altitude: case apogee_altitude: return o.altitude_tolerance_m;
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
