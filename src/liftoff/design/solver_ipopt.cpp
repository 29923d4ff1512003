// IPOPT adapter (Debian coinor-libipopt-dev): interior point, limited-memory Hessian.
#include <IpIpoptApplication.hpp>
#include <IpRegOptions.hpp>
#include <IpTNLP.hpp>
#include <fmt/core.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

#include "liftoff/design/interrupt.hpp"
#include "liftoff/design/nlp.hpp"
#include "liftoff/design/optimality_check.hpp"
#include "liftoff/design/solver_options.hpp"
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
  bool eval_jac_g(Index n, const Number* x, bool, Index, Index, Index* rows, Index* cols, Number* values) override {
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
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Index iter, Number obj, Number inf_pr, Number inf_du, Number mu,
                             Number d_norm, Number, Number, Number alpha_pr, Index ls_trials, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = iter;
    history_.push_back({iter, obj, inf_pr, inf_du, mu, d_norm, alpha_pr, ls_trials, mode == Ipopt::RestorationPhaseMode});
    if (o_.verbose) fmt::print(stderr, "  ipopt {:4d}  objective {:.8f}  violation {:.3e}  dual {:.3e}\n", iter, obj, inf_pr, inf_du);
    stagnated_ = !stagnation_.update(iter, obj, inf_pr, inf_du, mode == Ipopt::RestorationPhaseMode);
    interrupted_ = interrupt_requested();  // SIGINT or SIGTERM (design/interrupt.hpp): stop at this iterate
    return !stagnated_ && !interrupted_;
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
  std::vector<IterationRecord> history_;
  std::string non_finite_;  // the first value or derivative that was not finite (finite_or_noted)
  StagnationMonitor stagnation_;
  bool stagnated_ = false;
  bool interrupted_ = false;
  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;
  Eigen::VectorXd x_, z_L_, z_U_, lambda_;
  double obj_ = 0.0;
  std::vector<int> rows_, cols_;
  Eigen::MatrixXd jac_;
};

// One option set, its refusal in words (IPOPT's SetOption returns false and prints nothing at print_level 0).
std::string set_checked(Ipopt::OptionsList& o, const AllowedOption& row, const std::string& value) {
  std::string why;
  const auto v = checked_ipopt_value(row, value, why);
  if (!v) return fmt::format("optimize.ipopt.{}: {}", row.name, why);
  bool ok = false;
  switch (row.type) {
    case OptionType::number: ok = o.SetNumericValue(std::string(row.name), std::strtod(v->c_str(), nullptr)); break;
    case OptionType::integer: ok = o.SetIntegerValue(std::string(row.name), static_cast<Index>(std::strtol(v->c_str(), nullptr, 10))); break;
    case OptionType::word: ok = o.SetStringValue(std::string(row.name), *v); break;
  }
  return ok ? std::string() : fmt::format("IPOPT refused optimize.ipopt.{}: {}", row.name, *v);
}

