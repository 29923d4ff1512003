// IPOPT adapter (Debian coinor-libipopt-dev): interior point, limited-memory Hessian.
#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <fmt/core.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "liftoff/design/nlp.hpp"
#include "liftoff/design/stagnation.hpp"

namespace liftoff::design {
namespace {

using Ipopt::Index;
using Ipopt::Number;

class Adapter : public Ipopt::TNLP {
 public:
  Adapter(NlpProblem& p, const SolverOptions& o) : p_(p), o_(o), stagnation_(o.stagnation_iterations) {
    p_.jacobian_structure(rows_, cols_);
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = p_.num_variables();
    m = p_.num_constraints();
    nnz_jac = static_cast<Index>(rows_.size());  // the problem's own pattern
    nnz_h = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    Eigen::VectorXd lo, hi, clo, chi;
    p_.variable_bounds(lo, hi);
    p_.constraint_bounds(clo, chi);
    for (Index i = 0; i < n; ++i) xl[i] = lo(i), xu[i] = hi(i);
    for (Index i = 0; i < m; ++i) gl[i] = std::isfinite(clo(i)) ? clo(i) : -2e19, gu[i] = std::isfinite(chi(i)) ? chi(i) : 2e19;
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    if (init_x) {
      const Eigen::VectorXd x0 = p_.initial_point();
      for (Index i = 0; i < n; ++i) x[i] = x0(i);
    }
    return true;
  }
  // A trial point whose flight fails returns false: IPOPT then shortens its step.
  template <class F>
  bool guarded(F&& f) {
    try {
      return f();
    } catch (const std::exception& e) {
      if (o_.verbose) fmt::print(stderr, "  (trial point rejected: {})\n", e.what());
      return false;
    }
  }
  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    return guarded([&] {
      f = p_.objective(Eigen::Map<const Eigen::VectorXd>(x, n));
      return finite_or_noted(std::isfinite(f), [] { return std::string("the objective"); });
    });
  }
  // The first value or derivative that was not finite, in words (IPOPT then stops with "invalid
  // number" at the starting point, or shortens its step at a trial point): the solve's message.
  template <class Where>
  bool finite_or_noted(bool finite, Where where) {
    if (!finite && non_finite_.empty()) non_finite_ = fmt::format("{} is not finite (evaluation after iteration {})", where(), iterations_);
    return finite;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* g) override {
    return guarded([&] { return grad_f(n, x, g); });
  }
  bool grad_f(Index n, const Number* x, Number* g) {
    Eigen::VectorXd grad;
    p_.gradient(Eigen::Map<const Eigen::VectorXd>(x, n), grad);
    for (Index i = 0; i < n; ++i) g[i] = grad(i);
    return finite_or_noted(grad.allFinite(), [&] {
      Index i = 0;
      while (i + 1 < n && std::isfinite(grad(i))) ++i;
      return fmt::format("the objective's derivative by '{}'", p_.variable_name(int(i)));
    });
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    return guarded([&] { return g_of(n, x, m, g); });
  }
  bool g_of(Index n, const Number* x, Index m, Number* g) {
    Eigen::VectorXd gv;
    p_.constraints(Eigen::Map<const Eigen::VectorXd>(x, n), gv);
    for (Index i = 0; i < m; ++i) g[i] = gv(i);
    return finite_or_noted(gv.allFinite(), [&] {
      Index i = 0;
      while (i + 1 < m && std::isfinite(gv(i))) ++i;
      return fmt::format("the constraint '{}'", p_.constraint_name(int(i)));
    });
  }
  bool eval_jac_g(Index n, const Number* x, bool, Index m, Index, Index* rows, Index* cols, Number* values) override {
    (void)m;
    if (!values) {
      for (std::size_t k = 0; k < rows_.size(); ++k) rows[k] = rows_[k], cols[k] = cols_[k];
      return true;
    }
    return guarded([&] {
      p_.jacobian(Eigen::Map<const Eigen::VectorXd>(x, n), jac_);
      for (std::size_t k = 0; k < rows_.size(); ++k) values[k] = jac_(rows_[k], cols_[k]);
      return finite_or_noted(jac_.allFinite(), [&] {
        Eigen::Index r = 0, c = 0;
        (!jac_.array().isFinite()).cast<int>().maxCoeff(&r, &c);
        return fmt::format("the derivative of '{}' by '{}'", p_.constraint_name(int(r)), p_.variable_name(int(c)));
      });
    });
  }
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Index iter, Number obj, Number inf_pr, Number inf_du, Number,
                             Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = iter;
    if (o_.verbose) fmt::print(stderr, "  ipopt {:4d}  objective {:.8f}  violation {:.3e}  dual {:.3e}\n", iter, obj, inf_pr, inf_du);
    stagnated_ = !stagnation_.update(iter, obj, inf_pr, inf_du, mode == Ipopt::RestorationPhaseMode);
    return !stagnated_;
  }
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number* z_L, const Number* z_U, Index m,
                         const Number*, const Number* lambda, Number obj, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    if (z_L) z_L_ = Eigen::Map<const Eigen::VectorXd>(z_L, n);
    if (z_U) z_U_ = Eigen::Map<const Eigen::VectorXd>(z_U, n);
    if (lambda) lambda_ = Eigen::Map<const Eigen::VectorXd>(lambda, m);
    obj_ = obj;
  }

  NlpProblem& p_;
  SolverOptions o_;
  int iterations_ = 0;
  std::string non_finite_;  // the first value or derivative that was not finite (finite_or_noted)
  StagnationMonitor stagnation_;
  bool stagnated_ = false;
  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;
  Eigen::VectorXd x_, z_L_, z_U_, lambda_;
  double obj_ = 0.0;
  std::vector<int> rows_, cols_;
  Eigen::MatrixXd jac_;
};

