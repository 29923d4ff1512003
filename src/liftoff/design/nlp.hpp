#pragma once
// A nonlinear program as the solvers see it (pagmo's split of problem and optimiser):
//   minimise f(x)  subject to  x_lo <= x <= x_hi,  g_lo <= g(x) <= g_hi
// (an equality has g_lo == g_hi). Gradients are exact; the Jacobian is passed dense, with
// the pattern of its possible nonzeros for sparse solvers.
#include <Eigen/Core>

#include <map>
#include <string>
#include <vector>

#include "liftoff/design/registry.hpp"

namespace liftoff::design {

class NlpProblem {
 public:
  virtual ~NlpProblem() = default;
  virtual int num_variables() const = 0;
  virtual int num_constraints() const = 0;
  virtual void variable_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const = 0;
  virtual void constraint_bounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const = 0;
  virtual Eigen::VectorXd initial_point() const = 0;
  virtual double objective(const Eigen::VectorXd& x) = 0;
  virtual void constraints(const Eigen::VectorXd& x, Eigen::VectorXd& g) = 0;
  virtual void gradient(const Eigen::VectorXd& x, Eigen::VectorXd& grad) = 0;
  virtual void jacobian(const Eigen::VectorXd& x, Eigen::MatrixXd& jac) = 0;  // rows: constraints
  // The entries of the Jacobian that can be nonzero (default: all), row-major order.
  virtual void jacobian_structure(std::vector<int>& rows, std::vector<int>& cols) const;
  virtual std::string variable_name(int i) const = 0;
  virtual std::string constraint_name(int i) const = 0;
};

// SolveStatus and Solver, with their names: design/registry.hpp.

struct SolverOptions {
  int max_iterations = 300;
  double tolerance = 1e-7;         // optimality
  double constraint_tolerance = 1e-6;  // scaled constraint violation
  bool verbose = true;             // stream an iteration log to stderr
  std::map<std::string, std::string> ipopt_options;  // passed through (number, integer or string by form)
  int stagnation_iterations = 40;  // IPOPT stops after this many iterations without progress (0: never)
};

// One iteration of the solver, as IPOPT reports it to its intermediate callback (the iteration
// history file, iterations.csv: docs/result-json.md). Objective and violations are the NLP's (the
// scaled problem liftoff poses), not kg.
struct IterationRecord {
  int iteration = 0;
  double objective = 0.0;
  double primal_infeasibility = 0.0;  // max constraint violation (IPOPT's inf_pr)
  double dual_infeasibility = 0.0;    // IPOPT's inf_du
  double barrier_parameter = 0.0;     // mu
  double step_norm = 0.0;             // ||d||, the primal step (0 at iteration 0)
  double primal_step_size = 0.0;      // alpha_pr
  int line_search_trials = 0;
  bool restoration = false;           // in IPOPT's feasibility restoration phase
};

struct SolveResult {
  SolveStatus status = SolveStatus::failed;
  Eigen::VectorXd x;
  double objective = 0.0;
  double max_violation = 0.0;  // scaled
  int iterations = 0;
  int evaluations = 0;
  Solver solver = Solver::ipopt;
  std::string message;
  // Multipliers at the solution (solver's sign convention: IPOPT's lambda of
  // L = f + lambda^T g + z_U^T x - z_L^T x in scaled units; SLSQP: empty).
  Eigen::VectorXd constraint_multipliers;
  Eigen::VectorXd lower_bound_multipliers, upper_bound_multipliers;
  std::vector<IterationRecord> history;  // IPOPT: one per iteration from 0; SLSQP: empty
};

// The largest violation of the bounds g_lo <= g <= g_hi.
double max_violation(const Eigen::VectorXd& g, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi);

SolveResult solve_ipopt(NlpProblem& problem, const SolverOptions& options);
SolveResult solve_slsqp(NlpProblem& problem, const SolverOptions& options);
SolveResult solve(NlpProblem& problem, Solver solver, const SolverOptions& options);

}  // namespace liftoff::design