// liftoff's settings, then the mission's allowed options (design/solver_options.hpp): the first
// refusal in words, or empty. IPOPT's options file is never read (option_file_name empty).
std::string configure(Ipopt::OptionsList& o, const SolverOptions& options) {
  bool ok = o.SetStringValue("option_file_name", "");  // no ipopt.opt from the working folder (issue 24)
  ok = o.SetIntegerValue("print_level", 0) && ok;
  ok = o.SetStringValue("sb", "yes") && ok;  // no banner
  ok = o.SetStringValue("hessian_approximation", "limited-memory") && ok;
  // The quasi-Newton update as extra rows of one sparse KKT system instead of 2 x 6 right-hand
  // sides per factorisation: the same steps to rounding (Cases I-III: lift-off masses within 3e-14,
  // same iterations) and fewer MUMPS calls; with about 300 path-limit rows (Case II) the solve's
  // IPOPT CPU without the evaluations falls by about a third (docs/architecture.md, "Whole-process speed, session 6").
  ok = o.SetStringValue("limited_memory_aug_solver", "extended") && ok;
  ok = o.SetNumericValue("tol", options.tolerance) && ok;
  ok = o.SetNumericValue("constr_viol_tol", options.constraint_tolerance) && ok;
  // The flight has kinks (drag table, atmosphere layers) that leave ~1e-5 of gradient
  // noise in the dual infeasibility: accept a point that stays at that level while the
  // constraints hold to constr_viol_tol.
  ok = o.SetNumericValue("acceptable_tol", 1e-4) && ok;
  ok = o.SetIntegerValue("acceptable_iter", 5) && ok;
  ok = o.SetNumericValue("acceptable_constr_viol_tol", options.constraint_tolerance) && ok;
  ok = o.SetIntegerValue("max_iter", options.max_iterations) && ok;
  ok = o.SetStringValue("mu_strategy", "adaptive") && ok;
  ok = o.SetStringValue("nlp_scaling_method", "none") && ok;  // the problem scales itself
  if (!ok) return fmt::format("IPOPT refused liftoff's own settings (tolerance {:g}, max_iter {})", options.tolerance, options.max_iterations);
  for (const auto& [key, value] : options.ipopt_options) {  // checked at load time too (io/optimize_settings.cpp)
    const AllowedOption* row = find_ipopt_option(key);
    if (!row) return ipopt_option_refusal(key);
    if (std::string why = set_checked(o, *row, value); !why.empty()) return why;
  }
  return {};
}

SolveStatus status_of(Ipopt::ApplicationReturnStatus st) {
  switch (st) {
    case Ipopt::Solve_Succeeded: return SolveStatus::optimal;
    case Ipopt::Solved_To_Acceptable_Level: return SolveStatus::acceptable;
    case Ipopt::Infeasible_Problem_Detected:
    case Ipopt::Restoration_Failed: return SolveStatus::infeasible;
    case Ipopt::Maximum_Iterations_Exceeded:
    case Ipopt::Maximum_CpuTime_Exceeded: return SolveStatus::iteration_limit;
    default: return SolveStatus::failed;
  }
}

// The point, objective and violation of a solve (the starting point when IPOPT returned none).
void finish(SolveResult& r, NlpProblem& problem, const Adapter& nlp) {
  r.iterations = nlp.iterations_;
  r.history = nlp.history_;
  r.x = nlp.x_.size() ? nlp.x_ : problem.initial_point();
  r.constraint_multipliers = nlp.lambda_;
  r.lower_bound_multipliers = nlp.z_L_;
  r.upper_bound_multipliers = nlp.z_U_;
  Eigen::VectorXd g, lo, hi;
  try {
    r.objective = problem.objective(r.x);
    problem.constraints(r.x, g);
    problem.constraint_bounds(lo, hi);
    r.max_violation = max_violation(g, lo, hi);
  } catch (const std::exception& e) {  // a starting point whose flight fails
    r.objective = std::numeric_limits<double>::quiet_NaN();
    r.max_violation = std::numeric_limits<double>::infinity();
    if (r.status == SolveStatus::optimal || r.status == SolveStatus::acceptable) r.status = SolveStatus::failed;
    r.message += fmt::format(" (the returned point does not evaluate: {})", e.what());
  }
}

// Why IPOPT stopped, in words, for the statuses liftoff tells apart.
void explain(SolveResult& r, Ipopt::ApplicationReturnStatus st, const Adapter& nlp) {
  r.message = fmt::format("IPOPT return status {}", static_cast<int>(st));
  if (st == Ipopt::Invalid_Number_Detected && !nlp.non_finite_.empty())
    r.message = fmt::format("IPOPT stopped at a value that is not a number: {} (IPOPT return status {})", nlp.non_finite_,
                            static_cast<int>(st));
  if (st == Ipopt::User_Requested_Stop && nlp.interrupted_) {
    r.status = SolveStatus::failed;
    r.message = fmt::format("interrupted by signal {} at iteration {} (design/interrupt.hpp)", interrupt_signal(), nlp.iterations_);
  } else if (st == Ipopt::User_Requested_Stop && nlp.stagnated_) {
    const auto& s = nlp.stagnation_;
    r.status = SolveStatus::stagnated;
    r.message = fmt::format("no progress in {} iterations since iteration {} (objective {:.6g}, scaled violation {:.3e}): stopped at {}",
                            s.window(), s.last_progress(), s.last_objective(), s.last_violation(), nlp.iterations_);
  }
}

