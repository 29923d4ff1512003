#include "liftoff/outputs/engineering_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "liftoff/atmosphere/atmosphere.hpp"
#include "liftoff/earth/constants.hpp"
#include "liftoff/earth/frames.hpp"
#include "liftoff/flight/simulate.hpp"
#include "liftoff/flight/throttle.hpp"
#include "liftoff/mission/mission.hpp"

namespace liftoff::outputs {
namespace {

constexpr double kDeg = constants::deg;
constexpr double kG0 = constants::g0_m_s2;

// Screening ranges (display units) and where each comes from (docs/models/engineering-checks.md).
constexpr double kMinLiftoffThrustToWeight = 1.15;  // issue 11; flown low-T/W launchers lift off at 1.13-1.2
constexpr double kMaxAxialAcceleration_g = 6.0;     // Falcon User's Guide (2021) Fig. 4-1: axial design load +6 g
constexpr double kMaxAttitudeStep_deg = 1.0;        // issue 11: a guidance reviewer's step limit
constexpr double kMaxAttitudeRate_deg_s = 5.0;      // our screening value (pitch rates of flown ascents are ~1 deg/s)
constexpr double kMaxDynamicPressure_kPa = 60.0;    // our screening value, above the range of flown launchers
constexpr double kMaxQAlpha_kPa_deg = 100.0;        // our screening value (no published limit in our references)
constexpr double kMaxFairingHeatFlux_W_m2 = 1135.0; // Falcon User's Guide section 4.3.9 (reference README sec. 10)

// A value on its range's end to within this relative margin is not flagged: an active mission limit
// holds to the optimizer's constraint tolerance (Case I at 5 g: 5 g + 2e-6 %), not to the last digit.
constexpr double kFlagMargin = 1e-5;

EngineeringCheck make(std::string name, double value, std::string unit, double time_s, std::optional<double> lo,
                      std::optional<double> hi, std::string basis) {
  EngineeringCheck c{std::move(name), value, std::move(unit), time_s, lo, hi, false, std::move(basis)};
  c.flagged = (lo && value < *lo - kFlagMargin * std::abs(*lo)) || (hi && value > *hi + kFlagMargin * std::abs(*hi));
  return c;
}

// The upper limit of a check: the mission's own when it sets one, else the screening value.
std::pair<double, std::string> limit_of(const std::optional<double>& mission_si, double si_to_display,
                                        double screening, const char* screening_basis) {
  if (mission_si) return {*mission_si * si_to_display, "the mission's limit"};
  return {screening, screening_basis};
}

}  // namespace

AttitudeExtremes attitude_extremes(const std::vector<flight::StepSample<double>>& samples) {
  AttitudeExtremes e;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const auto& a = samples[i - 1];
    const auto& b = samples[i];
    if (a.thrust_N <= 0.0 || b.thrust_N <= 0.0) continue;
    const double angle = attitude_angle_rad(a.pitch_rad, a.yaw_rad, b.pitch_rad, b.yaw_rad);
    const double dt = b.time_s - a.time_s;
    if (a.phase != b.phase && dt < 1e-6) {
      if (angle > e.step_rad) e.step_rad = angle, e.step_time_s = b.time_s;
    } else if (a.phase == b.phase && dt > 1e-6) {
      if (angle / dt > e.rate_rad_s) e.rate_rad_s = angle / dt, e.rate_time_s = b.time_s;
    }
  }
  return e;
}

double attitude_angle_rad(double p1, double y1, double p2, double y2) {
  const double c = std::sin(p1) * std::sin(p2) + std::cos(p1) * std::cos(p2) * std::cos(y1 - y2);
  // acos loses precision near 0: use the chord of the two unit vectors instead.
  const double chord = std::sqrt(std::max(0.0, 2.0 - 2.0 * c));
  return 2.0 * std::asin(std::min(1.0, 0.5 * chord));
}

