#pragma once
// Problem P_I (paper eqs. 21-28) as an NLP: the decision variables are structural masses
// (propellant by eq. 23), payload or free durations for the fixed-vehicle objectives, and
// the pitch/yaw nodes of every steered phase (eq. 22). Each evaluation flies the mission
// (eqs. 9-20); derivatives come from the same flight run on AutoDiff scalars.
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "liftoff/design/nlp.hpp"
#include "liftoff/flight/flight_inputs.hpp"
#include "liftoff/flight/records.hpp"
#include "liftoff/mission/mission.hpp"

namespace liftoff::design {

enum class VariableKind { structural_mass, payload_mass, duration, pitch, yaw };

struct Variable {
  VariableKind kind;
  int index = 0;  // element (masses) or phase (durations, angles)
  int node = 0;   // steering node
  double scale = 1.0;  // physical = scale * x
  double lower = 0.0, upper = 0.0;  // in x
  std::string name;
};

enum class ConstraintKind {
  altitude, flight_path_angle, inertial_speed, circular_speed, inclination, semi_major_axis, eccentricity,
  raan, argument_of_perigee, perigee_altitude, apogee_altitude,
  dynamic_pressure, q_alpha, axial_acceleration, iip_latitude, iip_longitude, propellant_remaining,
  phase_duration
};

struct Constraint {
  ConstraintKind kind;
  int index = 0;       // sample, event, element or phase
  double scale = 1.0;  // scaled = physical / scale
  double lower = 0.0, upper = 0.0;  // physical units
  std::string name;
  std::string group;   // constraints reported together (max over samples)
};

class LaunchProblem : public NlpProblem {
 public:
  explicit LaunchProblem(const Mission& mission);

  int num_variables() const override { return static_cast<int>(vars_.size()); }
  int num_constraints() const override { return static_cast<int>(cons_.size()); }
  void variable_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  void constraint_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  Eigen::VectorXd initial_point() const override { return x0_; }
  double objective(const Eigen::VectorXd& x) override;
  void constraints(const Eigen::VectorXd& x, Eigen::VectorXd& g) override;
  void gradient(const Eigen::VectorXd& x, Eigen::VectorXd& grad) override;
  void jacobian(const Eigen::VectorXd& x, Eigen::MatrixXd& jac) override;
  std::string variable_name(int i) const override { return vars_[i].name; }
  std::string constraint_name(int i) const override { return cons_[i].name; }

  const std::vector<Variable>& variables() const { return vars_; }
  const std::vector<Constraint>& constraint_list() const { return cons_; }
  const Mission& mission() const { return mission_; }
  void set_initial_point(const Eigen::VectorXd& x) { x0_ = x; }

  flight::FlightInputs<double> inputs_at(const Eigen::VectorXd& x) const;
  // Physical constraint values of a flown trajectory (used on the re-flown optimum too).
  std::vector<double> constraint_values(const flight::FlightResult<double>& flight,
                                        const flight::FlightInputs<double>& inputs) const;
  int evaluations() const { return evaluations_; }
  std::size_t required_samples() const { return required_samples_; }

 private:
  template <class T>
  flight::FlightInputs<T> inputs_of(const Eigen::VectorXd& x) const;
  template <class T>
  void evaluate(const flight::FlightResult<T>& f, const flight::FlightInputs<T>& in, T& objective,
                std::vector<T>& g) const;
  void ensure_values(const Eigen::VectorXd& x);
  void ensure_derivatives(const Eigen::VectorXd& x);

  Mission mission_;
  std::vector<Variable> vars_;
  std::vector<Constraint> cons_;
  Eigen::VectorXd x0_;
  double objective_scale_ = 1.0;
  // Caches of the last evaluations (solvers ask f, g, grad, jac at the same x).
  Eigen::VectorXd x_val_, x_der_;
  double f_val_ = 0.0;
  Eigen::VectorXd g_val_, grad_;
  Eigen::MatrixXd jac_;
  bool val_ok_ = false, der_ok_ = false;
  int evaluations_ = 0;
  std::size_t required_samples_ = 0;  // samples the path constraints index into
};

// The flight failed to complete at a trial point (the solver then shortens its step).
struct EvaluationError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace liftoff::design