// Why a row of the allow-list is not within IPOPT's registration of the option (empty: it is):
// its type, the ends of its range, its words.
std::string mismatch(const AllowedOption& row, const Ipopt::RegisteredOption& o) {
  switch (row.type) {
    case OptionType::word:
      if (o.Type() != Ipopt::OT_String) return "not a string option in IPOPT";
      for (const auto w : allowed_words(row))
        if (!o.IsValidStringSetting(std::string(w))) return fmt::format("IPOPT does not accept '{}'", w);
      return {};
    case OptionType::integer:
      if (o.Type() != Ipopt::OT_Integer) return "not an integer option in IPOPT";
      if (!o.IsValidIntegerSetting(Index(row.min)) || !o.IsValidIntegerSetting(Index(row.max))) return "range outside IPOPT's";
      return {};
    case OptionType::number: {
      if (o.Type() != Ipopt::OT_Number) return "not a numeric option in IPOPT";
      const double lo = row.min_open ? std::nextafter(row.min, row.max) : row.min;
      const double hi = row.max_open ? std::nextafter(row.max, row.min) : row.max;
      if (!o.IsValidNumberSetting(lo) || !o.IsValidNumberSetting(hi)) return "range outside IPOPT's";
      return {};
    }
  }
  return "unknown type";
}

}  // namespace

// IPOPT 3.11 with MUMPS is not thread-safe: two solves at once in one process crash inside MUMPS
// (docs/trade-studies.md). Concurrent solves from threads (a Python ThreadPoolExecutor, a Dask
// worker with several threads) therefore run one at a time behind this process-wide lock (issue 28).
static std::mutex& ipopt_lock() {
  static std::mutex m;
  return m;
}

SolveResult solve_ipopt(NlpProblem& problem, const SolverOptions& options) {
  const std::lock_guard<std::mutex> one_at_a_time(ipopt_lock());
  Ipopt::SmartPtr<Adapter> nlp = new Adapter(problem, options);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  SolveResult r;
  r.solver = Solver::ipopt;
  // A refused option or a failed initialisation ends the solve as failed with its reason, at the
  // starting point: never a solve with a half-configured application (issue 24).
  r.message = configure(*app->Options(), options);
  if (r.message.empty() && app->Initialize(std::string()) != Ipopt::Solve_Succeeded) r.message = "IPOPT failed to initialise";
  if (!r.message.empty()) {
    finish(r, problem, *nlp);
    return r;
  }
  const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(nlp);
  r.status = status_of(st);
  explain(r, st, *nlp);
  finish(r, problem, *nlp);
  if ((r.status == SolveStatus::optimal || r.status == SolveStatus::acceptable) && r.max_violation > 1e-3)  // as in solver_slsqp.cpp
    r.status = SolveStatus::infeasible;
  verify_converged(problem, r, nlp->obj_, options.verbose);  // design/optimality_check.hpp
  return r;
}

// The allow-list against IPOPT's own registered options: each row an option of IPOPT's, of the
// same type, its range inside IPOPT's and its words among IPOPT's (tests/unit/test_solver_options.cpp).
std::string ipopt_row_mismatch(const AllowedOption& row) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  const auto o = app->RegOptions()->GetOption(std::string(row.name));
  return Ipopt::IsValid(o) ? mismatch(row, *o) : "not an IPOPT option";
}

std::vector<std::string> ipopt_table_mismatches() {
  std::vector<std::string> out;
  for (const AllowedOption& row : ipopt_allowed_options())
    if (std::string why = ipopt_row_mismatch(row); !why.empty()) out.push_back(fmt::format("{}: {}", row.name, why));
  return out;
}

}  // namespace liftoff::design
