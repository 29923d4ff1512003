// Unit tests of liftoff::staging (optimal staging, problem P_S, and top-down stage sizing).
#include "liftoff/staging/optimal_staging.hpp"

#include <gtest/gtest.h>

#include <boost/math/tools/minima.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "kslv2_stages.hpp"

namespace {

using liftoff::staging::FairingSpec;
using liftoff::staging::optimal_staging;
using liftoff::staging::size_for_stage_delta_v;
using liftoff::staging::StageSpec;
using liftoff::staging::StagingResult;

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<StageSpec> kslv2() { return liftoff::test::kslv2_stages(); }

double stage_bound(const StageSpec& s) { return -s.exhaust_velocity_m_s * std::log(s.structural_fraction); }

// Minimisation of a unimodal f on [a, b] by Brent's method (Boost.Math, an implementation independent of
// liftoff's staging code); returns the minimiser, f at it in *fmin. The ends of the interval count too
// (the minimum may sit on the boundary dv_k = 0).
double golden_min(const std::function<double(double)>& f, double a, double b, double* fmin) {
  const auto [x, fx] = boost::math::tools::brent_find_minima(f, a, b, std::numeric_limits<double>::digits / 2);
  double xb = x;
  double fb = fx;
  for (double e : {a, b}) {
    const double fe = f(e);
    if (fe < fb) {
      fb = fe;
      xb = e;
    }
  }
  if (fmin) *fmin = fb;
  return xb;
}

// Lift-off mass for a 3-stage split (dv0, dv1, total - dv0 - dv1); +inf where the split is infeasible.
double liftoff_for_split(const std::vector<StageSpec>& s, double total, double dv0, double dv1, double payload,
                         const FairingSpec* fairing) {
  const std::vector<double> dv{dv0, dv1, total - dv0 - dv1};
  for (std::size_t k = 0; k < 3; ++k) {
    if (dv[k] < 0.0 || dv[k] >= stage_bound(s[k])) return kInf;
  }
  return size_for_stage_delta_v(s, dv, payload, fairing).liftoff_mass_kg;
}

// Independent brute force over the 3-stage split: a coarse grid over the whole feasible triangle to find
// the basin, then a nested golden-section search (outer dv0, inner dv1) in the neighbourhood of the best
// grid point. Uses only size_for_stage_delta_v (no Lagrange multiplier, no root search on K).
struct BruteForce {
  double liftoff_mass_kg;
  double dv0;
  double dv1;
};

BruteForce brute_force_3(const std::vector<StageSpec>& s, double total, double payload, const FairingSpec* fairing) {
  const int n_grid = 120;
  const double h = total / n_grid;
  double best = kInf;
  double b0 = 0.0;
  double b1 = 0.0;
  for (int i = 0; i <= n_grid; ++i) {
    for (int k = 0; k + i <= n_grid; ++k) {
      const double m = liftoff_for_split(s, total, i * h, k * h, payload, fairing);
      if (m < best) {
        best = m;
        b0 = i * h;
        b1 = k * h;
      }
    }
  }
  const double lo0 = std::max(0.0, b0 - 2.0 * h);
  const double hi0 = std::min(total, b0 + 2.0 * h);
  auto inner = [&](double dv0, double* dv1_out) {
    double fmin = kInf;
    const double lo1 = std::max(0.0, b1 - 3.0 * h);
    const double hi1 = std::max(lo1, std::min(total - dv0, b1 + 3.0 * h));
    const double dv1 = golden_min([&](double x) { return liftoff_for_split(s, total, dv0, x, payload, fairing); },
                                  lo1, hi1, &fmin);
    if (dv1_out) *dv1_out = dv1;
    return fmin;
  };
  double fmin = kInf;
  const double dv0 = golden_min([&](double x) { return inner(x, nullptr); }, lo0, hi0, &fmin);
  double dv1 = 0.0;
  inner(dv0, &dv1);
  return {fmin, dv0, dv1};
}

// Ideal increment of the fairing stage recomputed from its masses by the two-jump formula.
double two_jump_delta_v(const liftoff::staging::StageSizing& st, double c, const FairingSpec& f) {
  const double mi = st.initial_mass_kg;
  const double ma = mi - f.jettison_fraction_of_stage_propellant * st.propellant_mass_kg;
  const double mf = mi - st.propellant_mass_kg - f.mass_kg;
  return c * (std::log(mi / ma) + std::log((ma - f.mass_kg) / mf));
}

// Top-down consistency of a sizing (with or without a fairing).
void expect_consistent(const std::vector<StageSpec>& s, const StagingResult& r, double payload,
                       const FairingSpec* fairing) {
  ASSERT_EQ(r.stages.size(), s.size());
  const std::size_t n = s.size();
  const std::size_t jf = fairing ? static_cast<std::size_t>(fairing->stage_index) : n;
  const double fairing_mass = fairing ? fairing->mass_kg : 0.0;
  double sum = payload + fairing_mass;
  double total_dv = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto& st = r.stages[k];
    const double S = st.structural_mass_kg + st.propellant_mass_kg;
    sum += S;
    total_dv += st.delta_v_m_s;
    if (S > 0.0) {
      EXPECT_NEAR(st.structural_mass_kg / S, s[k].structural_fraction, 1e-14) << s[k].name;
    }
    // what the stage lifts at ignition: the stage above, or the payload; plus the fairing while carried
    double lifted = (k + 1 < n) ? r.stages[k + 1].initial_mass_kg : payload;
    if (k == jf) lifted += fairing_mass;
    EXPECT_NEAR(st.initial_mass_kg, lifted + S, 1e-9 * st.initial_mass_kg) << s[k].name;
    const double c = s[k].exhaust_velocity_m_s;
    const double dv = (k == jf) ? two_jump_delta_v(st, c, *fairing)
                                : c * std::log(st.initial_mass_kg / (st.initial_mass_kg - st.propellant_mass_kg));
    EXPECT_NEAR(dv, st.delta_v_m_s, 1e-9 * std::max(1.0, st.delta_v_m_s)) << s[k].name;
    EXPECT_NEAR(st.mass_ratio, std::exp(st.delta_v_m_s / c), 1e-12 * st.mass_ratio) << s[k].name;
    if (S > 0.0) {
      EXPECT_NEAR(st.payload_ratio, lifted / S, 1e-12 * st.payload_ratio) << s[k].name;
    }
  }
  EXPECT_NEAR(r.liftoff_mass_kg, sum, 1e-10 * sum);
  EXPECT_NEAR(r.stages[0].initial_mass_kg, r.liftoff_mass_kg, 1e-12 * r.liftoff_mass_kg);
  EXPECT_NEAR(r.total_delta_v_m_s, total_dv, 1e-9);
  EXPECT_EQ(r.payload_mass_kg, payload);
}

