// Optimal staging (problem P_S, Ko et al. section II.A) and top-down stage sizing.
// See docs/models/staging.md for the equations, the brackets of the root searches and the fairing booking.
#include "liftoff/staging/optimal_staging.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace liftoff::staging {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kEps = std::numeric_limits<double>::epsilon();

// Absolute tolerance of the searches over delta-v splits [m/s] (on top of the 2 eps relative one).
constexpr double kDeltaVTolerance = 1e-9;

// ---------------------------------------------------------------------------------------------
// Formatting helpers for the error messages.
std::string fixed3(double v) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(3) << v;
  return os.str();
}

std::string general(double v) {
  std::ostringstream os;
  os << std::setprecision(8) << v;
  return os.str();
}

std::string stage_label(const std::vector<StageSpec>& stages, std::size_t k) {
  return "stage " + std::to_string(k + 1) + " '" + stages[k].name + "' (index " + std::to_string(k) + ")";
}

[[noreturn]] void fail(const char* where, const std::string& what) {
  throw std::invalid_argument(std::string(where) + ": " + what);
}

// ---------------------------------------------------------------------------------------------
// Input validation.
void validate_stages(const char* where, const std::vector<StageSpec>& stages) {
  if (stages.empty()) fail(where, "the stage list is empty (at least one stage is needed)");
  for (std::size_t k = 0; k < stages.size(); ++k) {
    const StageSpec& s = stages[k];
    if (!std::isfinite(s.exhaust_velocity_m_s) || s.exhaust_velocity_m_s <= 0.0) {
      fail(where, stage_label(stages, k) + ": exhaust velocity " + general(s.exhaust_velocity_m_s) +
                      " m/s is not positive (it must be a finite value > 0)");
    }
    if (!std::isfinite(s.structural_fraction) || s.structural_fraction <= 0.0 || s.structural_fraction >= 1.0) {
      fail(where, stage_label(stages, k) + ": structural fraction eps = m_s/(m_s+m_p) = " +
                      general(s.structural_fraction) + " is outside the open interval (0,1)");
    }
  }
}

void validate_payload(const char* where, double payload_mass_kg) {
  if (!std::isfinite(payload_mass_kg) || payload_mass_kg <= 0.0) {
    fail(where, "payload mass " + general(payload_mass_kg) + " kg is not positive (it must be a finite value > 0)");
  }
}

void validate_fairing(const char* where, const std::vector<StageSpec>& stages, const FairingSpec* fairing) {
  if (fairing == nullptr) return;
  if (!std::isfinite(fairing->mass_kg) || fairing->mass_kg < 0.0) {
    fail(where, "fairing mass " + general(fairing->mass_kg) + " kg is negative or not finite");
  }
  if (fairing->stage_index < 0 || static_cast<std::size_t>(fairing->stage_index) >= stages.size()) {
    fail(where, "fairing stage_index " + std::to_string(fairing->stage_index) + " is outside [0, " +
                    std::to_string(stages.size() - 1) + "] (0-based index of the stage that drops it)");
  }
  const double f = fairing->jettison_fraction_of_stage_propellant;
  if (!std::isfinite(f) || f < 0.0 || f > 1.0) {
    fail(where, "fairing jettison fraction of the propellant of " +
                    stage_label(stages, static_cast<std::size_t>(fairing->stage_index)) + " = " + general(f) +
                    " is outside [0,1] (0 = at ignition, 1 = at burnout)");
  }
}

// Ideal delta-v of a stage with infinite propellant: c ln(1/eps).
double stage_bound(const StageSpec& s) { return -s.exhaust_velocity_m_s * std::log(s.structural_fraction); }

