#include "liftoff/outputs/numerical_iip.hpp"

#include <array>
#include <cmath>

#include <boost/math/tools/roots.hpp>
#include <boost/numeric/odeint.hpp>

#include "liftoff/earth/constants.hpp"
#include "liftoff/earth/frames.hpp"
#include "liftoff/earth/gravity.hpp"

namespace liftoff::outputs {
namespace {

namespace odeint = boost::numeric::odeint;
using State = std::array<double, 6>;  // r_eci [m], v_eci [m/s]
using Stepper = odeint::runge_kutta_dopri5<State>;

Vec3d position(const State& x) { return Vec3d(x[0], x[1], x[2]); }
Vec3d velocity(const State& x) { return Vec3d(x[3], x[4], x[5]); }

double angle_between(const Vec3d& a, const Vec3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

ExtraAcceleration fall_drag(const vehicle::DragTable& drag, double area_over_mass_m2_kg,
                            const earth::EarthModel& earth, const atmosphere::Atmosphere& atm) {
  return [&drag, area_over_mass_m2_kg, &earth, &atm](const Vec3d& ri, const Vec3d& vi, double ti) -> Vec3d {
    const Vec3d ecef = earth::ecef_from_eci(ri, ti, earth);
    const double h = earth::geodetic_from_ecef(ecef, earth).altitude_m;
    const auto air = atmosphere::evaluate(atm, h);
    if (!(air.density_kg_m3 > 0.0)) return Vec3d::Zero();
    const Vec3d vr = earth::relative_velocity_eci(ri, vi, earth);
    const double speed = vr.norm();
    const double cd = drag.cd_at(speed / air.speed_of_sound_m_s);
    return (-0.5 * air.density_kg_m3 * cd * area_over_mass_m2_kg * speed) * vr;
  };
}

namespace {

// The time to look for an impact: two orbital periods of a bound state, else a day [s].
double search_time_s(const Vec3d& r_eci, const Vec3d& v_eci, const earth::EarthModel& earth, double given_s) {
  if (given_s > 0.0) return given_s;
  const double energy = 0.5 * v_eci.squaredNorm() - earth.gm_m3_s2 / r_eci.norm();
  if (!(energy < 0.0)) return 86400.0;
  const double a = -earth.gm_m3_s2 / (2.0 * energy);
  return 2.0 * 2.0 * constants::pi * std::sqrt(a * a * a / earth.gm_m3_s2);
}

// The last dense-output step before the ground: its start state, the altitude there and the central
// angle flown up to it. Null: no impact within max_time_s, or the state stopped being finite.
struct LastStep {
  State x_old;
  double g_old = 0.0;
  double central_angle_rad = 0.0;
};

template <class Dense, class Rhs, class Altitude>
std::optional<LastStep> step_to_ground(Dense& dense, const Rhs& rhs, const Altitude& altitude, const State& x0,
                                       double max_time_s) {
  LastStep s{x0, altitude(x0), 0.0};
  for (;;) {
    if (dense.current_time() >= max_time_s) return std::nullopt;
    dense.do_step(rhs);
    const State& x_new = dense.current_state();
    for (double c : x_new)
      if (!std::isfinite(c)) return std::nullopt;
    const double g_new = altitude(x_new);
    if (g_new <= 0.0) return s;
    s.central_angle_rad += angle_between(position(s.x_old), position(x_new));
    s.x_old = x_new;
    s.g_old = g_new;
  }
}

// The crossing lies in [t_a, t_b] (g_a > 0 >= g_b): TOMS 748 (Boost.Math) on the dense output, to a
// bracket of 1e-9 s; of its two ends, the one with the smaller |altitude| is the crossing.
template <class Dense, class Altitude>
double crossing_time(Dense& dense, const Altitude& altitude, double g_old) {
  const double t_a = dense.previous_time(), t_b = dense.current_time();
  const double g_b = altitude(dense.current_state());
  if (g_b == 0.0) return t_b;
  State x_tmp;
  auto g = [&](double t) {
    dense.calc_state(t, x_tmp);
    return altitude(x_tmp);
  };
  std::uintmax_t max_evaluations = 100;
  const auto [lo, hi] = boost::math::tools::toms748_solve(
      g, t_a, t_b, g_old, g_b, [](double l, double h) { return h - l <= 1e-9; }, max_evaluations,
      boost::math::policies::policy<boost::math::policies::evaluation_error<boost::math::policies::ignore_error>>());
  return std::abs(g(lo)) < std::abs(g(hi)) ? lo : hi;
}

// The impact point from the state at the crossing (t: since lift-off).
ImpactPoint<double> impact_point(const Vec3d& r_hit, double tau_hit, double time_s, double central_angle_rad,
                                 const earth::EarthModel& earth) {
  const double t_abs = time_s + tau_hit;
  const Vec3d r_ecef = earth::ecef_from_eci(r_hit, t_abs, earth);
  const auto geo = earth::geodetic_from_ecef(r_ecef, earth);
  ImpactPoint<double> p;
  p.latitude_rad = geo.latitude_rad;
  p.longitude_rad = detail::wrap_pi(geo.longitude_rad);
  p.time_to_impact_s = tau_hit;
  p.central_angle_rad = central_angle_rad;
  p.u_impact_eci = r_hit / r_hit.norm();
  return p;
}

}  // namespace

std::optional<ImpactPoint<double>> numerical_iip(const Vec3d& r_eci, const Vec3d& v_eci,
                                                 double time_s, const earth::EarthModel& earth,
                                                 const NumericalIipOptions& options) {
  const double h_impact = options.impact_altitude_m;
  // Geodetic altitude does not depend on longitude, so ECI coordinates can be used directly.
  auto altitude = [&](const State& x) {
    return earth::geodetic_from_ecef(position(x), earth).altitude_m - h_impact;
  };

  State x0 = {r_eci.x(), r_eci.y(), r_eci.z(), v_eci.x(), v_eci.y(), v_eci.z()};
  if (!(altitude(x0) > 0.0)) return std::nullopt;
  const double max_time = search_time_s(r_eci, v_eci, earth, options.max_time_s);

  // tau: time since the given state; t = time_s + tau is the time since lift-off.
  auto rhs = [&](const State& x, State& dxdt, double tau) {
    const Vec3d r = position(x);
    Vec3d a = earth::gravity_acceleration(r, earth);
    if (options.extra_acceleration) a += options.extra_acceleration(r, velocity(x), time_s + tau);
    dxdt = {x[3], x[4], x[5], a.x(), a.y(), a.z()};
  };

  const double abs_tol = options.absolute_tolerance, rel_tol = options.relative_tolerance;
  auto dense = odeint::make_dense_output(abs_tol, rel_tol, options.max_step_s, Stepper());
  dense.initialize(x0, 0.0, 1.0);
  const std::optional<LastStep> last = step_to_ground(dense, rhs, altitude, x0, max_time);
  if (!last) return std::nullopt;
  const double t_hit = crossing_time(dense, altitude, last->g_old);

  // Re-integrate the last partial step without interpolation, then remove the remaining
  // (sub-millimetre) altitude error along the velocity.
  State x_hit = last->x_old;
  const double t_start = dense.previous_time();
  if (t_hit > t_start) {
    odeint::integrate_adaptive(odeint::make_controlled(abs_tol, rel_tol, Stepper()), rhs, x_hit,
                               t_start, t_hit, (t_hit - t_start) / 4.0);
  }
  Vec3d r_hit = position(x_hit);
  const Vec3d v_hit = velocity(x_hit);
  double tau_hit = t_hit;
  {
    const double dt_probe = 1e-3;
    State probe = x_hit;
    for (int i = 0; i < 3; ++i) probe[i] += v_hit[i] * dt_probe;
    const double rate = (altitude(probe) - altitude(x_hit)) / dt_probe;
    if (rate < 0.0) {
      const double dt = -altitude(x_hit) / rate;
      r_hit += v_hit * dt;
      tau_hit += dt;
    }
  }
  return impact_point(r_hit, tau_hit, time_s, last->central_angle_rad + angle_between(position(last->x_old), r_hit), earth);
}

}  // namespace liftoff::outputs