template <class F>
std::string thrown_message(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<nothing thrown>";
}

// ---------------------------------------------------------------------------------------------
TEST(OptimalStaging, IdenticalStagesClosedForm) {
  const double c = 3000.0;
  const double eps = 0.1;
  const double payload = 1000.0;
  for (int n = 1; n <= 4; ++n) {
    const double total = 2500.0 * n;
    std::vector<StageSpec> s(static_cast<std::size_t>(n), StageSpec{"X", c, eps});
    const StagingResult r = optimal_staging(s, total, payload);
    // textbook: equal split, x = exp(dv/(n c)), lambda = (eps x - 1)/(1 - x), m0/m_PL = ((1 + lambda)/lambda)^n
    const double x = std::exp(total / (n * c));
    const double lambda = (eps * x - 1.0) / (1.0 - x);
    const double ratio = std::pow((1.0 + lambda) / lambda, n);
    EXPECT_NEAR(r.liftoff_mass_kg, payload * ratio, 1e-12 * payload * ratio) << n;
    EXPECT_NEAR(payload / r.liftoff_mass_kg, 1.0 / ratio, 1e-12 / ratio) << n;  // payload ratio of the vehicle
    EXPECT_NEAR(r.lagrange_multiplier_m_s, c * (1.0 - eps * x), 1e-9) << n;     // mu = (c - K)/(c eps)
    EXPECT_NEAR(r.total_delta_v_m_s, total, 1e-9 * total);
    EXPECT_EQ(r.payload_mass_kg, payload);
    for (const auto& st : r.stages) {
      EXPECT_NEAR(st.delta_v_m_s, total / n, 1e-9 * total);
      EXPECT_NEAR(st.mass_ratio, x, 1e-12 * x);
      EXPECT_NEAR(st.payload_ratio, lambda, 1e-11 * lambda);
    }
    expect_consistent(s, r, payload, nullptr);
  }
}