// ---------------------------------------------------------------------------------------------
// Brent's root search (Brent 1973, "zeroin"). fa and fb must have opposite signs (or one be zero).
// Either end value may be +-infinity (an end that cannot be evaluated, e.g. an infeasible delta-v): the
// method then bisects until the bracket has finite values at both ends. Interior points must evaluate finite.
// Stops when the bracket is below 4 eps |x| + tol_abs.
template <class F>
double brent_root(F&& f, double a, double b, double fa, double fb, double tol_abs) {
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  double c = a;
  double fc = fa;
  double d = b - a;
  double e = d;
  for (int iter = 0; iter < 500; ++iter) {
    if ((fb > 0.0 && fc > 0.0) || (fb < 0.0 && fc < 0.0)) {
      c = a;
      fc = fa;
      d = e = b - a;
    }
    if (std::fabs(fc) < std::fabs(fb)) {
      a = b;
      b = c;
      c = a;
      fa = fb;
      fb = fc;
      fc = fa;
    }
    const double tol1 = 2.0 * kEps * std::fabs(b) + 0.5 * tol_abs;
    const double xm = 0.5 * (c - b);
    if (std::fabs(xm) <= tol1 || fb == 0.0) return b;
    const bool all_finite = std::isfinite(fa) && std::isfinite(fb) && std::isfinite(fc);
    if (all_finite && std::fabs(e) >= tol1 && std::fabs(fa) > std::fabs(fb)) {
      double p;
      double q;
      const double s = fb / fa;
      if (a == c) {  // secant
        p = 2.0 * xm * s;
        q = 1.0 - s;
      } else {  // inverse quadratic interpolation
        const double qq = fa / fc;
        const double r = fb / fc;
        p = s * (2.0 * xm * qq * (qq - r) - (b - a) * (r - 1.0));
        q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0.0) {
        q = -q;
      } else {
        p = -p;
      }
      const double min1 = 3.0 * xm * q - std::fabs(tol1 * q);
      const double min2 = std::fabs(e * q);
      if (2.0 * p < std::min(min1, min2)) {
        e = d;
        d = p / q;
      } else {
        d = xm;
        e = d;
      }
    } else {  // bisection
      d = xm;
      e = d;
    }
    a = b;
    fa = fb;
    b += (std::fabs(d) > tol1) ? d : std::copysign(tol1, xm);
    fb = f(b);
    if (std::isnan(fb)) throw std::logic_error("liftoff::staging: NaN in a root search (internal error)");
  }
  return b;
}

// ---------------------------------------------------------------------------------------------
// Loss-free optimum of a group of stages [first, last) for a delta-v 0 <= dv < sum of the group's bounds.
// Lagrange condition: mu_k = (c_k - K)/(c_k eps_k), i.e. dv_k = c_k [ln(1/eps_k) + ln(1 - K/c_k)], clamped at
// zero for stages with c_k (1 - eps_k) <= K (KKT of dv_k >= 0).
struct GroupOptimum {
  double K = kNaN;              // Lagrange multiplier [m/s]; d ln(m_i/m_pl)/d dv = 1/K
  double ln_mass_ratio = 0.0;   // ln of the group's (initial mass)/(payload) = sum ln[mu (1-eps)/(1 - mu eps)]
  std::vector<double> dv;       // per stage of the group
};

double group_dv_at(const std::vector<StageSpec>& s, std::size_t first, std::size_t last, double K) {
  double sum = 0.0;
  for (std::size_t k = first; k < last; ++k) {
    const double c = s[k].exhaust_velocity_m_s;
    sum += std::max(0.0, c * (-std::log(s[k].structural_fraction) + std::log1p(-K / c)));
  }
  return sum;
}

