// The exact derivatives of problem P_I against central finite differences of the same flight.
#include <gtest/gtest.h>

#include "liftoff/design/launch_problem.hpp"
#include "liftoff/io/mission_file.hpp"

using namespace liftoff;

namespace {
std::string case_path(const char* name) { return std::string(LIFTOFF_SOURCE_DIR) + "/cases/" + name; }
}  // namespace

TEST(LaunchProblem, JacobianMatchesCentralDifferences) {
  for (const char* file : {"kslv2-case1.yaml", "kslv2-case3.yaml"}) {
    const Mission m = io::load_mission(case_path(file));
    design::LaunchProblem p(m);
    const Eigen::VectorXd x0 = p.initial_point();
    Eigen::MatrixXd jac;
    Eigen::VectorXd grad;
    p.jacobian(x0, jac);
    p.gradient(x0, grad);
    const int n = p.num_variables();
    for (int j = 0; j < n; ++j) {
      const double h = 1e-6;
      Eigen::VectorXd xp = x0, xm = x0, gp, gm;
      xp(j) += h;
      xm(j) -= h;
      p.constraints(xp, gp);
      p.constraints(xm, gm);
      const Eigen::VectorXd fd = (gp - gm) / (2 * h);
      const double fd_f = (p.objective(xp) - p.objective(xm)) / (2 * h);
      EXPECT_NEAR(grad(j), fd_f, 1e-6 * std::max(1.0, std::abs(fd_f))) << file << " objective, column " << p.variable_name(j);
      for (int i = 0; i < p.num_constraints(); ++i)
        EXPECT_NEAR(jac(i, j), fd(i), 1e-4 * std::max(1.0, std::abs(fd(i))))
            << file << " row " << p.constraint_name(i) << " column " << p.variable_name(j);
    }
  }
}
