#include "liftoff/flight/simulate.hpp"

#include <fmt/format.h>

#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <type_traits>

#include "liftoff/flight/checkpoint.hpp"
#include "liftoff/flight/dynamics.hpp"
#include "liftoff/flight/segment_pool.hpp"
#include "liftoff/flight/sized_engines.hpp"
#include "liftoff/flight/vehicle_state.hpp"
#include "liftoff/mission/mission.hpp"

// The flight-simulation module of the paper (Sec. 2.2, eqs. 9-20): simulate_into is a loop over the
// phases from a VehicleState; each phase builds its context (phase_setup), is integrated by one of
// the methods (fly_rk4 / fly_adaptive / the two multiple-shooting paths), checked against the one
// ground-contact rule (in_ground_contact), closed (finish_phase) and its events applied (apply_events).
namespace liftoff::flight {
namespace {

// Which element a phase books its delta-v and losses to: its first burning stage,
// else its first burning element, else (coast) the lowest stage still attached.
int stage_of_record(const Mission& m, const Phase& p, const std::vector<bool>& attached) {
  for (int e : p.burning)
    if (m.vehicle.elements[e].kind == vehicle::ElementKind::stage) return e;
  if (!p.burning.empty()) return p.burning.front();
  for (std::size_t e = 0; e < attached.size(); ++e)
    if (attached[e] && m.vehicle.elements[e].kind == vehicle::ElementKind::stage)
      return static_cast<int>(e);
  return -1;
}

// Seconds until an element burns out with `consumed` of its m_p burnt (per unit); with a
// thrust profile through its normalised time (docs/models/thrust-profile.md).
template <class T>
T burnout_duration(const vehicle::Element& el, const T& m_p, const T& consumed, const T& mdot) {
  if (!el.thrust_profile) return (m_p - consumed) / mdot;
  return (1.0 - el.thrust_profile->time_at(T(consumed / m_p))) * m_p / mdot;
}

// Propellant one unit burns in tau seconds from `consumed`.
template <class T>
T burnt_in(const vehicle::Element& el, const T& m_p, const T& consumed, const T& mdot, const T& tau) {
  if (!el.thrust_profile) return mdot * tau;
  const auto& pf = *el.thrust_profile;
  const T b0 = consumed / m_p;
  return m_p * (pf.burnt_at(T(pf.time_at(b0) + mdot / m_p * tau)) - b0);
}

template <class T>
StateRecord<T> record(const T& t, const State<T>& y, const T& m) {
  StateRecord<T> s;
  s.time_s = t;
  s.r_eci = y.template segment<3>(0);
  s.v_eci = y.template segment<3>(3);
  s.mass_kg = m;
  s.losses = {y(6), y(7), y(8), y(9)};
  return s;
}

// The vehicle stands on the pad until this time after lift-off: no ground contact before it [s].
constexpr double kPadClearance_s = 1.0;

// The one ground-contact rule: more than kPadClearance_s after lift-off, a state whose geodetic
// altitude is below ground_altitude_m (flight::ground_altitude_m) is on the ground; the flight ends
// there, with that state. Every integration method and the phase end ask this function. The altitude
// is the sample's when one is filled; a flight that keeps no samples (the first guess's searches)
// asks for the height only near the ground, which is at least |r| - a (the ellipsoid lies within the
// sphere of radius a); the height it then computes is the one the dynamics would have put into the
// sample (same function, same position).
template <class T>
bool in_ground_contact(const PhaseContext<T>& c, const T& tau, const State<T>& y, const StepSample<T>* sample,
                       double ground_altitude_m) {
  if (!(value_of(c.start_time_s + tau) > kPadClearance_s)) return false;
  if (sample) return value_of(sample->altitude_m) < ground_altitude_m;
  const Vec3d r(value_of(y(0)), value_of(y(1)), value_of(y(2)));
  if (r.norm() - c.earth->equatorial_radius_m >= ground_altitude_m + 1.0) return false;
  return earth::geodetic_altitude(r, *c.earth) < ground_altitude_m;
}

// Steps [first, last) of a phase of `steps` equal steps. The samples are appended to `samples`,
// or with `slots` written to slots[0 .. last - first) (pre-sized: segments flown concurrently).
// Returns the state at a ground contact (the flight stops there), else nothing.
template <class T>
std::optional<StateRecord<T>> fly_rk4(const PhaseContext<T>& c, State<T>& y, int steps, int first, int last,
                                      int phase_index, std::vector<StepSample<T>>* samples,
                                      double ground_altitude_m, StepSample<T>* slots = nullptr) {
  const T h = c.duration_s / double(steps);
  State<T> k1, k2, k3, k4, yt;
  StepSample<T> s;
  StepSample<T>* const sample = slots || samples ? &s : nullptr;
  for (int i = first; i < last; ++i) {
    const T tau = h * double(i);
    phase_dynamics(c, tau, y, k1, sample);
    if (slots) {
      s.phase = phase_index;
      slots[i - first] = s;
    } else if (samples) {
      s.phase = phase_index;
      samples->push_back(s);
    }
    if (in_ground_contact(c, tau, y, sample, ground_altitude_m))
      return record(T(c.start_time_s + tau), y, mass_at(c, tau));
    yt = y + (0.5 * h) * k1;
    phase_dynamics(c, T(tau + 0.5 * h), yt, k2, static_cast<StepSample<T>*>(nullptr));
    yt = y + (0.5 * h) * k2;
    phase_dynamics(c, T(tau + 0.5 * h), yt, k3, static_cast<StepSample<T>*>(nullptr));
    yt = y + h * k3;
    phase_dynamics(c, T(tau + h), yt, k4, static_cast<StepSample<T>*>(nullptr));
    y += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return std::nullopt;
}

// Output intervals of an adaptive phase: samples at their starts, the phase end by the caller.
int adaptive_output_count(double duration_s, double output_step_s) {
  return std::max(1, static_cast<int>(std::ceil(duration_s / output_step_s)));
}

// Accuracy reference: adaptive Dormand-Prince 5(4) with dense output (Boost.Odeint).
std::optional<StateRecord<double>> fly_adaptive(const PhaseContext<double>& c, State<double>& y, int phase_index,
                                                const SimulationOptions& o, std::vector<StepSample<double>>* samples,
                                                double ground_altitude_m) {
  using namespace boost::numeric::odeint;
  using Arr = std::array<double, 10>;
  Arr x;
  for (int i = 0; i < 10; ++i) x[i] = y(i);
  auto rhs = [&](const Arr& xa, Arr& dxa, double tau) {
    State<double> ys, dys;
    for (int i = 0; i < 10; ++i) ys(i) = xa[i];
    phase_dynamics(c, tau, ys, dys, static_cast<StepSample<double>*>(nullptr));
    for (int i = 0; i < 10; ++i) dxa[i] = dys(i);
  };
  std::vector<double> times;
  const int n = adaptive_output_count(c.duration_s, o.output_step_s);
  for (int i = 0; i <= n; ++i) times.push_back(c.duration_s * i / n);
  auto stepper = make_dense_output(o.absolute_tolerance, o.relative_tolerance,
                                   runge_kutta_dopri5<Arr>());
  std::optional<StateRecord<double>> contact;
  auto observer = [&](const Arr& xa, double tau) {
    if (contact || tau >= c.duration_s) return;  // the phase end is sampled by the caller
    State<double> ys, dys;
    for (int i = 0; i < 10; ++i) ys(i) = xa[i];
    StepSample<double> s;
    phase_dynamics(c, tau, ys, dys, &s);
    s.phase = phase_index;
    if (samples) samples->push_back(s);
    if (in_ground_contact(c, tau, ys, &s, ground_altitude_m)) contact = record(s.time_s, ys, s.mass_kg);
  };
  integrate_times(stepper, rhs, x, times.begin(), times.end(), c.duration_s / n / 4.0, observer);
  for (int i = 0; i < 10; ++i) y(i) = x[i];
  return contact;
}

// Where and when a flight hit the ground, in words (issue 23: a crashed flight says where and
// why it came down, the diagnosis does not report figures from below the ground).
template <class T>
std::string ground_impact_message(const std::string& phase, const StateRecord<T>& at, const earth::EarthModel& earth) {
  const Vec3d r(value_of(at.r_eci(0)), value_of(at.r_eci(1)), value_of(at.r_eci(2)));
  const Vec3d v(value_of(at.v_eci(0)), value_of(at.v_eci(1)), value_of(at.v_eci(2)));
  const double t = value_of(at.time_s);
  const auto g = earth::geodetic_from_ecef(earth::ecef_from_eci(r, t, earth), earth);
  const Vec3d up = r / r.norm();
  const double climb = earth::relative_velocity_eci(r, v, earth).dot(up);
  return fmt::format("the vehicle hit the ground during phase '{}' at T+{:.1f} s ({:.2f} deg N, {:.2f} deg E, sinking at {:.0f} m/s)",
                     phase, t, g.latitude_rad / constants::deg, g.longitude_rad / constants::deg, std::max(0.0, -climb));
}

// A flight that met the ground: it ends at the contact state `at`, with the message saying where.
template <class T>
void end_on_ground(FlightResult<T>& res, const std::string& phase, const StateRecord<T>& at, const earth::EarthModel& earth) {
  res.status = FlightStatus::ground_impact;
  res.final = at;
  res.message = ground_impact_message(phase, at, earth);
}

}  // namespace

std::vector<double> phase_durations(const Mission& m, const FlightInputs<double>& in) {
  std::vector<double> durations;
  std::vector<double> consumed(m.vehicle.elements.size(), 0.0);
  const auto engines = sized_engines(m, in.structural_mass_kg, in.payload_mass_kg, 0);
  for (std::size_t p = 0; p < m.phases.size(); ++p) {
    const Phase& ph = m.phases[p];
    double duration = in.duration_s[p];
    // A throttled element burns at its mean flow over the phase (flight/throttle.hpp).
    const double mean = ph.throttle.given() ? throttle_mean(throttle_nodes(m, in.throttle, p, 0)) : 1.0;
    auto flow = [&](int e) { return engines[e].mass_flow_kg_s * (throttles(m, ph, e) ? mean : 1.0); };
    if (ph.duration_kind == DurationKind::burnout) {
      const int e = ph.burnout_element;
      const auto& el = m.vehicle.elements[e];
      duration = burnout_duration(el, el.propellant_mass_kg(in.structural_mass_kg[e]), consumed[e], flow(e));
    }
    for (int e : ph.burning) {
      const auto& el = m.vehicle.elements[e];
      consumed[e] += burnt_in(el, el.propellant_mass_kg(in.structural_mass_kg[e]), consumed[e], flow(e), duration);
    }
    durations.push_back(duration);
  }
  return durations;
}

std::vector<int> resolve_step_counts(const Mission& m, const FlightInputs<double>& in) {
  std::vector<int> counts;
  const std::vector<double> durations = phase_durations(m, in);
  bool first_stage_attached = true;  // the atmospheric bound applies while stage 1 flies
  for (std::size_t p = 0; p < m.phases.size(); ++p) {
    const Phase& ph = m.phases[p];
    const double duration = durations[p];
    const double max_step = first_stage_attached ? m.integration.max_step_atmosphere_s
                                                 : m.integration.max_step_vacuum_s;
    int n = ph.steps > 0 ? ph.steps : static_cast<int>(std::ceil(std::max(duration, 1e-3) / max_step));
    // Steps align with steering nodes, so no RK4 step straddles a kink of the profile.
    const int multiple = with_law(ph.steering, [&](const auto& law) { return law.step_multiple(ph.steering); });
    // ... and with throttle nodes (docs/models/throttle.md)
    const int q = ph.throttle.intervals() > 0 ? std::lcm(multiple, ph.throttle.intervals()) : multiple;
    n = ((n + q - 1) / q) * q;
    counts.push_back(std::max(n, 1));
    for (const Event& ev : ph.events)
      if (ev.kind == EventKind::separate && ev.element == 0) first_stage_attached = false;
  }
  return counts;
}

// Gives every AD input the same derivative size (see constant() in scalar.hpp).
template <class T>
FlightInputs<T> coherent(const FlightInputs<T>& raw, int& nd) {
  nd = derivative_count(raw.payload_mass_kg);
  auto scan = [&](const std::vector<T>& v) { for (const T& x : v) nd = std::max(nd, derivative_count(x)); };
  scan(raw.structural_mass_kg);
  scan(raw.duration_s);
  for (const auto& p : raw.steering) scan(p);
  for (const auto& p : raw.throttle) scan(p);
  FlightInputs<T> in = raw;
  if constexpr (!std::is_same_v<T, double>) {
    auto fix = [&](T& x) { if (derivative_count(x) != nd) x = constant<T>(0.0, nd) + x; };
    fix(in.payload_mass_kg);
    for (T& x : in.structural_mass_kg) fix(x);
    for (T& x : in.duration_s) fix(x);
    for (auto& p : in.steering) for (T& x : p) fix(x);
    for (auto& p : in.throttle) for (T& x : p) fix(x);
  }
  return in;
}

// Empties a result but keeps the capacity of its vectors (no allocation when flown again).
template <class T>
void reset(FlightResult<T>& res) {
  res.status = FlightStatus::completed;
  res.message.clear();
  res.phases.clear();
  res.events.clear();
  res.samples.clear();
  auto& sg = res.segments;
  sg.end_r_eci.clear();
  sg.end_v_eci.clear();
  sg.sample_segment.clear();
  sg.event_segment.clear();
  sg.angles.clear();
  sg.starts.clear();
  sg.reached = 0;
}

namespace {

// What stays the same during one flight: the mission, the inputs (coherent), the engines, the
// step counts, the multiple-shooting plan, and the result being filled.
template <class T>
struct Flight {
  Flight(FlightResult<T>& result, const Mission& mission, const FlightInputs<T>& raw, const SimulationOptions& options)
      : m(mission), o(options), res(result), in(coherent(raw, nd)),
        atm(atmosphere::make_atmosphere(mission.atmosphere_settings)),
        engines(sized_engines(mission, in.structural_mass_kg, in.payload_mass_kg, nd)),  // issue 11
        plan(options.shooting), replace(plan && plan->starts),
        // A trial segment with a given start state may dip below the ground.
        ground_altitude_m(replace ? -std::numeric_limits<double>::infinity() : flight::ground_altitude_m(mission)) {}
  const Mission& m;
  const SimulationOptions& o;
  FlightResult<T>& res;
  int nd = 0;                 // derivative vector size (AD)
  FlightInputs<T> in;
  atmosphere::Atmosphere atm;
  std::vector<mission::SizedEngine<T>> engines;
  std::vector<int> steps;     // RK4 steps per phase (fixed by the values of the inputs)
  const ShootingPlan* plan;   // multiple shooting (see ShootingPlan), else null
  bool replace;               // the plan gives the start states of its segments
  double ground_altitude_m;
  int segment = 0;            // multiple shooting: the segment being flown
  PhaseContext<T> previous;   // the context of the previous phase
  std::vector<StepSample<T>>* samples() { return o.record_samples ? &res.samples : nullptr; }
};

// The step counts from the values of the inputs, and room for every sample at once (one per step, one
// per phase end): grown phase by phase, the vector reallocated during a problem's first flight and
// touched every page of each larger copy (an AD sample is about 9 kB; a first touch costs about 12 us
// on the reference VM: docs/architecture.md, "Whole-process speed, session 6"). An emptied result
// keeps its capacity.
template <class T>
void size_flight(Flight<T>& f) {
  const std::size_t ne = f.m.vehicle.elements.size();
  FlightInputs<double> in_value;
  in_value.structural_mass_kg.resize(ne);
  for (std::size_t e = 0; e < ne; ++e) in_value.structural_mass_kg[e] = value_of(f.in.structural_mass_kg[e]);
  in_value.payload_mass_kg = value_of(f.in.payload_mass_kg);
  for (const T& d : f.in.duration_s) in_value.duration_s.push_back(value_of(d));
  for (const auto& k : f.in.throttle) {
    in_value.throttle.emplace_back();
    for (const T& x : k) in_value.throttle.back().push_back(value_of(x));
  }
  f.steps = resolve_step_counts(f.m, in_value);
  if (f.o.record_samples && !f.o.adaptive)
    f.res.samples.reserve(std::accumulate(f.steps.begin(), f.steps.end(), std::size_t(0)) + f.steps.size());
  if constexpr (std::is_same_v<T, double>) {  // the adaptive flight: its output times (fly_adaptive) and phase ends
    if (f.o.record_samples && f.o.adaptive) {
      std::size_t n = 0;
      for (double d : phase_durations(f.m, in_value)) n += adaptive_output_count(d, f.o.output_step_s) + 1;
      f.res.samples.reserve(n);
    }
  }
}

// The vehicle on the pad, turning with the Earth (ECI = ECEF at t = 0), everything attached; records
// the lift-off mass, the initial state and the sized mass flows.
template <class T>
VehicleState<T> initial_state(Flight<T>& f) {
  const Mission& m = f.m;
  const int nd = f.nd;
  const earth::Geodetic<double> site{m.launch_site.latitude_rad, m.launch_site.longitude_rad,
                                     m.launch_site.altitude_m};
  const Vec3d r0 = earth::ecef_from_geodetic(site, m.earth);
  const Vec3d v0(-m.earth.rotation_rad_s * r0.y(), m.earth.rotation_rad_s * r0.x(), 0.0);
  VehicleState<T> s;
  // Every accumulated quantity starts with the full derivative size (see scalar.hpp).
  for (int i = 0; i < 3; ++i) {
    s.y(i) = constant<T>(r0(i), nd);
    s.y(3 + i) = constant<T>(v0(i), nd);
  }
  for (int i = 6; i < 10; ++i) s.y(i) = constant<T>(0.0, nd);
  const std::size_t ne = m.vehicle.elements.size();
  s.attached.assign(ne, true);
  s.consumed_kg.assign(ne, constant<T>(0.0, nd));
  s.fairing_attached = m.vehicle.fairing.has_value();
  for (const auto& e : f.engines) f.res.mass_flow_kg_s.push_back(e.mass_flow_kg_s);
  s.mass_kg = constant<T>(s.fairing_attached ? m.vehicle.fairing->mass_kg : 0.0, nd) + f.in.payload_mass_kg;
  const auto& elements = m.vehicle.elements;
  for (std::size_t e = 0; e < ne; ++e)
    s.mass_kg += double(elements[e].count) * (f.in.structural_mass_kg[e] + elements[e].propellant_mass_kg(f.in.structural_mass_kg[e]) +
                                              f.engines[e].engine_mass_delta_kg);
  f.res.liftoff_mass_kg = s.mass_kg;
  s.time_s = constant<T>(0.0, nd);
  f.res.initial = record(s.time_s, s.y, s.mass_kg);
  if (f.plan) {
    f.res.segments.starts.push_back(Eigen::Matrix<double, 6, 1>::Zero());  // index 0 unused
    f.res.segments.reached = 1;
    f.res.segments.angles.assign(f.plan->segments.size(), {});
  }
  return s;
}

// A given value seeded into derivative `slot` with derivative `scale` (AD; -1: none).
template <class T>
T seeded(double value, int slot, double scale, int nd) {
  if constexpr (std::is_same_v<T, double>) return value;
  else {
    T a = constant<T>(value, nd);
    if (slot >= 0 && slot < nd) a.derivatives()(slot) = scale;
    return a;
  }
}

// The given start state of segment k into y(0..5), seeded into the plan's state slots.
template <class T>
void seed_start_state(const Flight<T>& f, std::size_t k, State<T>& y) {
  const auto& x = (*f.plan->starts)[k];
  for (int i = 0; i < 6; ++i)
    y(i) = seeded<T>(x(i), f.plan->state_slot < 0 ? -1 : f.plan->state_slot + i, (*f.plan->start_scales)[i], f.nd);
}

// Start segment k: report the end of segment k-1, then start from the given state (or record it).
template <class T>
void begin_segment(Flight<T>& f, int k, State<T>& y) {
  f.res.segments.end_r_eci.push_back(y.template segment<3>(0));
  f.res.segments.end_v_eci.push_back(y.template segment<3>(3));
  f.segment = k;
  if (f.replace) {
    seed_start_state(f, std::size_t(k), y);
    for (int i = 6; i < 10; ++i) y(i) = constant<T>(value_of(y(i)), f.nd);  // losses: not shot
  } else {
    Eigen::Matrix<double, 6, 1> x;
    for (int i = 0; i < 6; ++i) x(i) = value_of(y(i));
    f.res.segments.starts.push_back(x);
  }
  f.res.segments.reached = k + 1;
}

// Resume from a kept state, or prepare to keep one (flight/checkpoint.hpp): double flights without a
// plan. Returns the first phase to fly.
template <class T>
std::size_t resume_or_prepare(Flight<T>& f, VehicleState<T>& s) {
  if constexpr (std::is_same_v<T, double>) {
    if (f.o.save && !f.plan) {
      f.o.save->kept = false;
      f.o.save->mission = &f.m;
      f.o.save->inputs = f.in;
    }
    if (f.o.resume && !f.plan && resumable(*f.o.resume, f.m, f.in)) {
      f.res = f.o.resume->result;
      s = f.o.resume->state;
      return std::size_t(f.o.resume->phase);
    }
  }
  return 0;
}

template <class T>
void keep_checkpoint(Flight<T>& f, std::size_t p, const VehicleState<T>& s) {
  if constexpr (std::is_same_v<T, double>) {
    if (f.o.save && !f.plan && int(p) == f.o.save->phase) {
      f.o.save->result = f.res;
      f.o.save->state = s;
      f.o.save->kept = true;
    }
  }
}

// The segments [begin, end) of the plan in phase p.
struct SegmentRange {
  std::size_t begin = 0, end = 0;
};

// Multiple shooting: the segments of phase p; from the second phase on, the phase starts a segment.
template <class T>
SegmentRange start_phase_segments(Flight<T>& f, std::size_t p, VehicleState<T>& s) {
  SegmentRange r;
  const auto& segs = f.plan->segments;
  while (r.begin < segs.size() && segs[r.begin].phase != int(p)) ++r.begin;
  r.end = r.begin;
  while (r.end < segs.size() && segs[r.end].phase == int(p)) ++r.end;
  if (p > 0) {
    begin_segment(f, int(r.begin), s.y);
    // A state-defined end attitude is re-evaluated at the new start state (equal at convergence).
    if (f.replace && std::visit([](const auto& law) { return law.end_attitude_from_state; }, f.previous.law)) {
      State<T> dy;
      StepSample<T> smp;
      phase_dynamics(f.previous, f.previous.duration_s, s.y, dy, &smp);
      s.last.attitude = {smp.pitch_rad, smp.yaw_rad};
    }
  }
  return r;
}

// A phase as flown: its context and the means its bookkeeping needs.
template <class T>
struct PhaseSetup {
  PhaseContext<T> c;
  T mean_throttle;                  // of its throttled elements (1 without a throttle program)
  T mean_thrust_N, mean_flow_kg_s;  // over the phase, for the ideal delta-v
};

// The mass flow of one unit of element e in phase ph: throttled elements burn at their mean flow over
// the phase (flight/throttle.hpp).
template <class T>
T unit_flow(const Flight<T>& f, const Phase& ph, int e, const T& mean_throttle) {
  return throttles(f.m, ph, e) ? T(f.engines[e].mass_flow_kg_s * mean_throttle) : f.engines[e].mass_flow_kg_s;
}

// The thrust and flow terms of the context from the burning elements.
template <class T>
void add_burning(const Flight<T>& f, std::size_t p, const VehicleState<T>& s, const std::vector<T>& throttle, PhaseSetup<T>& ps) {
  const Phase& ph = f.m.phases[p];
  const int nd = f.nd;
  PhaseContext<T>& c = ps.c;
  c.vacuum_thrust_N = c.mass_flow_kg_s = c.exit_area_m2 = constant<T>(0.0, nd);  // accumulated (scalar.hpp)
  ps.mean_thrust_N = constant<T>(0.0, nd);
  ps.mean_flow_kg_s = constant<T>(0.0, nd);
  c.throttled.vacuum_thrust_N = c.throttled.mass_flow_kg_s = constant<T>(0.0, nd);
  for (int e : ph.burning) {
    const auto& el = f.m.vehicle.elements[e];
    const auto& eng = f.engines[e];
    const T mean_factor = throttles(f.m, ph, e) ? ps.mean_throttle : constant<T>(1.0, nd);
    ps.mean_thrust_N += el.count * eng.vacuum_thrust_N * mean_factor;
    ps.mean_flow_kg_s += el.count * eng.mass_flow_kg_s * mean_factor;
    c.exit_area_m2 += el.count * eng.exit_area_m2;
    if (throttles(f.m, ph, e)) {  // docs/models/throttle.md
      c.throttled.nodes = throttle;
      c.throttled.vacuum_thrust_N += el.count * eng.vacuum_thrust_N;
      c.throttled.mass_flow_kg_s += el.count * eng.mass_flow_kg_s;
    } else if (el.thrust_profile) {  // docs/models/thrust-profile.md
      ProfiledBurn<T> pb;
      pb.profile = &*el.thrust_profile;
      pb.count = el.count;
      pb.vacuum_thrust_N = eng.vacuum_thrust_N;
      pb.propellant_kg = el.propellant_mass_kg(f.in.structural_mass_kg[e]);
      pb.rate_per_s = eng.mass_flow_kg_s / pb.propellant_kg;
      pb.b0 = s.consumed_kg[e] / pb.propellant_kg;
      pb.u0 = pb.profile->time_at(pb.b0);
      c.profiled.push_back(pb);
    } else {
      c.vacuum_thrust_N += el.count * eng.vacuum_thrust_N;
      c.mass_flow_kg_s += el.count * eng.mass_flow_kg_s;
    }
  }
}

// The context of phase p flown from state s: its duration (a burnout phase's from the propellant
// left), thrust, flows, drag bodies and steering law started from the attitude handed over. False
// (the flight invalid) when the duration is not positive.
template <class T>
bool phase_setup(Flight<T>& f, std::size_t p, const VehicleState<T>& s, PhaseSetup<T>& ps) {
  const Phase& ph = f.m.phases[p];
  const auto& elements = f.m.vehicle.elements;
  T duration = f.in.duration_s[p];
  const std::vector<T> throttle = throttle_nodes(f.m, f.in.throttle, p, f.nd);
  ps.mean_throttle = ph.throttle.given() ? throttle_mean(throttle) : constant<T>(1.0, f.nd);
  if (ph.duration_kind == DurationKind::burnout) {
    const int e = ph.burnout_element;
    duration = burnout_duration(elements[e], elements[e].propellant_mass_kg(f.in.structural_mass_kg[e]),
                                s.consumed_kg[e], unit_flow(f, ph, e, ps.mean_throttle));
  }
  if (!(value_of(duration) > 0.0) || !std::isfinite(value_of(duration))) {
    f.res.status = FlightStatus::invalid;
    f.res.message = fmt::format("phase '{}' has a non-positive duration ({:.3f} s): the propellant "
                                "of its stage is used up before it starts", ph.name, value_of(duration));
    return false;
  }
  PhaseContext<T>& c = ps.c;
  c.earth = &f.m.earth;
  c.atmosphere = &f.atm;
  add_burning(f, p, s, throttle, ps);
  c.thrusting = value_of(ps.mean_flow_kg_s) > 0.0;
  c.drag_bodies = f.m.vehicle.drag_bodies(s.attached);  // lowest stage + attached boosters (docs/models/booster-drag.md)
  c.start_time_s = s.time_s;
  c.duration_s = duration;
  c.start_mass_kg = s.mass_kg;
  c.law = law_of(ph.steering);
  const Vec3<T> r = s.y.template segment<3>(0);
  std::visit([&](const auto& law) { law.start(c.steering, f.in.steering[p], ph.steering, s.last, r); }, c.law);
  return true;
}

// Segment k's steering: the values of its law that it reads, seeded into the angle slots.
template <class T>
void seed_angles(Flight<T>& f, std::size_t p, std::size_t k, const Handover<T>& last, PhaseContext<T>& cs) {
  const SegmentSlots slots{int(p), f.plan->segments[k].first_step, f.steps[p], f.plan->angle_slot, f.nd};
  std::visit([&](const auto& law) { law.seed(cs.steering, f.m.phases[p].steering, slots, last, f.res.segments.angles[k]); },
             cs.law);
}

template <class T>
int last_step_of(const Flight<T>& f, std::size_t p, SegmentRange seg, std::size_t k) {
  return k + 1 < seg.end ? f.plan->segments[k + 1].first_step : f.steps[p];
}

// The loss integrals of a state, as values.
template <class T>
Losses<double> loss_values(const State<T>& y) {
  return {value_of(y(6)), value_of(y(7)), value_of(y(8)), value_of(y(9))};
}

template <class T>
void add_losses(State<T>& y, const Losses<double>& off) {
  y(6) += off.gravity_m_s;
  y(7) += off.drag_m_s;
  y(8) += off.pressure_m_s;
  y(9) += off.tvc_m_s;
}

template <class T>
void add_losses(Losses<T>& l, const Losses<double>& off) {
  l.gravity_m_s += off.gravity_m_s;
  l.drag_m_s += off.drag_m_s;
  l.pressure_m_s += off.pressure_m_s;
  l.tvc_m_s += off.tvc_m_s;
}

// Multiple shooting with given start states: the segments are independent and flown on o.threads
// threads, each into its own part of the pre-sized samples. A segment after the first integrates its
// losses from 0; they are offset afterwards in flight order (no sums across threads), so the result
// is the same for any thread count. No ground contact (the ground is at minus infinity).
template <class T>
void fly_given_starts(Flight<T>& f, std::size_t p, SegmentRange seg, PhaseContext<T>& c, VehicleState<T>& s) {
  const std::size_t count = seg.end - seg.begin;
  std::vector<PhaseContext<T>> ctx(count, c);
  std::vector<State<T>> ys(count);
  for (std::size_t i = 0; i < count; ++i) {
    seed_angles(f, p, seg.begin + i, s.last, ctx[i]);
    if (i == 0) {
      ys[i] = s.y;
    } else {
      seed_start_state(f, seg.begin + i, ys[i]);
      for (int r = 6; r < 10; ++r) ys[i](r) = constant<T>(0.0, f.nd);
    }
  }
  auto* samples = f.samples();
  const std::size_t base = samples ? samples->size() : 0;
  // Filled from a blank sample: resize() alone value-initialises, i.e. zeroes every slot in full
  // (an AD sample is about 9 kB) before the segments overwrite it.
  static const StepSample<T> blank{};
  if (samples) samples->resize(base + std::size_t(f.steps[p]), blank);
  const auto fly_segment = [&](int i) {
    const std::size_t k = seg.begin + std::size_t(i);
    const int first = f.plan->segments[k].first_step;
    fly_rk4(ctx[i], ys[i], f.steps[p], first, last_step_of(f, p, seg, k), static_cast<int>(p), samples,
            f.ground_altitude_m, samples ? samples->data() + base + first : nullptr);
  };
  if (f.o.pool) f.o.pool->run(int(count), fly_segment);
  else run_jobs(int(count), f.o.threads, fly_segment);
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t k = seg.begin + i;
    if (i > 0) {  // the joint: end of segment k-1, as begin_segment records it
      f.res.segments.end_r_eci.push_back(ys[i - 1].template segment<3>(0));
      f.res.segments.end_v_eci.push_back(ys[i - 1].template segment<3>(3));
      f.segment = int(k);
      f.res.segments.reached = int(k) + 1;
      const Losses<double> off = loss_values(ys[i - 1]);
      add_losses(ys[i], off);
      if (samples)
        for (std::size_t q = base + f.plan->segments[k].first_step; q < base + std::size_t(last_step_of(f, p, seg, k)); ++q)
          add_losses((*samples)[q].losses, off);
    }
    if (samples) f.res.segments.sample_segment.resize(base + std::size_t(last_step_of(f, p, seg, k)), f.segment);
  }
  s.y = ys.back();
  c = ctx.back();
}

// Every sample so far tagged with its segment (multiple shooting).
template <class T>
void tag_samples(Flight<T>& f) {
  if (f.plan && f.o.record_samples) f.res.segments.sample_segment.resize(f.res.samples.size(), f.segment);
}

// Multiple shooting that records its start states: segment by segment along one continuous flight;
// each uses at most two steering nodes (the plan cuts at nodes).
template <class T>
std::optional<StateRecord<T>> fly_recorded_segments(Flight<T>& f, std::size_t p, SegmentRange seg, PhaseContext<T>& c,
                                                    VehicleState<T>& s) {
  for (std::size_t k = seg.begin; k < seg.end; ++k) {
    if (k > seg.begin) begin_segment(f, int(k), s.y);
    seed_angles(f, p, k, s.last, c);
    const auto contact = fly_rk4(c, s.y, f.steps[p], f.plan->segments[k].first_step, last_step_of(f, p, seg, k),
                                 static_cast<int>(p), f.samples(), f.ground_altitude_m);
    tag_samples(f);
    if (contact) return contact;
  }
  return std::nullopt;
}

// Phase p integrated by the flight's method; returns the state at a ground contact, if any.
template <class T>
std::optional<StateRecord<T>> integrate_phase(Flight<T>& f, std::size_t p, SegmentRange seg, PhaseContext<T>& c,
                                              VehicleState<T>& s) {
  if (f.replace) {
    fly_given_starts(f, p, seg, c, s);
    return std::nullopt;
  }
  if (f.plan) return fly_recorded_segments(f, p, seg, c, s);
  if constexpr (std::is_same_v<T, double>)
    if (f.o.adaptive) return fly_adaptive(c, s.y, static_cast<int>(p), f.o, f.samples(), f.ground_altitude_m);
  return fly_rk4(c, s.y, f.steps[p], 0, f.steps[p], static_cast<int>(p), f.samples(), f.ground_altitude_m);
}

// The end of phase p: time, mass and propellant burnt, the ideal delta-v, the end sample and the
// attitude handed to the next phase. False when the phase ends on the ground.
template <class T>
bool finish_phase(Flight<T>& f, std::size_t p, const PhaseSetup<T>& ps, VehicleState<T>& s, PhaseRecord<T>& pr) {
  const Phase& ph = f.m.phases[p];
  const PhaseContext<T>& c = ps.c;
  const T duration = c.duration_s;
  const auto& elements = f.m.vehicle.elements;
  s.time_s = s.time_s + duration;
  const T end_mass = mass_at(c, duration);
  for (int e : ph.burning)  // per unit
    s.consumed_kg[e] += burnt_in(elements[e], elements[e].propellant_mass_kg(f.in.structural_mass_kg[e]), s.consumed_kg[e],
                                 unit_flow(f, ph, e, ps.mean_throttle), duration);
  if (c.thrusting) {
    using std::log;
    pr.ideal_delta_v_m_s = (ps.mean_thrust_N / ps.mean_flow_kg_s) * log(s.mass_kg / end_mass);
  }
  s.mass_kg = end_mass;
  pr.end = record(s.time_s, s.y, s.mass_kg);

  // The attitude at the end of the phase, for the next phase's start node and for output.
  State<T> dy;
  StepSample<T> smp;
  phase_dynamics(c, duration, s.y, dy, &smp);
  smp.phase = static_cast<int>(p);
  if (auto* samples = f.samples()) samples->push_back(smp);
  tag_samples(f);
  if (in_ground_contact(c, duration, s.y, &smp, f.ground_altitude_m)) {
    end_on_ground(f.res, ph.name, pr.end, f.m.earth);
    return false;
  }
  s.last = std::visit([&](const auto& law) { return law.hand_over(c.steering, smp, s.last, int(p), ph.steering); }, c.law);
  pr.pitch_end_rad = s.last.attitude.pitch_rad;
  pr.yaw_end_rad = s.last.attitude.yaw_rad;
  pr.yaw_defined = s.last.yaw_defined;
  return true;
}

// The events at the end of phase p, in order: separations and the fairing jettison drop their mass.
template <class T>
void apply_events(Flight<T>& f, std::size_t p, const PhaseRecord<T>& pr, VehicleState<T>& s) {
  const auto& elements = f.m.vehicle.elements;
  for (const Event& ev : f.m.phases[p].events) {
    EventRecord<T> er;
    er.phase = static_cast<int>(p);
    er.state = pr.end;
    if (ev.kind == EventKind::jettison_fairing) {
      er.object = f.m.vehicle.fairing->name;
      er.is_fairing = true;
      er.dropped_mass_kg = T(f.m.vehicle.fairing->mass_kg);
      s.fairing_attached = false;
    } else {
      const int e = ev.element;
      const auto& el = elements[e];
      er.object = el.name;
      er.element = e;
      er.dropped_mass_kg = double(el.count) * (f.in.structural_mass_kg[e] + f.engines[e].engine_mass_delta_kg +
                                               el.propellant_mass_kg(f.in.structural_mass_kg[e]) - s.consumed_kg[e]);
      s.attached[e] = false;
    }
    s.mass_kg = s.mass_kg - er.dropped_mass_kg;
    f.res.events.push_back(er);
    if (f.plan) f.res.segments.event_segment.push_back(f.segment);
  }
}

// One phase from state s (eq. 20 joins it to the next): false when the flight ends in it.
template <class T>
bool fly_phase(Flight<T>& f, std::size_t p, VehicleState<T>& s) {
  const Phase& ph = f.m.phases[p];
  const SegmentRange seg = f.plan ? start_phase_segments(f, p, s) : SegmentRange{};
  PhaseRecord<T> pr;
  pr.name = ph.name;
  pr.stage_of_record = stage_of_record(f.m, ph, s.attached);
  PhaseSetup<T> ps;
  if (!phase_setup(f, p, s, ps)) return false;
  pr.start = record(s.time_s, s.y, s.mass_kg);
  pr.duration_s = ps.c.duration_s;
  if (const auto contact = integrate_phase(f, p, seg, ps.c, s)) {
    end_on_ground(f.res, ph.name, *contact, f.m.earth);
    return false;
  }
  if (!finish_phase(f, p, ps, s, pr)) return false;
  apply_events(f, p, pr, s);
  f.res.phases.push_back(pr);
  f.previous = ps.c;
  return true;
}

}  // namespace

template <class T>
FlightResult<T> simulate(const Mission& m, const FlightInputs<T>& inputs, const SimulationOptions& o) {
  FlightResult<T> res;
  simulate_into(res, m, inputs, o);
  return res;
}

// The flight: the phases in order from the vehicle on the pad (or from a kept state).
template <class T>
void simulate_into(FlightResult<T>& res, const Mission& m, const FlightInputs<T>& raw_inputs, const SimulationOptions& o) {
  reset(res);
  Flight<T> f(res, m, raw_inputs, o);
  size_flight(f);
  VehicleState<T> s = initial_state(f);
  for (std::size_t p = resume_or_prepare(f, s); p < m.phases.size(); ++p) {
    keep_checkpoint(f, p, s);
    if (!fly_phase(f, p, s)) return;
  }
  res.final = record(s.time_s, s.y, s.mass_kg);
  res.consumed_kg = s.consumed_kg;
}

template FlightResult<double> simulate(const Mission&, const FlightInputs<double>&, const SimulationOptions&);
template FlightResult<AD> simulate(const Mission&, const FlightInputs<AD>&, const SimulationOptions&);
template void simulate_into(FlightResult<double>&, const Mission&, const FlightInputs<double>&, const SimulationOptions&);
template void simulate_into(FlightResult<AD>&, const Mission&, const FlightInputs<AD>&, const SimulationOptions&);

}  // namespace liftoff::flight