GroupOptimum group_optimum(const std::vector<StageSpec>& s, std::size_t first, std::size_t last, double dv) {
  GroupOptimum out;
  double k_max = 0.0;  // the K at which the last stage becomes inactive
  for (std::size_t k = first; k < last; ++k) {
    k_max = std::max(k_max, s[k].exhaust_velocity_m_s * (1.0 - s[k].structural_fraction));
  }
  if (dv <= 0.0) {
    out.K = k_max;
  } else {
    auto f = [&](double K) { return group_dv_at(s, first, last, K) - dv; };
    const double f0 = f(0.0);      // = bound - dv > 0 (checked by the callers)
    const double f1 = f(k_max);    // = -dv < 0 (up to rounding)
    if (f1 >= 0.0) {
      out.K = k_max;
    } else if (f0 <= 0.0) {
      out.K = 0.0;  // not reached for feasible inputs
    } else {
      out.K = brent_root(f, 0.0, k_max, f0, f1, 0.0);
    }
  }
  out.dv.resize(last - first, 0.0);
  for (std::size_t k = first; k < last; ++k) {
    const double c = s[k].exhaust_velocity_m_s;
    const double eps = s[k].structural_fraction;
    const double dvk = std::max(0.0, c * (-std::log(eps) + std::log1p(-out.K / c)));
    out.dv[k - first] = dvk;
    if (dvk > 0.0) {
      // ln[mu(1-eps)/(1-mu eps)] with 1 - mu eps = K/c on the active set
      out.ln_mass_ratio += dvk / c + std::log1p(-eps) - std::log(out.K / c);
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// The stage that drops the fairing. L: mass above the stage without the fairing, F: fairing mass,
// S = m_s + m_p, b = phi (1 - eps) the fraction of S burnt before the jettison.
//   m_i = L + F + S, m_a = L + F + (1 - b) S, m_a - F = L + (1 - b) S, m_f = L + eps S
//   dv = c [ln(m_i/m_a) + ln((m_a - F)/m_f)]   (strictly increasing in S, from 0 to c ln(1/eps))
double fairing_stage_dv(double S, double L, double F, double c, double eps, double phi) {
  const double b = phi * (1.0 - eps);
  const double mi = L + F + S;
  const double dv1 = -c * std::log1p(-b * S / mi);
  const double dv2 = c * std::log1p((1.0 - eps) * (1.0 - phi) * S / (L + eps * S));
  return dv1 + dv2;
}

// Partial derivatives of fairing_stage_dv with respect to S and L (analytic, cancellation-free).
void fairing_stage_partials(double S, double L, double F, double c, double eps, double phi, double& dS,
                            double& dL) {
  const double b = phi * (1.0 - eps);
  const double mi = L + F + S;
  const double ma = L + F + (1.0 - b) * S;
  const double ma_dropped = L + (1.0 - b) * S;
  const double mf = L + eps * S;
  const double w = (1.0 - eps) * (1.0 - phi);  // = 1 - b - eps
  dS = c * (b * (L + F) / (mi * ma) + w * L / (ma_dropped * mf));
  dL = -c * S * (b / (mi * ma) + w / (ma_dropped * mf));
}

// S = m_s + m_p of the fairing stage delivering dv (0 <= dv < c ln(1/eps), checked by the callers).
// Bracket: the stage sized with the fairing dropped at ignition (payload L) delivers no more than dv with the
// fairing carried part of the way, the stage sized carrying the fairing to burnout (payload L + F) no less.
double fairing_stage_mass(double L, double F, double c, double eps, double phi, double dv) {
  if (dv <= 0.0) return 0.0;
  const double e = std::expm1(dv / c);
  const double den = 1.0 - eps - eps * e;  // 1 - eps exp(dv/c) > 0
  const double s_lo = L * e / den;
  const double s_hi = (L + F) * e / den;
  auto g = [&](double S) { return fairing_stage_dv(S, L, F, c, eps, phi) - dv; };
  const double g_lo = g(s_lo);
  if (g_lo >= 0.0) return s_lo;
  const double g_hi = g(s_hi);
  if (g_hi <= 0.0) return s_hi;
  return brent_root(g, s_lo, s_hi, g_lo, g_hi, 0.0);
}

// ---------------------------------------------------------------------------------------------
// The optimum with a fairing on stage j. The stack splits into three groups: B = stages below j (carry the
// fairing as payload), stage j (drops it), U = stages above j (never carry it). For given group delta-v's,
// the lift-off mass is minimised by the plain Lagrange split inside B and inside U (their masses scale with
// their payloads), so  M = R_B(dv_B) * h(L, dv_j),  L = m_PL R_U(dv_U),  h = L + F + S(L, dv_j),
// which leaves at most two free variables (dv_j, dv_U) with dv_B = dv_total - dv_j - dv_U.
struct FairingProblem {
  const std::vector<StageSpec>& s;
  std::size_t n;
  std::size_t j;
  double F;
  double phi;
  double payload;
  double bound_b;  // sum of the bounds of B (0 if empty)
  double bound_j;
  double bound_u;  // sum of the bounds of U (0 if empty)
  bool has_b() const { return j > 0; }
  bool has_u() const { return j + 1 < n; }
};

// d ln(M)/d dv of each group at a feasible split (NaN for an absent group).
struct Marginals {
  double dB = kNaN;
  double dJ = kNaN;
  double dU = kNaN;
};

Marginals marginals(const FairingProblem& P, double dvB, double dvJ, double dvU) {
  Marginals m;
  double L = P.payload;
  double marg_u = kNaN;
  if (P.has_u()) {
    const GroupOptimum gu = group_optimum(P.s, P.j + 1, P.n, dvU);
    L = P.payload * std::exp(gu.ln_mass_ratio);
    marg_u = 1.0 / gu.K;
  }
  const double c = P.s[P.j].exhaust_velocity_m_s;
  const double eps = P.s[P.j].structural_fraction;
  const double S = fairing_stage_mass(L, P.F, c, eps, P.phi, dvJ);
  const double h = L + P.F + S;
  double gS = 0.0;
  double gL = 0.0;
  fairing_stage_partials(S, L, P.F, c, eps, P.phi, gS, gL);
  m.dJ = 1.0 / (gS * h);                       // dS/d dv = 1/G_S
  if (P.has_u()) m.dU = (L * (1.0 - gL / gS) / h) * marg_u;  // dh/dL = 1 + dS/dL = 1 - G_L/G_S
  if (P.has_b()) m.dB = 1.0 / group_optimum(P.s, 0, P.j, dvB).K;
  return m;
}

// Best split of the rest R = dv_total - dv_j between B and U for a given dv_j, with the multiplier nu of
// the split (the derivative of the partially minimised ln M with respect to R) and dJ at that split.
struct InnerSolution {
  double dvB = 0.0;
  double dvU = 0.0;
  double nu = kNaN;
  double dJ = kNaN;
};

InnerSolution inner_split(const FairingProblem& P, double dvJ, double R) {
  InnerSolution out;
  R = std::max(R, 0.0);
  if (!P.has_u() && !P.has_b()) {
    out.dJ = marginals(P, 0.0, dvJ, 0.0).dJ;
    return out;
  }
  if (!P.has_u()) {
    const Marginals m = marginals(P, R, dvJ, 0.0);
    out.dvB = R;
    out.nu = m.dB;
    out.dJ = m.dJ;
    return out;
  }
  if (!P.has_b()) {
    const Marginals m = marginals(P, 0.0, dvJ, R);
    out.dvU = R;
    out.nu = m.dU;
    out.dJ = m.dJ;
    return out;
  }
  if (R == 0.0) {
    const Marginals m = marginals(P, 0.0, dvJ, 0.0);
    out.nu = std::min(m.dB, m.dU);
    out.dJ = m.dJ;
    return out;
  }
  // d(dv_U) = dU - dB is increasing in dv_U; ends at infeasible splits are +-infinity.
  auto d = [&](double dvU) {
    const Marginals m = marginals(P, R - dvU, dvJ, dvU);
    return m.dU - m.dB;
  };
  const bool a_ok = R < P.bound_b;  // dv_U = 0, dv_B = R feasible
  const bool b_ok = R < P.bound_u;  // dv_U = R, dv_B = 0 feasible
  const double a = a_ok ? 0.0 : R - P.bound_b;
  const double b = b_ok ? R : P.bound_u;
  const double da = a_ok ? d(a) : -kInf;
  const double db = b_ok ? d(b) : kInf;
  double dvU;
  if (a_ok && da >= 0.0) {
    dvU = a;
  } else if (b_ok && db <= 0.0) {
    dvU = b;
  } else {
    dvU = brent_root(d, a, b, da, db, kDeltaVTolerance);
  }
  const Marginals m = marginals(P, R - dvU, dvJ, dvU);
  out.dvU = dvU;
  out.dvB = R - dvU;
  if (out.dvU <= 0.0) {
    out.nu = m.dB;
  } else if (out.dvB <= 0.0) {
    out.nu = m.dU;
  } else {
    out.nu = 0.5 * (m.dB + m.dU);
  }
  out.dJ = m.dJ;
  return out;
}

StagingResult optimal_staging_with_fairing(const std::vector<StageSpec>& stages, double total,
                                           double payload, const FairingSpec& fairing) {
  const std::size_t n = stages.size();
  const std::size_t j = static_cast<std::size_t>(fairing.stage_index);
  FairingProblem P{stages, n, j, fairing.mass_kg, fairing.jettison_fraction_of_stage_propellant, payload,
                   0.0, stage_bound(stages[j]), 0.0};
  for (std::size_t k = 0; k < j; ++k) P.bound_b += stage_bound(stages[k]);
  for (std::size_t k = j + 1; k < n; ++k) P.bound_u += stage_bound(stages[k]);

  double dvJ = 0.0;
  if (total > 0.0) {
    if (n == 1) {
      dvJ = total;
    } else {
      // Outer search on dv_j: D(dv_j) = dJ - nu is the derivative of the partially minimised ln M
      // (envelope theorem); it is increasing, -inf / +inf at infeasible ends.
      auto D = [&](double x) {
        const InnerSolution in = inner_split(P, x, total - x);
        return in.dJ - in.nu;
      };
      const double bound_ub = P.bound_b + P.bound_u;
      const bool lo_ok = total < bound_ub;   // dv_j = 0 feasible
      const bool hi_ok = total < P.bound_j;  // dv_j = total feasible
      const double lo = lo_ok ? 0.0 : total - bound_ub;
      const double hi = hi_ok ? total : P.bound_j;
      const double Dlo = lo_ok ? D(lo) : -kInf;
      const double Dhi = hi_ok ? D(hi) : kInf;
      if (lo_ok && Dlo >= 0.0) {
        dvJ = lo;
      } else if (hi_ok && Dhi <= 0.0) {
        dvJ = hi;
      } else {
        dvJ = brent_root(D, lo, hi, Dlo, Dhi, kDeltaVTolerance);
      }
    }
  }
  const InnerSolution in = inner_split(P, dvJ, total - dvJ);

  std::vector<double> dv(n, 0.0);
  if (P.has_b()) {
    const GroupOptimum gb = group_optimum(stages, 0, j, in.dvB);
    for (std::size_t k = 0; k < j; ++k) dv[k] = gb.dv[k];
  }
  dv[j] = dvJ;
  if (P.has_u()) {
    const GroupOptimum gu = group_optimum(stages, j + 1, n, in.dvU);
    for (std::size_t k = j + 1; k < n; ++k) dv[k] = gu.dv[k - j - 1];
  }
  StagingResult result = size_for_stage_delta_v(stages, dv, payload, &fairing);
  // K = 1/alpha, alpha the common marginal d ln M / d dv_k of the stages with dv_k > 0 (groups at dv = 0
  // have a marginal >= alpha, so the minimum over the groups is alpha).
  const Marginals m = marginals(P, in.dvB, dvJ, in.dvU);
  double alpha = m.dJ;
  if (P.has_b()) alpha = std::min(alpha, m.dB);
  if (P.has_u()) alpha = std::min(alpha, m.dU);
  result.lagrange_multiplier_m_s = 1.0 / alpha;
  return result;
}

void check_total_delta_v(const char* where, const std::vector<StageSpec>& stages, double total) {
  if (!std::isfinite(total) || total < 0.0) {
    fail(where, "total delta-v " + general(total) + " m/s is negative or not finite");
  }
  const double bound = group_dv_at(stages, 0, stages.size(), 0.0);
  if (total >= bound) {
    std::string per_stage;
    for (std::size_t k = 0; k < stages.size(); ++k) {
      per_stage += (k ? ", " : "") + stage_label(stages, k) + ": c ln(1/eps) = " + fixed3(stage_bound(stages[k])) +
                   " m/s";
    }
    fail(where, "total delta-v " + fixed3(total) +
                    " m/s cannot be reached: even with infinite propellant the stages give at most the bound "
                    "sum_k c_k ln(1/eps_k) = " +
                    fixed3(bound) + " m/s (" + per_stage + ")");
  }
}

}  // namespace

// -------------------------------------------------------------------------------------------------
StagingResult optimal_staging(const std::vector<StageSpec>& stages, double total_delta_v_m_s,
                              double payload_mass_kg, const FairingSpec* fairing) {
  constexpr const char* where = "optimal_staging";
  validate_stages(where, stages);
  validate_payload(where, payload_mass_kg);
  validate_fairing(where, stages, fairing);
  check_total_delta_v(where, stages, total_delta_v_m_s);

  if (fairing != nullptr && fairing->mass_kg > 0.0) {
    return optimal_staging_with_fairing(stages, total_delta_v_m_s, payload_mass_kg, *fairing);
  }
  const GroupOptimum g = group_optimum(stages, 0, stages.size(), total_delta_v_m_s);
  StagingResult result = size_for_stage_delta_v(stages, g.dv, payload_mass_kg, fairing);
  result.lagrange_multiplier_m_s = g.K;
  return result;
}

StagingResult size_for_stage_delta_v(const std::vector<StageSpec>& stages,
                                     const std::vector<double>& stage_delta_v_m_s, double payload_mass_kg,
                                     const FairingSpec* fairing) {
  constexpr const char* where = "size_for_stage_delta_v";
  validate_stages(where, stages);
  validate_payload(where, payload_mass_kg);
  validate_fairing(where, stages, fairing);
  const std::size_t n = stages.size();
  if (stage_delta_v_m_s.size() != n) {
    fail(where, "got " + std::to_string(stage_delta_v_m_s.size()) + " stage delta-v values for " +
                    std::to_string(n) + " stages");
  }
  for (std::size_t k = 0; k < n; ++k) {
    const double dv = stage_delta_v_m_s[k];
    const StageSpec& s = stages[k];
    if (!std::isfinite(dv) || dv < 0.0) {
      fail(where, stage_label(stages, k) + ": delta-v " + general(dv) + " m/s is negative or not finite");
    }
    const double bound = stage_bound(s);
    const double den = 1.0 - s.structural_fraction - s.structural_fraction * std::expm1(dv / s.exhaust_velocity_m_s);
    if (dv >= bound || !(den > 0.0)) {
      fail(where, stage_label(stages, k) + ": delta-v " + fixed3(dv) +
                      " m/s cannot be reached: the mass ratio exp(dv/c) = " +
                      general(std::exp(dv / s.exhaust_velocity_m_s)) + " must stay below 1/eps = " +
                      general(1.0 / s.structural_fraction) + ", i.e. below the bound c ln(1/eps) = " +
                      fixed3(bound) + " m/s of a stage with infinite propellant");
    }
  }

  StagingResult result;
  result.lagrange_multiplier_m_s = kNaN;
  result.payload_mass_kg = payload_mass_kg;
  result.total_delta_v_m_s = 0.0;
  result.stages.resize(n);
  const bool has_fairing = fairing != nullptr;
  const std::size_t jf = has_fairing ? static_cast<std::size_t>(fairing->stage_index) : n;

  double above = payload_mass_kg;  // m_pl,k: everything stage k lifts, except a fairing it drops itself
  for (std::size_t kk = n; kk-- > 0;) {
    const StageSpec& s = stages[kk];
    const double c = s.exhaust_velocity_m_s;
    const double eps = s.structural_fraction;
    const double dv = stage_delta_v_m_s[kk];
    const double e = std::expm1(dv / c);  // mu - 1
    double S;                             // m_s + m_p
    double lifted;                        // what the stage lifts at ignition
    if (kk == jf) {
      S = fairing_stage_mass(above, fairing->mass_kg, c, eps, fairing->jettison_fraction_of_stage_propellant, dv);
      lifted = above + fairing->mass_kg;
    } else {
      S = above * e / (1.0 - eps - eps * e);  // eq. 4: m_i/m_pl = mu (1-eps)/(1 - mu eps)
      lifted = above;
    }
    StageSizing& out = result.stages[kk];
    out.name = s.name;
    out.delta_v_m_s = dv;
    out.mass_ratio = 1.0 + e;
    out.structural_mass_kg = eps * S;
    out.propellant_mass_kg = (1.0 - eps) * S;
    out.initial_mass_kg = lifted + S;
    out.payload_ratio = (S > 0.0) ? lifted / S : kInf;
    result.total_delta_v_m_s += dv;
    above = out.initial_mass_kg;
  }
  result.liftoff_mass_kg = above;
  return result;
}

}  // namespace liftoff::staging