TEST(OptimalStaging, KslvMatchesBruteForce) {
  const auto s = kslv2();
  const double total = 9292.0;
  const double payload = 3900.0;  // 3000 kg payload + 900 kg fairing booked as payload
  const StagingResult r = optimal_staging(s, total, payload);
  const BruteForce bf = brute_force_3(s, total, payload, nullptr);
  EXPECT_NEAR(r.liftoff_mass_kg, bf.liftoff_mass_kg, 1e-9 * bf.liftoff_mass_kg);
  EXPECT_LE(r.liftoff_mass_kg, bf.liftoff_mass_kg * (1.0 + 1e-12));
  EXPECT_NEAR(r.stages[0].delta_v_m_s, bf.dv0, 0.05);
  EXPECT_NEAR(r.stages[1].delta_v_m_s, bf.dv1, 0.05);
  EXPECT_NEAR(r.total_delta_v_m_s, total, 1e-9 * total);
  expect_consistent(s, r, payload, nullptr);

  // Lagrange stationarity, analytically: d ln(m0)/d dv_k = 1/(c_k (1 - eps_k mu_k)) is the same for all
  // stages and equals 1/K.
  for (std::size_t k = 0; k < 3; ++k) {
    const double g = 1.0 / (s[k].exhaust_velocity_m_s * (1.0 - s[k].structural_fraction * r.stages[k].mass_ratio));
    EXPECT_NEAR(g * r.lagrange_multiplier_m_s, 1.0, 1e-11) << k;
  }
  // ... and numerically: moving delta-v between any two stages does not change ln(m0) to first order.
  const double h = 0.5;
  for (std::size_t a = 0; a < 3; ++a) {
    for (std::size_t b = a + 1; b < 3; ++b) {
      std::vector<double> dp{r.stages[0].delta_v_m_s, r.stages[1].delta_v_m_s, r.stages[2].delta_v_m_s};
      std::vector<double> dm = dp;
      dp[a] += h;
      dp[b] -= h;
      dm[a] -= h;
      dm[b] += h;
      const double dlnm = (std::log(size_for_stage_delta_v(s, dp, payload).liftoff_mass_kg) -
                           std::log(size_for_stage_delta_v(s, dm, payload).liftoff_mass_kg)) /
                          (2.0 * h);
      EXPECT_LT(std::fabs(dlnm) * r.lagrange_multiplier_m_s, 1e-8) << a << " " << b;
    }
  }
  // the published Table 2 masses sit close to (not at) the loss-free optimum: sanity of magnitude
  EXPECT_GT(r.liftoff_mass_kg, 150000.0);
  EXPECT_LT(r.liftoff_mass_kg, 250000.0);
}

TEST(OptimalStaging, SmallTotalDeactivatesStages) {
  // KKT of dv_k >= 0: for small totals only the stages with the largest c (1 - eps) fly
  const auto s = kslv2();
  const double payload = 3900.0;
  {
    const StagingResult r = optimal_staging(s, 100.0, payload);
    EXPECT_EQ(r.stages[0].delta_v_m_s, 0.0);
    EXPECT_EQ(r.stages[1].delta_v_m_s, 0.0);
    EXPECT_NEAR(r.stages[2].delta_v_m_s, 100.0, 1e-9);
    EXPECT_EQ(r.stages[0].propellant_mass_kg, 0.0);
    EXPECT_EQ(r.stages[0].payload_ratio, kInf);
    expect_consistent(s, r, payload, nullptr);
  }
  for (double total : {100.0, 700.0, 1500.0}) {
    const StagingResult r = optimal_staging(s, total, payload);
    const BruteForce bf = brute_force_3(s, total, payload, nullptr);
    EXPECT_NEAR(r.liftoff_mass_kg, bf.liftoff_mass_kg, 1e-9 * bf.liftoff_mass_kg) << total;
    EXPECT_LE(r.liftoff_mass_kg, bf.liftoff_mass_kg * (1.0 + 1e-12)) << total;
    EXPECT_NEAR(r.total_delta_v_m_s, total, 1e-9 * total);
  }
  // zero total: nothing to size, K at the activation of the first stage
  const StagingResult z = optimal_staging(s, 0.0, payload);
  EXPECT_EQ(z.liftoff_mass_kg, payload);
  EXPECT_NEAR(z.lagrange_multiplier_m_s, 3188.0 * (1.0 - 1800.0 / 12600.0), 1e-9);
}

