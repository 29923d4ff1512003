#include "liftoff/design/launch_problem.hpp"

#include <fmt/format.h>

#include <cmath>

#include "liftoff/earth/frames.hpp"
#include "liftoff/flight/simulate.hpp"
#include "liftoff/outputs/flight_status.hpp"
#include "liftoff/outputs/orbital_elements.hpp"

namespace liftoff::design {
namespace {

constexpr double kDeg = constants::deg;
constexpr double kInf = std::numeric_limits<double>::infinity();

template <class T>
T seeded(double value, int n, int i) {
  if constexpr (std::is_same_v<T, double>) return value;
  else return AD(value, n, i);
}

}  // namespace

LaunchProblem::LaunchProblem(const Mission& m) : mission_(m) {
  const ProblemSpec& spec = m.problem;
  const auto nominal = flight::nominal_inputs(m);
  // Freeze the RK4 step counts at the initial guess: the flight stays a smooth function of
  // the variables and every evaluation has the same samples (constraint rows).
  const std::vector<int> steps = flight::resolve_step_counts(m, nominal);
  for (std::size_t p = 0; p < mission_.phases.size(); ++p) mission_.phases[p].steps = steps[p];
  // Variables (eq. 22), each scaled to order one.
  for (const std::string& name : spec.sized_elements) {
    const int e = m.vehicle.find(name);
    vars_.push_back({VariableKind::structural_mass, e, 0, nominal.structural_mass_kg[e], spec.structural_mass_min_factor,
                     spec.structural_mass_max_factor, "m_s " + name});
  }
  if (spec.objective == Objective::max_payload)
    vars_.push_back({VariableKind::payload_mass, 0, 0, nominal.payload_mass_kg, 0.01, spec.payload_max_factor, "payload"});
  for (std::size_t p = 0; p < m.phases.size(); ++p) {
    const auto& ph = m.phases[p];
    if (ph.duration_kind == flight::DurationKind::free)
      vars_.push_back({VariableKind::duration, int(p), 0, ph.duration_s, 0.05, 3.0, "duration " + ph.name});
    if (ph.steering.kind != flight::SteeringKind::pitch_yaw) continue;
    for (std::size_t j = 0; j < ph.steering.pitch_rad.size(); ++j) {
      vars_.push_back({VariableKind::pitch, int(p), int(j), 1.0, spec.pitch_min_rad, spec.pitch_max_rad,
                       fmt::format("pitch {} #{}", ph.name, j + 1)});
      const double y0 = ph.steering.yaw_rad[j];
      vars_.push_back({VariableKind::yaw, int(p), int(j), 1.0, y0 - spec.yaw_range_rad, y0 + spec.yaw_range_rad,
                       fmt::format("yaw {} #{}", ph.name, j + 1)});
    }
  }
  x0_.resize(vars_.size());
  for (std::size_t i = 0; i < vars_.size(); ++i) {
    const auto& v = vars_[i];
    switch (v.kind) {
      case VariableKind::pitch: x0_(i) = m.phases[v.index].steering.pitch_rad[v.node]; break;
      case VariableKind::yaw: x0_(i) = m.phases[v.index].steering.yaw_rad[v.node]; break;
      default: x0_(i) = 1.0; break;
    }
    x0_(i) = std::clamp(x0_(i), v.lower, v.upper);
  }
  if (int(vars_.size()) > kMaxDerivatives)
    throw std::invalid_argument(fmt::format("{}: {} decision variables; at most {} are supported (fewer steering nodes)",
                                            m.source_file, vars_.size(), kMaxDerivatives));

  // The initial flight fixes which samples are atmospheric (constraint rows must not change).
  const auto first = flight::simulate(mission_, nominal);
  if (!first.ok()) throw std::invalid_argument(fmt::format("{}: the initial guess does not fly: {}", m.source_file, first.message));

  required_samples_ = first.samples.size();
  // Orbit insertion (eq. 24) and element constraints.
  const OrbitTarget& o = spec.orbit;
  auto eq = [&](ConstraintKind k, double target, double scale, const char* name) {
    cons_.push_back({k, 0, scale, target, target, name, "orbit"});
  };
  if (o.altitude_m) eq(ConstraintKind::altitude, *o.altitude_m, 1e3, "orbit altitude [m]");
  if (o.flight_path_angle_rad) eq(ConstraintKind::flight_path_angle, *o.flight_path_angle_rad, kDeg, "orbit flight-path angle [rad]");
  if (o.inertial_speed_m_s) eq(ConstraintKind::inertial_speed, *o.inertial_speed_m_s, 10.0, "orbit inertial speed [m/s]");
  if (o.circular_speed) eq(ConstraintKind::circular_speed, 0.0, 10.0, "orbit speed - circular speed [m/s]");
  if (o.inclination_rad) eq(ConstraintKind::inclination, *o.inclination_rad, kDeg, "orbit inclination [rad]");
  if (o.semi_major_axis_m) eq(ConstraintKind::semi_major_axis, *o.semi_major_axis_m, 1e3, "orbit semi-major axis [m]");
  if (o.eccentricity) eq(ConstraintKind::eccentricity, *o.eccentricity, 1e-3, "orbit eccentricity");
  if (o.raan_rad) eq(ConstraintKind::raan, *o.raan_rad, kDeg, "orbit RAAN [rad]");
  if (o.argument_of_perigee_rad) eq(ConstraintKind::argument_of_perigee, *o.argument_of_perigee_rad, kDeg, "orbit argument of perigee [rad]");
  if (o.perigee_altitude_m) eq(ConstraintKind::perigee_altitude, *o.perigee_altitude_m, 1e3, "orbit perigee altitude [m]");
  if (o.apogee_altitude_m) eq(ConstraintKind::apogee_altitude, *o.apogee_altitude_m, 1e3, "orbit apogee altitude [m]");

  // Path constraints on every integration sample of the atmospheric phases (eq. 26):
  // each one smooth, where a single max() would not be.
  std::vector<int> atmospheric;
  for (std::size_t i = 0; i < first.samples.size(); ++i) {
    const int p = first.samples[i].phase;
    if (value_of(first.phases[p].start.r_eci.norm()) - m.earth.equatorial_radius_m < 150e3) atmospheric.push_back(int(i));
  }
  if (spec.max_dynamic_pressure_Pa)
    for (int i : atmospheric)
      cons_.push_back({ConstraintKind::dynamic_pressure, i, *spec.max_dynamic_pressure_Pa, -kInf, *spec.max_dynamic_pressure_Pa,
                       fmt::format("dynamic pressure at sample {} [Pa]", i), "max dynamic pressure [Pa]"});
  if (spec.max_q_alpha_Pa_rad)
    for (int i : atmospheric)
      cons_.push_back({ConstraintKind::q_alpha, i, *spec.max_q_alpha_Pa_rad, -kInf, *spec.max_q_alpha_Pa_rad,
                       fmt::format("q alpha at sample {} [Pa rad]", i), "max q alpha [Pa rad]"});
  if (spec.max_axial_acceleration_m_s2)
    for (std::size_t i = 0; i < first.samples.size(); ++i)
      cons_.push_back({ConstraintKind::axial_acceleration, int(i), *spec.max_axial_acceleration_m_s2, -kInf,
                       *spec.max_axial_acceleration_m_s2, fmt::format("axial acceleration at sample {} [m/s^2]", i),
                       "max axial acceleration [m/s^2]"});

  // Impact points of separated objects at their separation (eqs. 27-28).
  for (const ImpactConstraint& ic : spec.impacts) {
    int ev = -1;
    for (std::size_t k = 0; k < first.events.size(); ++k)
      if (first.events[k].object == ic.object) ev = int(k);
    if (ev < 0) throw std::invalid_argument(fmt::format("{}: optimize.impact_points: '{}' is never separated in the flight sequence", m.source_file, ic.object));
    if (ic.latitude_rad.is_set())
      cons_.push_back({ConstraintKind::iip_latitude, ev, kDeg, ic.latitude_rad.lower, ic.latitude_rad.upper,
                       fmt::format("IIP latitude of {} [rad]", ic.object), ""});
    if (ic.longitude_rad.is_set())
      cons_.push_back({ConstraintKind::iip_longitude, ev, kDeg, ic.longitude_rad.lower, ic.longitude_rad.upper,
                       fmt::format("IIP longitude of {} [rad]", ic.object), ""});
  }
  // Burnout phases must keep a positive duration; free phases must not burn more than there is.
  for (std::size_t p = 0; p < m.phases.size(); ++p) {
    const auto& ph = m.phases[p];
    if (ph.duration_kind == flight::DurationKind::burnout)
      cons_.push_back({ConstraintKind::phase_duration, int(p), 100.0, 1.0, kInf, fmt::format("duration of {} [s]", ph.name), ""});
    if (ph.duration_kind == flight::DurationKind::free)
      for (int e : ph.burning)
        cons_.push_back({ConstraintKind::propellant_remaining, e, 1e3, 0.0, kInf,
                         fmt::format("propellant left in {} [kg]", m.vehicle.elements[e].name), ""});
  }
  switch (spec.objective) {
    case Objective::min_liftoff_mass: objective_scale_ = value_of(first.liftoff_mass_kg); break;
    case Objective::max_payload: objective_scale_ = nominal.payload_mass_kg; break;
    case Objective::max_final_mass: objective_scale_ = value_of(first.final.mass_kg); break;
  }
}

template <class T>
flight::FlightInputs<T> LaunchProblem::inputs_of(const Eigen::VectorXd& x) const {
  const auto nominal = flight::nominal_inputs(mission_);
  const int n = static_cast<int>(vars_.size());
  const int nd = std::is_same_v<T, double> ? 0 : n;
  auto lift = [nd](const std::vector<double>& v) {
    std::vector<T> out;
    for (double x : v) out.push_back(constant<T>(x, nd));
    return out;
  };
  flight::FlightInputs<T> in;
  in.structural_mass_kg = lift(nominal.structural_mass_kg);
  in.payload_mass_kg = constant<T>(nominal.payload_mass_kg, nd);
  in.duration_s = lift(nominal.duration_s);
  for (const auto& ph : nominal.pitch_rad) in.pitch_rad.push_back(lift(ph));
  for (const auto& ph : nominal.yaw_rad) in.yaw_rad.push_back(lift(ph));
  for (int i = 0; i < n; ++i) {
    const Variable& v = vars_[i];
    const T value = seeded<T>(x(i), n, i) * v.scale;
    switch (v.kind) {
      case VariableKind::structural_mass: in.structural_mass_kg[v.index] = value; break;
      case VariableKind::payload_mass: in.payload_mass_kg = value; break;
      case VariableKind::duration: in.duration_s[v.index] = value; break;
      case VariableKind::pitch: in.pitch_rad[v.index][v.node] = value; break;
      case VariableKind::yaw: in.yaw_rad[v.index][v.node] = value; break;
    }
  }
  return in;
}

flight::FlightInputs<double> LaunchProblem::inputs_at(const Eigen::VectorXd& x) const { return inputs_of<double>(x); }

template <class T>
void LaunchProblem::evaluate(const flight::FlightResult<T>& fr, const flight::FlightInputs<T>& in, T& objective,
                             std::vector<T>& g) const {
  using std::asin; using std::sqrt;
  const auto& m = mission_;
  const Vec3<T>& r = fr.final.r_eci;
  const Vec3<T>& v = fr.final.v_eci;
  std::optional<outputs::OrbitalElements<T>> elements;
  auto el = [&]() -> const outputs::OrbitalElements<T>& {
    if (!elements) elements = outputs::orbital_elements(r, v, m.earth.gm_m3_s2);
    return *elements;
  };
  std::vector<std::optional<std::optional<outputs::ImpactPoint<T>>>> iips(fr.events.size());
  auto iip = [&](int k) -> const std::optional<outputs::ImpactPoint<T>>& {
    if (!iips[k]) {
      const auto& s = fr.events[k].state;
      iips[k] = outputs::impact_point_of(s.r_eci, s.v_eci, s.time_s, m.earth);
    }
    return *iips[k];
  };
  g.assign(cons_.size(), T(0.0));
  for (std::size_t i = 0; i < cons_.size(); ++i) {
    const Constraint& c = cons_[i];
    T val(0.0);
    switch (c.kind) {
      case ConstraintKind::altitude:
        val = earth::geodetic_from_ecef(earth::ecef_from_eci(r, fr.final.time_s, m.earth), m.earth).altitude_m; break;
      case ConstraintKind::flight_path_angle: val = asin(r.dot(v) / (r.norm() * v.norm())); break;
      case ConstraintKind::inertial_speed: val = v.norm(); break;
      case ConstraintKind::circular_speed: val = v.norm() - sqrt(m.earth.gm_m3_s2 / r.norm()); break;
      case ConstraintKind::inclination: val = outputs::inclination(r, v); break;
      case ConstraintKind::semi_major_axis: val = el().semi_major_axis_m; break;
      case ConstraintKind::eccentricity: val = el().eccentricity; break;
      case ConstraintKind::raan: val = el().raan_rad; break;
      case ConstraintKind::argument_of_perigee: val = el().argument_of_perigee_rad; break;
      case ConstraintKind::perigee_altitude: val = el().perigee_radius_m - m.earth.equatorial_radius_m; break;
      case ConstraintKind::apogee_altitude: val = el().apogee_radius_m - m.earth.equatorial_radius_m; break;
      case ConstraintKind::dynamic_pressure: val = fr.samples.at(c.index).dynamic_pressure_Pa; break;
      case ConstraintKind::q_alpha: val = fr.samples.at(c.index).dynamic_pressure_Pa * fr.samples.at(c.index).alpha_rad; break;
      case ConstraintKind::axial_acceleration: val = fr.samples.at(c.index).axial_acceleration_m_s2; break;
      case ConstraintKind::iip_latitude:
      case ConstraintKind::iip_longitude: {
        const auto& p = iip(c.index);
        // No impact (the object would orbit): far outside any bound, so the row reads violated.
        if (!p) val = T(c.kind == ConstraintKind::iip_latitude ? 10.0 : 10.0);
        else val = c.kind == ConstraintKind::iip_latitude ? p->latitude_rad : p->longitude_rad;
        break;
      }
      case ConstraintKind::propellant_remaining: {
        const auto& e = m.vehicle.elements[c.index];
        val = e.propellant_mass_kg(in.structural_mass_kg[c.index]);
        for (std::size_t p = 0; p < fr.phases.size(); ++p)
          for (int b : m.phases[p].burning)
            if (b == c.index) val -= e.engine.mass_flow_kg_s * fr.phases[p].duration_s;
        break;
      }
      case ConstraintKind::phase_duration: val = fr.phases.at(c.index).duration_s; break;
    }
    g[i] = val / c.scale;
  }
  switch (m.problem.objective) {
    case Objective::min_liftoff_mass: objective = fr.liftoff_mass_kg / objective_scale_; break;
    case Objective::max_payload: objective = -in.payload_mass_kg / objective_scale_; break;
    case Objective::max_final_mass: objective = -fr.final.mass_kg / objective_scale_; break;
  }
}

std::vector<double> LaunchProblem::constraint_values(const flight::FlightResult<double>& fr,
                                                     const flight::FlightInputs<double>& in) const {
  double f = 0.0;
  std::vector<double> g;
  evaluate(fr, in, f, g);
  for (std::size_t i = 0; i < g.size(); ++i) g[i] *= cons_[i].scale;
  return g;
}

void LaunchProblem::ensure_values(const Eigen::VectorXd& x) {
  if (val_ok_ && x_val_.size() == x.size() && x_val_ == x) return;
  ++evaluations_;
  const auto in = inputs_of<double>(x);
  flight::SimulationOptions so;
  const auto fr = flight::simulate(mission_, in, so);
  if (!fr.ok() || fr.samples.size() < required_samples()) throw EvaluationError(fr.message.empty() ? "flight too short" : fr.message);
  std::vector<double> g;
  evaluate(fr, in, f_val_, g);
  g_val_ = Eigen::Map<Eigen::VectorXd>(g.data(), g.size());
  x_val_ = x;
  val_ok_ = true;
}

void LaunchProblem::ensure_derivatives(const Eigen::VectorXd& x) {
  if (der_ok_ && x_der_.size() == x.size() && x_der_ == x) return;
  ++evaluations_;
  const int n = num_variables();
  const auto in = inputs_of<AD>(x);
  const auto fr = flight::simulate(mission_, in);
  if (!fr.ok() || fr.samples.size() < required_samples()) throw EvaluationError(fr.message.empty() ? "flight too short" : fr.message);
  AD f;
  std::vector<AD> g;
  evaluate(fr, in, f, g);
  auto deriv = [n](const AD& a) {
    Eigen::VectorXd d = Eigen::VectorXd::Zero(n);
    if (a.derivatives().size() == n) d = a.derivatives();
    return d;
  };
  grad_ = deriv(f);
  jac_.resize(g.size(), n);
  g_val_.resize(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) {
    jac_.row(i) = deriv(g[i]).transpose();
    g_val_(i) = g[i].value();
  }
  f_val_ = f.value();
  x_val_ = x;
  val_ok_ = true;
  x_der_ = x;
  der_ok_ = true;
}

void LaunchProblem::variable_bounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const {
  lo.resize(vars_.size());
  hi.resize(vars_.size());
  for (std::size_t i = 0; i < vars_.size(); ++i) lo(i) = vars_[i].lower, hi(i) = vars_[i].upper;
}

void LaunchProblem::constraint_bounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const {
  lo.resize(cons_.size());
  hi.resize(cons_.size());
  for (std::size_t i = 0; i < cons_.size(); ++i) lo(i) = cons_[i].lower / cons_[i].scale, hi(i) = cons_[i].upper / cons_[i].scale;
}

double LaunchProblem::objective(const Eigen::VectorXd& x) {
  ensure_values(x);
  return f_val_;
}
void LaunchProblem::constraints(const Eigen::VectorXd& x, Eigen::VectorXd& g) {
  ensure_values(x);
  g = g_val_;
}
void LaunchProblem::gradient(const Eigen::VectorXd& x, Eigen::VectorXd& grad) {
  ensure_derivatives(x);
  grad = grad_;
}
void LaunchProblem::jacobian(const Eigen::VectorXd& x, Eigen::MatrixXd& jac) {
  ensure_derivatives(x);
  jac = jac_;
}

}  // namespace liftoff::design
