#pragma once
// Problem P_I (paper eqs. 21-28) as an NLP: the decision variables are structural masses
// (propellant by eq. 23), payload or free durations for the fixed-vehicle objectives, and
// the pitch/yaw nodes of every steered phase (eq. 22). Each evaluation flies the mission
// (eqs. 9-20); derivatives come from the same flight run on AutoDiff scalars.
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "liftoff/design/constraints/family.hpp"
#include "liftoff/design/nlp.hpp"
#include "liftoff/design/posed_mission.hpp"
#include "liftoff/design/segment_guess.hpp"
#include "liftoff/design/variables.hpp"
#include "liftoff/flight/flight_inputs.hpp"
#include "liftoff/flight/records.hpp"
#include "liftoff/flight/simulate.hpp"
#include "liftoff/mission/mission.hpp"

namespace liftoff::design {

class LaunchProblem : public NlpProblem {
 public:
  LaunchProblem(const Mission& mission, const ProblemSpec& problem);
  explicit LaunchProblem(const PosedMission& mission) : LaunchProblem(mission, mission.problem) {}

  int num_variables() const override { return static_cast<int>(vars_.size()); }
  int num_constraints() const override { return static_cast<int>(cons_.size()); }
  void variable_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  void constraint_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
  Eigen::VectorXd initial_point() const override { return x0_; }
  double objective(const Eigen::VectorXd& x) override;
  void constraints(const Eigen::VectorXd& x, Eigen::VectorXd& g) override;
  void gradient(const Eigen::VectorXd& x, Eigen::VectorXd& grad) override;
  void jacobian(const Eigen::VectorXd& x, Eigen::MatrixXd& jac) override;
  void jacobian_structure(std::vector<int>& rows, std::vector<int>& cols) const override;
  std::string variable_name(int i) const override { return vars_[i].name; }
  std::string constraint_name(int i) const override { return cons_[i].name; }

  const std::vector<Variable>& variables() const { return vars_; }
  const std::vector<Constraint>& constraint_list() const { return cons_; }
  const Mission& mission() const { return mission_; }
  const ProblemSpec& spec() const { return problem_; }
  PosedMission posed() const { return {mission_, problem_}; }
  void set_initial_point(const Eigen::VectorXd& x) { x0_ = x; }

  flight::FlightInputs<double> inputs_at(const Eigen::VectorXd& x) const;
  // Physical constraint values of a flown trajectory (used on the re-flown optimum too).
  std::vector<double> constraint_values(const flight::FlightResult<double>& flight,
                                        const flight::FlightInputs<double>& inputs) const;
  int evaluations() const { return evaluations_; }
  Transcription transcription() const { return shooting_ ? Transcription::multiple_shooting : Transcription::single_shooting; }
  int num_segments() const { return static_cast<int>(plan_.segments.size()); }
  std::size_t required_samples() const { return required_samples_; }

 private:
  template <class T>
  flight::FlightInputs<T> inputs_of(const Eigen::VectorXd& x) const;
  template <class T>
  void evaluate(const flight::FlightResult<T>& f, const flight::FlightInputs<T>& in, T& objective,
                std::vector<T>& g) const;
  void ensure_values(const Eigen::VectorXd& x);
  void ensure_derivatives(const Eigen::VectorXd& x);
  template <class T>
  void fly(const Eigen::VectorXd& x, const flight::FlightInputs<T>& in, flight::FlightResult<T>& out, bool record_samples = true);
  void build_segments(const flight::FlightInputs<double>& nominal);
  void build_structure(const flight::FlightResult<double>& first);
  // The Jacobian column of derivative slot q of a row flown in `segment` (-1: none).
  int column_of_slot(int q, int segment) const;

  Mission mission_;
  ProblemSpec problem_;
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
  // Flights and rows of the last evaluations, kept so that their buffers are sized once.
  flight::FlightResult<double> value_flight_;
  flight::FlightResult<AD> ad_flight_;
  std::vector<double> value_rows_;
  std::vector<AD> ad_rows_;
  int evaluations_ = 0;
  // Multiple shooting.
  bool shooting_ = false;
  flight::ShootingPlan plan_;
  std::vector<StartState> starts_;       // [k]: start of segment k (from x; 0 unused)
  std::vector<double> start_scales_{1e6, 1e6, 1e6, 1e3, 1e3, 1e3};  // r [m], v [m/s] per unit of x (and per unit of defect)
  int first_state_var_ = 0;              // variable of segment 1, component 0
  std::vector<int> global_vars_;         // derivative slot q -> variable (masses, payload, durations)
  std::vector<int> slot_of_var_;         // variable -> derivative slot (-1: not seeded globally)
  int num_slots_ = 0;
  std::vector<std::vector<int>> angle_var_;  // [phase][steering value] -> variable
  std::vector<std::array<flight::AngleRef, 4>> segment_angles_;
  std::vector<int> row_segment_;         // segment whose state and angle slots a row reads
  std::vector<int> jac_rows_, jac_cols_;
  std::size_t required_samples_ = 0;  // samples the path constraints index into
  bool rows_read_samples_ = true;     // some row reads a sample (path, attitude-rate, alignment, zone rows)
  std::shared_ptr<flight::SegmentPool> pool_;  // the segment threads, started at the first flight that uses them
};

// The flight failed to complete at a trial point (the solver then shortens its step).
struct EvaluationError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace liftoff::design