TEST(StageSizing, TopDownConsistency) {
  const auto s = kslv2();
  const std::vector<double> dv{3296.0, 2860.0, 3136.0};
  const StagingResult r = size_for_stage_delta_v(s, dv, 3900.0);
  EXPECT_TRUE(std::isnan(r.lagrange_multiplier_m_s));
  expect_consistent(s, r, 3900.0, nullptr);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(r.stages[k].delta_v_m_s, dv[k]);
  // eq. 4 by hand for the top stage
  const double mu = std::exp(3136.0 / 3188.0);
  const double eps = 1800.0 / 12600.0;
  EXPECT_NEAR(r.stages[2].initial_mass_kg, 3900.0 * mu * (1.0 - eps) / (1.0 - mu * eps), 1e-9);
  // a stage with dv = 0 is massless
  const StagingResult z = size_for_stage_delta_v(s, {3296.0, 0.0, 3136.0}, 3900.0);
  EXPECT_EQ(z.stages[1].structural_mass_kg, 0.0);
  EXPECT_EQ(z.stages[1].initial_mass_kg, z.stages[2].initial_mass_kg);
  expect_consistent(s, z, 3900.0, nullptr);
}

TEST(StageSizing, FairingTwoJump) {
  const auto s = kslv2();
  const std::vector<double> dv{3296.0, 2860.0, 3136.0};
  const double payload = 3000.0;
  for (int j = 0; j < 3; ++j) {
    for (double phi : {0.0, 0.25, 0.43, 0.8, 1.0}) {
      const FairingSpec f{900.0, j, phi};
      const StagingResult r = size_for_stage_delta_v(s, dv, payload, &f);
      expect_consistent(s, r, payload, &f);  // includes the two-jump dv of stage j from its masses
      const auto& st = r.stages[static_cast<std::size_t>(j)];
      EXPECT_NEAR(two_jump_delta_v(st, s[static_cast<std::size_t>(j)].exhaust_velocity_m_s, f), dv[j], 1e-9 * dv[j]);
    }
  }
  // limits: dropped at ignition = stage sized for the payload without the fairing; at burnout = with it
  const StagingResult none = size_for_stage_delta_v(s, dv, payload);
  const StagingResult booked = size_for_stage_delta_v(s, dv, payload + 900.0);
  const FairingSpec at_ignition{900.0, 2, 0.0};
  const FairingSpec at_burnout{900.0, 2, 1.0};
  const StagingResult r0 = size_for_stage_delta_v(s, dv, payload, &at_ignition);
  const StagingResult r1 = size_for_stage_delta_v(s, dv, payload, &at_burnout);
  EXPECT_NEAR(r0.stages[2].propellant_mass_kg, none.stages[2].propellant_mass_kg, 1e-9);
  EXPECT_NEAR(r1.stages[2].propellant_mass_kg, booked.stages[2].propellant_mass_kg, 1e-9);
  EXPECT_NEAR(r1.liftoff_mass_kg, booked.liftoff_mass_kg, 1e-9 * booked.liftoff_mass_kg);
  EXPECT_NEAR(r0.liftoff_mass_kg, none.liftoff_mass_kg + 900.0 * booked.liftoff_mass_kg / booked.stages[2].initial_mass_kg,
              1e-9 * r0.liftoff_mass_kg);
  // dropping it later costs more: the propellant of the fairing stage grows with the jettison fraction
  const FairingSpec mid{900.0, 1, 0.5};
  const FairingSpec late{900.0, 1, 0.9};
  EXPECT_LT(size_for_stage_delta_v(s, dv, payload, &mid).stages[1].propellant_mass_kg,
            size_for_stage_delta_v(s, dv, payload, &late).stages[1].propellant_mass_kg);
}

