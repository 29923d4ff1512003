#include "liftoff/design/initial_guess.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <functional>
#include <optional>

#include "liftoff/design/coasts.hpp"
#include "liftoff/earth/frames.hpp"
#include "liftoff/flight/checkpoint.hpp"
#include "liftoff/flight/flight_inputs.hpp"
#include "liftoff/flight/simulate.hpp"
#include "liftoff/flight/steering/registry.hpp"
#include "liftoff/flight/throttle.hpp"
#include "liftoff/mission/mission.hpp"

namespace liftoff::design {
namespace {

constexpr double kPi = constants::pi;
constexpr double kDeg = constants::deg;
constexpr double kFallbackPitchOverEnd = 87.0 * kDeg;
constexpr double kFallbackUpperStart = 25.0 * kDeg;
// Search range of the pitch-over end: 89 deg at most, so that a solver's push away from the
// 90 deg pitch bound (IPOPT: about 0.9 deg) does not move the start far from the guess.
constexpr double kMinPitchOverEnd = 30.0 * kDeg;
constexpr double kMaxPitchOverEnd = 89.0 * kDeg;
// The burn before a coast: its duration searched within these factors of the file's value, the
// pitch law and the duration fitted in turn this many times (docs/first-guess.md).
constexpr double kCoastBurnShortest = 0.3;
constexpr int kCoastGuessPasses = 5;
// A parking orbit the guess counts as reached: level and at the target altitude within these.
constexpr struct {
  double flight_path_rad, altitude_m;
} kParkingTolerance{1.0 * kDeg, 5e3};
constexpr double kCoastBurnLeft = 0.9;  // at most this share of the stage's burn time left: some stays for the burn after the coast

// Nominal start and end times of every phase from the file's masses and durations.
struct Timeline {
  std::vector<double> start, end;
  std::vector<double> burn_left_s;  // at the phase start: the burn time left in its first burning element (0: a coast)
};

Timeline nominal_timeline(const Mission& m) {
  Timeline tl{std::vector<double>(m.phases.size()), std::vector<double>(m.phases.size()), std::vector<double>(m.phases.size(), 0.0)};
  std::vector<double> consumed(m.vehicle.elements.size(), 0.0);
  double t = 0.0;
  for (std::size_t p = 0; p < m.phases.size(); ++p) {
    const auto& ph = m.phases[p];
    double d = ph.duration_s;
    // Throttled elements at their mean throttle (docs/models/throttle.md).
    auto flow = [&](int e) {
      const double share = flight::throttles(m, ph, e) ? flight::throttle_mean(ph.throttle.nodes) : 1.0;
      return m.vehicle.elements[e].engine.mass_flow_kg_s * share;
    };
    auto left_s = [&](int e) {
      const auto& el = m.vehicle.elements[e];
      return (el.propellant_mass_kg(el.structural_mass_kg) - consumed[e]) / flow(e);
    };
    if (ph.duration_kind == mission::DurationKind::burnout) d = left_s(ph.burnout_element);
    if (!ph.burning.empty()) tl.burn_left_s[p] = left_s(ph.burning.front());
    for (int e : ph.burning) consumed[e] += flow(e) * d;
    tl.start[p] = t;
    t += std::max(d, 0.0);
    tl.end[p] = t;
  }
  return tl;
}

// Which phases the two laws steer: pitch-over phases lie before the first gravity turn, upper
// phases after it; `handover` is the last phase before the first steered upper phase.
struct Plan {
  std::vector<int> pitch_over, upper;
  int handover = -1;
  // A coast between upper burns (issue 31: a parking orbit, then a burn to the transfer orbit):
  // `upper` then holds the steered phases before it, `after_coast` the coast and what follows.
  int coast = -1;
  std::vector<int> after_coast;
  std::vector<std::vector<bool>> open;  // node left to the guess (NaN in the file)
};

// The first restart coast after the first upper burn (design/coasts.hpp), for a transfer-orbit
// target (a perigee altitude: the parking orbit's). Circular targets with a coast (flight: auto
// above 1,000 km) keep the one law over the whole flight.
void split_at_coast(const PosedMission& m, Plan& pl) {
  if (pl.upper.empty() || !m.problem.orbit.perigee_altitude_m) return;
  for (int p : restart_coasts(m))
    if (p > pl.upper.front() && pl.coast < 0) pl.coast = p;
  if (pl.coast < 0) return;
  const auto first_after = std::find_if(pl.upper.begin(), pl.upper.end(), [&](int p) { return p >= pl.coast; });
  pl.after_coast.assign(first_after, pl.upper.end());
  pl.upper.erase(first_after, pl.upper.end());
}

Plan plan_of(const PosedMission& m) {
  Plan pl;
  bool after_turn = false;
  for (std::size_t p = 0; p < m.phases.size(); ++p) {
    const auto& st = m.phases[p].steering;
    std::vector<bool> open(st.values.size(), false);
    for (std::size_t j = 0; j < open.size(); ++j) open[j] = std::isnan(st.values[j]);
    pl.open.push_back(open);
    // The turn: a law along the air-relative velocity; the steered phases: laws with an attitude of their own.
    if (flight::with_law(st, [](const auto& law) { return law.zero_alpha; })) after_turn = true;
    if (!flight::with_law(st, [](const auto& law) { return law.commands_attitude; })) continue;
    if (!after_turn) {
      pl.pitch_over.push_back(int(p));
    } else {
      if (pl.upper.empty()) pl.handover = int(p) - 1;
      pl.upper.push_back(int(p));
    }
  }
  split_at_coast(m, pl);
  return pl;
}

// Sets every value left to the guess in `phases` from pitch(t), along `yaw` (each law its own way).
void fill_nodes(Mission& m, const Plan& pl, const Timeline& tl, const std::vector<int>& phases, double yaw,
                const std::function<double(double)>& pitch_at) {
  for (int p : phases) {
    auto& st = m.phases[p].steering;
    flight::with_law(st, [&](const auto& law) { law.fill_guess(st, pl.open[p], tl.start[p], tl.end[p], yaw, pitch_at); });
  }
}

// Linear in time from the vertical to theta_k across the pitch-over phases.
void set_pitch_over(Mission& m, const Plan& pl, const Timeline& tl, double theta_k, double yaw) {
  if (pl.pitch_over.empty()) return;
  const double t0 = tl.start[pl.pitch_over.front()], t1 = std::max(tl.end[pl.pitch_over.back()], t0 + 1e-6);
  fill_nodes(m, pl, tl, pl.pitch_over, yaw, [&](double t) { return kPi / 2 - (t - t0) / (t1 - t0) * (kPi / 2 - theta_k); });
}

// Linear tangent from theta_0 at the hand-over to theta_f at the end of the flight:
// tan(theta) = tan(theta_0) + (tan(theta_f) - tan(theta_0)) tau.
// With a coast, to the end of the burn before it (the parking orbit).
void set_upper(Mission& m, const Plan& pl, const Timeline& tl, double theta_0, double theta_f, double yaw) {
  if (pl.upper.empty()) return;
  const double t_end = pl.coast >= 0 ? tl.end[pl.coast - 1] : tl.end.back();
  const double t0 = tl.start[pl.upper.front()], span = std::max(t_end - t0, 1.0);
  fill_nodes(m, pl, tl, pl.upper, yaw, [&](double t) {
    return std::atan(std::tan(theta_0) + (std::tan(theta_f) - std::tan(theta_0)) * (t - t0) / span);
  });
}

double flight_path_angle(const flight::StateRecord<double>& s) {
  return std::asin(std::clamp(s.r_eci.dot(s.v_eci) / (s.r_eci.norm() * s.v_eci.norm()), -1.0, 1.0));
}

// The root of f(x) = 0 on [lo, hi] with f increasing, to x_tol; nullopt when f does not change
// sign. TOMS 748 (Alefeld, Potra and Shi 1995; Boost.Math): bracketing, so as safe as bisection,
// in a few evaluations where bisection takes 12-16 (each is a flight of the vehicle).
std::optional<double> find_root(const std::function<double(double)>& f, double lo, double hi, double x_tol) {
  const double flo = f(lo), fhi = f(hi);
  if (flo > 0.0 || fhi < 0.0) return std::nullopt;
  if (flo == 0.0) return lo;
  if (fhi == 0.0) return hi;
  std::uintmax_t max_evaluations = 100;
  const auto [a, b] = boost::math::tools::toms748_solve(
      f, lo, hi, flo, fhi, [x_tol](double l, double h) { return h - l <= x_tol; }, max_evaluations,
      boost::math::policies::policy<boost::math::policies::evaluation_error<boost::math::policies::ignore_error>>());
  return 0.5 * (a + b);
}

double target_altitude(const PosedMission& m) {
  const auto& o = m.problem.orbit;
  if (o.altitude_m) return *o.altitude_m;
  if (o.perigee_altitude_m) return *o.perigee_altitude_m;
  if (o.semi_major_axis_m) return *o.semi_major_axis_m - m.earth.equatorial_radius_m;
  return 200e3;
}

}  // namespace

LaunchAzimuth launch_azimuth(const PosedMission& m) {
  const auto& o = m.problem.orbit;
  if (!o.inclination_rad) return {kPi / 2, kPi / 2};
  const double lat = m.launch_site.latitude_rad;
  const double s = std::clamp(std::cos(*o.inclination_rad) / std::cos(lat), -1.0, 1.0);
  double a_inertial = std::asin(s);
  if (m.problem.launch_southward) a_inertial = kPi - a_inertial;
  const double h = o.altitude_m.value_or(200e3);
  const double v_orbit = std::sqrt(m.earth.gm_m3_s2 / (m.earth.equatorial_radius_m + h));
  const double v_site = m.earth.rotation_rad_s * m.earth.equatorial_radius_m * std::cos(lat);
  const double a_rel = std::atan2(v_orbit * std::sin(a_inertial) - v_site, v_orbit * std::cos(a_inertial));
  auto wrap = [](double a) { return a < 0 ? a + 2 * kPi : a; };
  return {wrap(a_inertial), wrap(a_rel)};
}

namespace {

// 1. The pitch-over: the flight up to the hand-over ends at the aimed flight-path angle.
void fit_pitch_over(PosedMission& m, const Plan& pl, const Timeline& tl, const LaunchAzimuth& az, double aim_rad,
                    FirstGuess& g, const flight::SimulationOptions& quick) {
  Mission head = m;
  head.phases.resize(pl.handover + 1);
  auto gamma_excess = [&](double theta_k) {  // increasing in theta_k (a steeper kick flies flatter)
    set_pitch_over(head, pl, tl, theta_k, az.relative_rad);
    const auto f = flight::simulate(head, flight::nominal_inputs(head), quick);
    if (!f.ok()) return -kPi;
    return flight_path_angle(f.final) - aim_rad;
  };
  if (auto th = find_root(gamma_excess, kMinPitchOverEnd, kMaxPitchOverEnd, 1e-3 * kDeg)) {
    g.pitch_over_end_rad = *th;
    g.searched = true;
  } else if (gamma_excess(kMaxPitchOverEnd) < 0.0) {
    // Even the gentlest kick flies flatter than aimed (a slow, heavy stack): take the gentlest.
    g.pitch_over_end_rad = kMaxPitchOverEnd;
    g.searched = true;
    g.note += "the gentlest pitch-over flies flatter than aimed; ";
  } else {
    g.note += "pitch-over search did not bracket the aimed flight-path angle; ";
  }
  // A dynamic-pressure limit: no steeper a kick than the one whose flight meets it.
  if (const auto q_limit = m.problem.max_dynamic_pressure_Pa) {
    auto q_margin = [&](double theta_k) {  // increasing in theta_k (a gentler kick flies higher, thinner air)
      set_pitch_over(head, pl, tl, theta_k, az.relative_rad);
      const auto f = flight::simulate(head, flight::nominal_inputs(head));
      if (!f.ok()) return -1.0;
      double q_max = 0.0;
      for (const auto& smp : f.samples) q_max = std::max(q_max, smp.dynamic_pressure_Pa);
      return *q_limit - q_max;
    };
    if (q_margin(g.pitch_over_end_rad) < 0.0) {
      if (auto th = find_root(q_margin, g.pitch_over_end_rad, kMaxPitchOverEnd, 1e-3 * kDeg)) g.pitch_over_end_rad = *th;
      else g.pitch_over_end_rad = kMaxPitchOverEnd;
      g.note += "pitch-over eased to meet the dynamic-pressure limit; ";
    }
  }
  set_pitch_over(m, pl, tl, g.pitch_over_end_rad, az.relative_rad);
  set_pitch_over(head, pl, tl, g.pitch_over_end_rad, az.relative_rad);
  const auto f = flight::simulate(head, flight::nominal_inputs(head), quick);
  if (f.ok()) g.turn_end_flight_path_rad = flight_path_angle(f.final);
}

// 2. The upper stages: the linear-tangent law whose flight (of `m`: with a coast, the mission up
// to it) ends at the target altitude (theta_0, inner search) flying level (theta_f, outer search),
// so that the guess does not insert falling.
void fit_upper(Mission& m, const Plan& pl, const Timeline& tl, double yaw, FirstGuess& g,
               const flight::SimulationOptions& quick) {
  // The phases before the upper ones are the same in every trial: flown once (flight/checkpoint.hpp).
  flight::FlightCheckpoint before_upper;
  before_upper.phase = pl.upper.front();
  flight::SimulationOptions keep = quick, upper_only = quick;
  keep.save = &before_upper;
  upper_only.resume = &before_upper;
  flight::simulate(m, flight::nominal_inputs(m), keep);
  double final_gamma = 0.0;
  auto fit_altitude = [&](double theta_f) -> std::optional<double> {
    auto altitude_excess = [&](double theta_0) {  // increasing in theta_0
      set_upper(m, pl, tl, theta_0, theta_f, yaw);
      const auto f = flight::simulate(m, flight::nominal_inputs(m), upper_only);
      if (!f.ok()) return -1e9;
      final_gamma = flight_path_angle(f.final);
      return f.final.r_eci.norm() - m.earth.equatorial_radius_m - g.target_altitude_m;
    };
    return find_root(altitude_excess, -30.0 * kDeg, 85.0 * kDeg, 0.01 * kDeg);
  };
  // The highest final pitch that still reaches the altitude: the stand-in when no level end exists.
  std::optional<double> highest_fitted;
  auto gamma_excess = [&](double theta_f) {  // increasing in theta_f
    const auto th0 = fit_altitude(theta_f);
    if (!th0) return theta_f > 0.0 ? 1.0 : -1.0;  // too high a final pitch overshoots the altitude
    if (!highest_fitted || theta_f > *highest_fitted) highest_fitted = theta_f;
    return final_gamma;
  };
  double theta_f = 0.0;
  if (auto tf = find_root(gamma_excess, -20.0 * kDeg, 30.0 * kDeg, 0.02 * kDeg)) theta_f = *tf;
  else g.note += "upper-stage final pitch not bracketed (level insertion), 0 deg taken; ";
  if (!fit_altitude(theta_f) && highest_fitted) {
    theta_f = *highest_fitted;
    g.note += "no level end at the target altitude: the highest final pitch that reaches it; ";
  }
  if (auto th = fit_altitude(theta_f)) {
    g.upper_initial_pitch_rad = *th;
  } else {
    g.note += "upper-stage pitch search did not bracket the target altitude; ";
    g.searched = false;
  }
  g.upper_final_pitch_rad = theta_f;
  set_upper(m, pl, tl, g.upper_initial_pitch_rad, theta_f, yaw);
}

// Heading of the inertial velocity from local north [rad, 0..2 pi).
double heading(const flight::StateRecord<double>& s) {
  const auto b = earth::geocentric_enu_basis(s.r_eci);
  const double a = std::atan2(s.v_eci.dot(b.east), s.v_eci.dot(b.north));
  return a < 0.0 ? a + 2 * kPi : a;
}

// 2'. With a restart coast (design/coasts.hpp; docs/first-guess.md, "Parking orbit, coast and
// second burn"): the upper stages fly to a parking orbit at the target altitude, level, the burn
// before the coast lasting until the speed is circular there. That burn's free duration starts at
// kCoastBurnLeft of the stage's burn time left (the direct ascent's fit, which reaches the
// altitude) and is shortened to the circular speed, the pitch law refitted in turn. The coast and
// the burns after it thrust horizontally along the velocity the coast ends with; the plane change
// is left to the optimizer. False when the parking orbit is not reached (level within
// kParkingTolerance): the caller tries the next, flatter hand-over aim.
bool fit_upper_with_coast(PosedMission& m, const Plan& pl, Timeline& tl, double yaw, FirstGuess& g,
                          const flight::SimulationOptions& quick) {
  const int burn = pl.coast - 1;
  const bool free = m.phases[burn].duration_kind == mission::DurationKind::free;
  Mission head = m;
  head.phases.resize(pl.coast);
  auto set_duration = [&](double d) {
    m.phases[burn].duration_s = head.phases[burn].duration_s = d;
    tl = nominal_timeline(m);
  };
  auto speed_excess = [&](double d) {  // increasing in d: the longer burn flies faster
    head.phases[burn].duration_s = d;
    const auto f = flight::simulate(head, flight::nominal_inputs(head), quick);
    if (!f.ok()) return -1e4;
    return f.final.v_eci.norm() - std::sqrt(m.earth.gm_m3_s2 / f.final.r_eci.norm());
  };
  // Start long (the direct ascent's fit, which reaches the altitude), then shorten to the circular speed.
  if (free) set_duration(kCoastBurnLeft * tl.burn_left_s[burn]);
  for (int pass = 0; pass < kCoastGuessPasses && free; ++pass) {
    fit_upper(head, pl, tl, yaw, g, quick);
    const double d_now = m.phases[burn].duration_s;
    if (auto d = find_root(speed_excess, kCoastBurnShortest * d_now, kCoastBurnLeft * tl.burn_left_s[burn], 0.1)) {
      set_duration(*d);
    } else {
      head.phases[burn].duration_s = d_now;
      g.note += "no duration of the burn before the coast reaches the circular speed; ";
      break;
    }
  }
  fit_upper(head, pl, tl, yaw, g, quick);
  for (int p : pl.upper) m.phases[p].steering = head.phases[p].steering;
  const auto parked = flight::simulate(head, flight::nominal_inputs(head), quick);
  const bool ok = parked.ok() && std::abs(flight_path_angle(parked.final)) < kParkingTolerance.flight_path_rad &&
                  std::abs(parked.final.r_eci.norm() - m.earth.equatorial_radius_m - g.target_altitude_m) < kParkingTolerance.altitude_m;
  // The coast's own nodes fly too (no thrust, but a NaN attitude would spoil the state): first at
  // the parking orbit's heading, then every node after the coast at the heading the coast ends with.
  if (parked.ok()) fill_nodes(m, pl, tl, pl.after_coast, heading(parked.final), [](double) { return 0.0; });
  Mission through = m;
  through.phases.resize(pl.coast + 1);
  const auto f = flight::simulate(through, flight::nominal_inputs(through), quick);
  if (!f.ok()) {
    g.note += "the guessed flight does not complete the coast; ";
    return false;
  }
  fill_nodes(m, pl, tl, pl.after_coast, heading(f.final), [](double) { return 0.0; });
  return ok;
}

}  // namespace

FirstGuess fill_initial_steering(PosedMission& m) {
  FirstGuess g;
  const Plan pl = plan_of(m);
  for (const auto& o : pl.open)
    for (bool b : o) g.filled = g.filled || b;
  if (!g.filled) return g;
  const LaunchAzimuth az = launch_azimuth(m);
  Timeline tl = nominal_timeline(m);
  // The fixed rule first: it stands wherever a search cannot bracket its target.
  g.pitch_over_end_rad = kFallbackPitchOverEnd;
  g.upper_initial_pitch_rad = kFallbackUpperStart;
  g.target_altitude_m = target_altitude(m);
  set_pitch_over(m, pl, tl, g.pitch_over_end_rad, az.relative_rad);
  set_upper(m, pl, tl, g.upper_initial_pitch_rad, 0.0, az.inertial_rad);
  flight::SimulationOptions quick;
  quick.record_samples = false;
  // The aims of the hand-over flight-path angle, tried in turn until the upper-stage law can end
  // the flight at the target altitude (a first stage that gives most of the speed must hand over flatter).
  for (double aim_deg : kTurnEndFlightPathAimsDeg) {
    const double aim_rad = aim_deg * kDeg;
    g.turn_end_aim_rad = aim_rad;
    g.note.clear();
    g.searched = false;
    bool upper_ok = true;
    if (!pl.pitch_over.empty() && pl.handover >= 0) fit_pitch_over(m, pl, tl, az, aim_rad, g, quick);
    if (!pl.upper.empty()) {
      if (pl.coast >= 0) upper_ok = fit_upper_with_coast(m, pl, tl, az.inertial_rad, g, quick);
      else fit_upper(m, pl, tl, az.inertial_rad, g, quick);
    }
    if (upper_ok) break;
  }
  const auto f = flight::simulate(m, flight::nominal_inputs(m), quick);
  if (f.ok()) g.final_altitude_m = f.final.r_eci.norm() - m.earth.equatorial_radius_m;
  return g;
}

}  // namespace liftoff::design