namespace {

using Samples = std::vector<flight::StepSample<double>>;

// Thrust-to-weight at lift-off and at the ignition of every element that starts burning later.
void add_thrust_to_weight(std::vector<EngineeringCheck>& out, const Samples& samples, const flight::FlightResult<double>& f, const Mission& m) {
  std::vector<bool> lit(m.vehicle.elements.size(), false);
  for (std::size_t p = 0; p < m.phases.size() && p < f.phases.size(); ++p) {
    std::vector<std::string> new_names;
    for (int e : m.phases[p].burning)
      if (!lit[e]) lit[e] = true, new_names.push_back(m.vehicle.elements[e].name);
    if (new_names.empty()) continue;
    const auto first = std::find_if(samples.begin(), samples.end(), [&](const auto& s) { return s.phase == int(p); });
    if (first == samples.end()) continue;
    const double tw = first->thrust_N / (first->mass_kg * kG0);
    if (first->time_s < 1e-9) {
      out.push_back(make("lift-off thrust-to-weight", tw, "-", 0.0, kMinLiftoffThrustToWeight, std::nullopt,
                         "lift-off T/W of flown launchers is 1.13-1.6; below 1.15 the vehicle clears the tower slowly"));
    } else {
      std::string names;
      for (const auto& n : new_names) names += (names.empty() ? "" : ", ") + n;
      out.push_back(make(fmt::format("thrust-to-weight at ignition of {}", names), tw, "-", first->time_s,
                         kMinUpperThrustToWeight, std::nullopt, "our screening value: below 0.3 gravity losses dominate"));
    }
  }
}

// Path maxima: dynamic pressure, q-alpha, axial acceleration.
void add_path_maxima(std::vector<EngineeringCheck>& out, const Samples& samples, const DeclaredLimits& spec) {
  const auto by = [&](auto key) {
    return *std::max_element(samples.begin(), samples.end(), [&](const auto& a, const auto& b) { return key(a) < key(b); });
  };
  {
    const auto& s = by([](const auto& x) { return x.dynamic_pressure_Pa; });
    const auto [hi, basis] = limit_of(spec.max_dynamic_pressure_Pa, 1e-3, kMaxDynamicPressure_kPa,
                                      "our screening value: flown launchers stay below about 60 kPa");
    out.push_back(make("max dynamic pressure", s.dynamic_pressure_Pa / 1e3, "kPa", s.time_s, std::nullopt, hi, basis));
  }
  {
    const auto qa = [](const auto& x) { return x.dynamic_pressure_Pa * std::abs(x.alpha_rad); };
    const auto& s = by(qa);
    const auto [hi, basis] = limit_of(spec.max_q_alpha_Pa_rad, 1e-3 / kDeg, kMaxQAlpha_kPa_deg,
                                      "our screening value (no published structural limit in our references)");
    out.push_back(make("max q-alpha", qa(s) / 1e3 / kDeg, "kPa deg", s.time_s, std::nullopt, hi, basis));
  }
  {
    const auto& s = by([](const auto& x) { return x.axial_acceleration_m_s2; });
    const auto [hi, basis] = limit_of(spec.max_axial_acceleration_m_s2, 1.0 / kG0, kMaxAxialAcceleration_g,
                                      "Falcon User's Guide (2021), Fig. 4-1: axial design load factor +6 g");
    out.push_back(make("max axial acceleration", s.axial_acceleration_m_s2 / kG0, "g", s.time_s, std::nullopt, hi, basis));
  }
}

// The attitude steps and rates.
void add_attitude(std::vector<EngineeringCheck>& out, const Samples& samples, const DeclaredLimits& spec) {
  // Attitude: the largest step where one phase hands over to the next (same instant, same place),
  // and the largest rate between consecutive samples of one phase. Coasting samples (no thrust)
  // do not count: the attitude of an unpowered vehicle steers nothing.
  const AttitudeExtremes att = attitude_extremes(samples);
  const double step = att.step_rad, step_t = att.step_time_s, rate = att.rate_rad_s, rate_t = att.rate_time_s;
  out.push_back(make("largest attitude step at a phase boundary", step / kDeg, "deg", step_t, std::nullopt,
                     kMaxAttitudeStep_deg, "a thrust-direction jump above 1 deg is not flyable"));
  {
    const auto [hi, basis] = limit_of(spec.max_attitude_rate_rad_s, 1.0 / kDeg, kMaxAttitudeRate_deg_s,
                                      "our screening value (flown ascents pitch at about 1 deg/s)");
    out.push_back(make("largest attitude rate", rate / kDeg, "deg/s", rate_t, std::nullopt, hi, basis));
  }
}

// The throttle range flown in every phase with throttle nodes, against the engines' range.
void add_throttle_ranges(std::vector<EngineeringCheck>& out, const Samples& samples, const Mission& m) {
  for (std::size_t p = 0; p < m.phases.size(); ++p) {
    if (!m.phases[p].throttle.given()) continue;
    const vehicle::ThrottleRange r = flight::phase_throttle_range(m, m.phases[p]);
    const flight::StepSample<double>* lo = nullptr;
    const flight::StepSample<double>* hi = nullptr;
    for (const auto& s : samples) {
      if (s.phase != int(p)) continue;
      if (!lo || s.throttle < lo->throttle) lo = &s;
      if (!hi || s.throttle > hi->throttle) hi = &s;
    }
    if (!lo) continue;
    const char* basis = "the engines' throttle range (vehicle ... throttle)";
    out.push_back(make(fmt::format("lowest throttle in {}", m.phases[p].name), lo->throttle, "-", lo->time_s, r.min, r.max, basis));
    out.push_back(make(fmt::format("highest throttle in {}", m.phases[p].name), hi->throttle, "-", hi->time_s, r.min, r.max, basis));
  }
}

// Free-molecular heat flux 0.5 rho v^3 at fairing jettison (v relative to the air).
void add_fairing_heat_flux(std::vector<EngineeringCheck>& out, const flight::FlightResult<double>& f, const Mission& m, const DeclaredLimits& spec) {
  for (const auto& ev : f.events) {
    if (!ev.is_fairing) continue;
    const auto& s = ev.state;
    const auto geo = earth::geodetic_from_ecef(earth::ecef_from_eci(s.r_eci, s.time_s, m.earth), m.earth);
    const auto atm = atmosphere::make_atmosphere(m.atmosphere_settings);
    const double rho = atmosphere::evaluate(atm, geo.altitude_m).density_kg_m3;
    const double v_rel = earth::relative_velocity_eci(s.r_eci, s.v_eci, m.earth).norm();
    const auto [hi, basis] = limit_of(spec.max_fairing_heat_flux_W_m2, 1.0, kMaxFairingHeatFlux_W_m2,
                                      "Falcon User's Guide section 4.3.9: nominal jettison at 1135 W/m^2");
    out.push_back(make("heat flux at fairing jettison", 0.5 * rho * v_rel * v_rel * v_rel, "W/m^2", s.time_s,
                       std::nullopt, hi, basis));
  }
}

}  // namespace

std::vector<EngineeringCheck> engineering_checks(const flight::FlightResult<double>& f, const Mission& m,
                                                 const DeclaredLimits& spec) {
  std::vector<EngineeringCheck> out;
  // A flight that hit the ground ends with samples below it, where the air is the model's
  // extrapolation: their q, q-alpha and g describe no point of a flight (issue 23). Left out.
  std::vector<flight::StepSample<double>> above;
  if (f.status == flight::FlightStatus::ground_impact) {
    above = f.samples;
    while (!above.empty() && above.back().altitude_m < flight::ground_altitude_m(m)) above.pop_back();
  }
  const auto& samples = f.status == flight::FlightStatus::ground_impact ? above : f.samples;
  if (samples.empty()) return out;

  add_thrust_to_weight(out, samples, f, m);
  add_path_maxima(out, samples, spec);
  add_attitude(out, samples, spec);
  add_throttle_ranges(out, samples, m);
  add_fairing_heat_flux(out, f, m, spec);
  return out;
}

}  // namespace liftoff::outputs