TEST(OptimalStaging, FairingOptimumMatchesBruteForce) {
  const auto s = kslv2();
  const double total = 9292.0;
  const double payload = 3000.0;
  for (const FairingSpec f : {FairingSpec{900.0, 1, 0.43}, FairingSpec{900.0, 0, 0.7}, FairingSpec{900.0, 2, 0.2},
                              FairingSpec{20000.0, 1, 0.9}}) {
    const StagingResult r = optimal_staging(s, total, payload, &f);
    const BruteForce bf = brute_force_3(s, total, payload, &f);
    EXPECT_NEAR(r.liftoff_mass_kg, bf.liftoff_mass_kg, 1e-9 * bf.liftoff_mass_kg) << f.stage_index;
    EXPECT_LE(r.liftoff_mass_kg, bf.liftoff_mass_kg * (1.0 + 1e-12)) << f.stage_index;
    EXPECT_NEAR(r.total_delta_v_m_s, total, 1e-8 * total);
    expect_consistent(s, r, payload, &f);
    // better than (or equal to) sizing the plain Lagrange split with the fairing booked
    const StagingResult plain = optimal_staging(s, total, payload + f.mass_kg);
    std::vector<double> dv;
    for (const auto& st : plain.stages) dv.push_back(st.delta_v_m_s);
    EXPECT_LE(r.liftoff_mass_kg, size_for_stage_delta_v(s, dv, payload, &f).liftoff_mass_kg * (1.0 + 1e-12));
  }
}

TEST(OptimalStaging, FairingLimitsReduceToPlain) {
  const auto s = kslv2();
  const double total = 9292.0;
  const double payload = 3000.0;
  const StagingResult plain = optimal_staging(s, total, payload);
  const StagingResult plain_booked = optimal_staging(s, total, payload + 900.0);
  // a massless fairing changes nothing
  const FairingSpec massless{0.0, 1, 0.5};
  EXPECT_NEAR(optimal_staging(s, total, payload, &massless).liftoff_mass_kg, plain.liftoff_mass_kg,
              1e-12 * plain.liftoff_mass_kg);
  // dropped at the top stage's burnout = booked as payload
  const FairingSpec top_burnout{900.0, 2, 1.0};
  const StagingResult t = optimal_staging(s, total, payload, &top_burnout);
  EXPECT_NEAR(t.liftoff_mass_kg, plain_booked.liftoff_mass_kg, 1e-11 * plain_booked.liftoff_mass_kg);
  EXPECT_NEAR(t.lagrange_multiplier_m_s, plain_booked.lagrange_multiplier_m_s, 1e-6);
  // dropped at the first stage's ignition = not carried (but on the pad at lift-off)
  const FairingSpec first_ignition{900.0, 0, 0.0};
  EXPECT_NEAR(optimal_staging(s, total, payload, &first_ignition).liftoff_mass_kg, plain.liftoff_mass_kg + 900.0,
              1e-11 * plain.liftoff_mass_kg);
  // dropped at burnout of stage k = dropped at ignition of stage k + 1
  const FairingSpec b0{900.0, 0, 1.0};
  const FairingSpec i1{900.0, 1, 0.0};
  const StagingResult rb = optimal_staging(s, total, payload, &b0);
  const StagingResult ri = optimal_staging(s, total, payload, &i1);
  EXPECT_NEAR(rb.liftoff_mass_kg, ri.liftoff_mass_kg, 1e-11 * ri.liftoff_mass_kg);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(rb.stages[k].delta_v_m_s, ri.stages[k].delta_v_m_s, 1e-5);
  // single stage with a fairing: the whole delta-v on that stage
  const std::vector<StageSpec> one{{"only", 3000.0, 0.1}};
  const FairingSpec f1{100.0, 0, 0.5};
  const StagingResult r1 = optimal_staging(one, 4000.0, 500.0, &f1);
  EXPECT_NEAR(r1.stages[0].delta_v_m_s, 4000.0, 1e-9);
  expect_consistent(one, r1, 500.0, &f1);
}

