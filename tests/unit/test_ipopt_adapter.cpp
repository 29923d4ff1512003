// The IPOPT adapter on a two-variable program whose Jacobian (or gradient) is not a number at the
// start: the solve fails and its message names the entry (IPOPT alone says "return status -13").
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "liftoff/design/nlp.hpp"
#include "liftoff/design/optimize.hpp"

using namespace liftoff;

namespace {

// minimise (x0 - 1)^2 + x1^2 subject to x0 + x1 >= 2; optimum x = (1.5, 0.5), unless poisoned.
class Toy : public design::NlpProblem {
 public:
  bool nan_jacobian = false, nan_gradient = false;
  int num_variables() const override { return 2; }
  int num_constraints() const override { return 1; }
  void variable_bounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const override {
    lo = Eigen::VectorXd::Constant(2, -10.0);
    hi = Eigen::VectorXd::Constant(2, 10.0);
  }
  void constraint_bounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const override {
    lo = Eigen::VectorXd::Constant(1, 2.0);
    hi = Eigen::VectorXd::Constant(1, std::numeric_limits<double>::infinity());
  }
  Eigen::VectorXd initial_point() const override { return Eigen::VectorXd::Constant(2, 3.0); }
  double objective(const Eigen::VectorXd& x) override { return (x(0) - 1) * (x(0) - 1) + x(1) * x(1); }
  void constraints(const Eigen::VectorXd& x, Eigen::VectorXd& g) override { g = Eigen::VectorXd::Constant(1, x(0) + x(1)); }
  void gradient(const Eigen::VectorXd& x, Eigen::VectorXd& grad) override {
    grad = Eigen::Vector2d(2 * (x(0) - 1), nan_gradient ? std::nan("") : 2 * x(1));
  }
  void jacobian(const Eigen::VectorXd&, Eigen::MatrixXd& jac) override {
    jac = Eigen::MatrixXd::Ones(1, 2);
    if (nan_jacobian) jac(0, 1) = std::nan("");
  }
  std::string variable_name(int i) const override { return i == 0 ? "first" : "second"; }
  std::string constraint_name(int) const override { return "sum"; }
};

design::SolveResult solve(Toy& t) {
  design::SolverOptions so;
  so.verbose = false;
  return design::solve_ipopt(t, so);
}

}  // namespace

TEST(IpoptAdapter, TheToySolvesWhenHealthy) {
  Toy t;
  const auto r = solve(t);
  EXPECT_EQ(r.status, design::SolveStatus::optimal) << r.message;
  EXPECT_NEAR(r.x(0), 1.5, 1e-6);  // the projection of (1, 0) onto x0 + x1 = 2
  EXPECT_NEAR(r.x(1), 0.5, 1e-6);
}

// The message of a solve poisoned one way, which must name the entry.
static void expect_named(bool jacobian, const std::string& words) {
  Toy t;
  (jacobian ? t.nan_jacobian : t.nan_gradient) = true;
  const auto r = solve(t);
  EXPECT_EQ(r.status, design::SolveStatus::failed);
  EXPECT_NE(r.message.find(words), std::string::npos) << r.message;
}

TEST(IpoptAdapter, ANonFiniteJacobianEntryIsNamed) { expect_named(true, "the derivative of 'sum' by 'second' is not finite"); }

TEST(IpoptAdapter, ANonFiniteGradientEntryIsNamed) {
  expect_named(false, "the objective's derivative by 'second' is not finite");
}