// optimize.ipopt passthrough: an integer, else a number, else a string option.
bool set_option(Ipopt::OptionsList& o, const std::string& key, const std::string& value) {
  char* end = nullptr;
  const long i = std::strtol(value.c_str(), &end, 10);
  if (!value.empty() && *end == '\0') return o.SetIntegerValue(key, static_cast<Index>(i));
  const double d = std::strtod(value.c_str(), &end);
  if (!value.empty() && *end == '\0') return o.SetNumericValue(key, d);
  return o.SetStringValue(key, value);
}

}  // namespace

SolveResult solve_ipopt(NlpProblem& problem, const SolverOptions& options) {
  Ipopt::SmartPtr<Adapter> nlp = new Adapter(problem, options);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");  // no banner
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  // The quasi-Newton update as extra rows of one sparse KKT system instead of 2 x 6 right-hand
  // sides per factorisation: the same steps to rounding (Cases I-III: lift-off masses within 3e-14,
  // same iterations) and fewer MUMPS calls; with about 300 path-limit rows (Case II) the solve's
  // IPOPT CPU without the evaluations falls by about a third (docs/architecture.md, "Whole-process speed, session 6").
  app->Options()->SetStringValue("limited_memory_aug_solver", "extended");
  app->Options()->SetNumericValue("tol", options.tolerance);
  app->Options()->SetNumericValue("constr_viol_tol", options.constraint_tolerance);
  // The flight has kinks (drag table, atmosphere layers) that leave ~1e-5 of gradient
  // noise in the dual infeasibility: accept a point that stays at that level while the
  // constraints hold to constr_viol_tol.
  app->Options()->SetNumericValue("acceptable_tol", 1e-4);
  app->Options()->SetIntegerValue("acceptable_iter", 5);
  app->Options()->SetNumericValue("acceptable_constr_viol_tol", options.constraint_tolerance);
  app->Options()->SetIntegerValue("max_iter", options.max_iterations);
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  app->Options()->SetStringValue("nlp_scaling_method", "none");  // the problem scales itself
  SolveResult r;
  r.solver = Solver::ipopt;
  for (const auto& [key, value] : options.ipopt_options)
    if (!set_option(*app->Options(), key, value)) {
      r.message = fmt::format("IPOPT refused the option {}: {}", key, value);
      return r;
    }
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    r.message = "IPOPT failed to initialise";
    return r;
  }
  const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(nlp);
  r.iterations = nlp->iterations_;
  r.x = nlp->x_.size() ? nlp->x_ : problem.initial_point();
  r.constraint_multipliers = nlp->lambda_;
  r.lower_bound_multipliers = nlp->z_L_;
  r.upper_bound_multipliers = nlp->z_U_;
  r.objective = problem.objective(r.x);
  Eigen::VectorXd g, lo, hi;
  problem.constraints(r.x, g);
  problem.constraint_bounds(lo, hi);
  r.max_violation = max_violation(g, lo, hi);
  switch (st) {
    case Ipopt::Solve_Succeeded: r.status = SolveStatus::optimal; break;
    case Ipopt::Solved_To_Acceptable_Level: r.status = SolveStatus::acceptable; break;
    case Ipopt::Infeasible_Problem_Detected:
    case Ipopt::Restoration_Failed: r.status = SolveStatus::infeasible; break;
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Maximum_CpuTime_Exceeded: r.status = SolveStatus::iteration_limit; break;
    default: r.status = SolveStatus::failed; break;
  }
  r.message = fmt::format("IPOPT return status {}", static_cast<int>(st));
  if (st == Ipopt::Invalid_Number_Detected && !nlp->non_finite_.empty())
    r.message = fmt::format("IPOPT stopped at a value that is not a number: {} (IPOPT return status {})", nlp->non_finite_,
                            static_cast<int>(st));
  if (st == Ipopt::User_Requested_Stop && nlp->stagnated_) {
    const auto& s = nlp->stagnation_;
    r.status = SolveStatus::stagnated;
    r.message = fmt::format("no progress in {} iterations since iteration {} (objective {:.6g}, scaled violation {:.3e}): stopped at {}",
                            s.window(), s.last_progress(), s.last_objective(), s.last_violation(), r.iterations);
  }
  if ((r.status == SolveStatus::optimal || r.status == SolveStatus::acceptable) && r.max_violation > 1e-3)  // as in solver_slsqp.cpp
    r.status = SolveStatus::infeasible;
  return r;
}

}  // namespace liftoff::design