TEST(OptimalStaging, InfeasibleDeltaVThrowsWithBound) {
  const auto s = kslv2();
  double bound = 0.0;
  for (const auto& st : s) bound += stage_bound(st);
  const std::string bound_int = std::to_string(static_cast<long>(std::floor(bound)));
  for (double total : {bound + 1.0, bound, 30000.0}) {
    EXPECT_THROW(optimal_staging(s, total, 3900.0), std::invalid_argument);
    const std::string msg = thrown_message([&] { optimal_staging(s, total, 3900.0); });
    EXPECT_NE(msg.find("bound"), std::string::npos) << msg;
    EXPECT_NE(msg.find(bound_int), std::string::npos) << msg;
    const FairingSpec f{900.0, 1, 0.5};
    EXPECT_THROW(optimal_staging(s, total, 3000.0, &f), std::invalid_argument);
  }
  // just below the bound is feasible (if heavy)
  EXPECT_NO_THROW(optimal_staging(s, bound - 50.0, 3900.0));
  // per stage in the sizing: dv_k >= c_k ln(1/eps_k)
  const double b2 = stage_bound(s[1]);
  const std::string msg = thrown_message([&] { size_for_stage_delta_v(s, {3000.0, b2 + 10.0, 3000.0}, 3900.0); });
  EXPECT_NE(msg.find("bound"), std::string::npos) << msg;
  EXPECT_NE(msg.find(std::to_string(static_cast<long>(std::floor(b2)))), std::string::npos) << msg;
  EXPECT_NE(msg.find("'S2'"), std::string::npos) << msg;
  const FairingSpec f{900.0, 1, 0.5};
  EXPECT_THROW(size_for_stage_delta_v(s, {3000.0, b2, 3000.0}, 3000.0, &f), std::invalid_argument);
}

TEST(OptimalStaging, InvalidInputsThrow) {
  auto with_eps = [](double eps) {
    auto s = kslv2();
    s[1].structural_fraction = eps;
    return s;
  };
  for (double eps : {0.0, 1.0, -0.1, 1.5, std::nan("")}) {
    const auto s = with_eps(eps);
    const std::string msg = thrown_message([&] { optimal_staging(s, 9292.0, 3900.0); });
    EXPECT_NE(msg.find("structural fraction"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'S2'"), std::string::npos) << msg;
    EXPECT_THROW(size_for_stage_delta_v(s, {3000.0, 3000.0, 3000.0}, 3900.0), std::invalid_argument);
  }
  auto s = kslv2();
  s[0].exhaust_velocity_m_s = 0.0;
  EXPECT_NE(thrown_message([&] { optimal_staging(s, 9292.0, 3900.0); }).find("exhaust velocity"), std::string::npos);
  s[0].exhaust_velocity_m_s = -2923.0;
  EXPECT_THROW(optimal_staging(s, 9292.0, 3900.0), std::invalid_argument);

  const auto k = kslv2();
  EXPECT_NE(thrown_message([&] { optimal_staging({}, 9292.0, 3900.0); }).find("empty"), std::string::npos);
  EXPECT_THROW(size_for_stage_delta_v({}, {}, 3900.0), std::invalid_argument);
  EXPECT_NE(thrown_message([&] { optimal_staging(k, 9292.0, 0.0); }).find("payload"), std::string::npos);
  EXPECT_THROW(optimal_staging(k, 9292.0, -1.0), std::invalid_argument);
  EXPECT_THROW(size_for_stage_delta_v(k, {3000.0, 3000.0, 3000.0}, 0.0), std::invalid_argument);
  EXPECT_NE(thrown_message([&] { optimal_staging(k, -1.0, 3900.0); }).find("negative"), std::string::npos);
  EXPECT_NE(thrown_message([&] { size_for_stage_delta_v(k, {3000.0, -1.0, 3000.0}, 3900.0); }).find("'S2'"),
            std::string::npos);
  EXPECT_THROW(size_for_stage_delta_v(k, {3000.0, 3000.0}, 3900.0), std::invalid_argument);

  const FairingSpec bad_index{900.0, 3, 0.5};
  const FairingSpec bad_index_neg{900.0, -1, 0.5};
  const FairingSpec bad_fraction{900.0, 1, 1.2};
  const FairingSpec bad_fraction_neg{900.0, 1, -0.1};
  const FairingSpec bad_mass{-900.0, 1, 0.5};
  for (const FairingSpec* f : {&bad_index, &bad_index_neg, &bad_fraction, &bad_fraction_neg, &bad_mass}) {
    EXPECT_THROW(optimal_staging(k, 9292.0, 3000.0, f), std::invalid_argument);
    EXPECT_THROW(size_for_stage_delta_v(k, {3000.0, 3000.0, 3000.0}, 3000.0, f), std::invalid_argument);
  }
  EXPECT_NE(thrown_message([&] { optimal_staging(k, 9292.0, 3000.0, &bad_fraction); }).find("fraction"),
            std::string::npos);
}

}  // namespace
