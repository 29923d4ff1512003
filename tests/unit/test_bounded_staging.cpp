// P_S with a thrust-to-weight condition (bounds on the stages' masses at ignition), against a brute-force
// search over the delta-v split that uses only the top-down sizing (size_for_stage_delta_v).
#include "liftoff/staging/bounded_staging.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "kslv2_stages.hpp"

namespace {

using liftoff::staging::FairingSpec;
using liftoff::staging::max_delta_v_for_mass;
using liftoff::staging::optimal_staging;
using liftoff::staging::optimal_staging_bounded;
using liftoff::staging::size_for_stage_delta_v;
using liftoff::staging::StageSpec;
using liftoff::staging::StagingResult;

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<StageSpec> kslv2() { return liftoff::test::kslv2_stages(); }

// Lift-off mass of the split (dv0, dv1, total - dv0 - dv1); +inf where infeasible or a bound is exceeded.
double bounded_mass(const std::vector<StageSpec>& s, double total, double dv0, double dv1, double payload,
                    const FairingSpec* f, const std::vector<double>& bound) {
  const std::vector<double> dv{dv0, dv1, total - dv0 - dv1};
  for (std::size_t k = 0; k < 3; ++k)
    if (dv[k] < 0.0 || dv[k] >= -s[k].exhaust_velocity_m_s * std::log(s[k].structural_fraction)) return kInf;
  try {
    const StagingResult r = size_for_stage_delta_v(s, dv, payload, f);
    for (std::size_t k = 0; k < 3; ++k)
      if (r.stages[k].initial_mass_kg > bound[k]) return kInf;
    return r.liftoff_mass_kg;
  } catch (const std::invalid_argument&) {
    return kInf;
  }
}

// Grid over the split triangle, then five zooms (x 1/10) of a 41 x 41 grid around the best point.
double brute_force(const std::vector<StageSpec>& s, double total, double payload, const FairingSpec* f,
                   const std::vector<double>& bound) {
  const int n = 200;
  double h = total / n;
  double best = kInf, b0 = 0, b1 = 0;
  for (int i = 0; i <= n; ++i)
    for (int k = 0; i + k <= n; ++k) {
      const double m = bounded_mass(s, total, i * h, k * h, payload, f, bound);
      if (m < best) best = m, b0 = i * h, b1 = k * h;
    }
  for (int zoom = 0; zoom < 5; ++zoom) {
    const double c0 = b0, c1 = b1, step = 2 * h / 20;
    for (int i = -20; i <= 20; ++i)
      for (int k = -20; k <= 20; ++k) {
        const double m = bounded_mass(s, total, c0 + i * step, c1 + k * step, payload, f, bound);
        if (m < best) best = m, b0 = c0 + i * step, b1 = c1 + k * step;
      }
    h /= 10;
  }
  return best;
}

TEST(BoundedStaging, InactiveBoundsGiveThePlainOptimum) {
  const auto s = kslv2();
  const FairingSpec f{900.0, 1, 0.43};
  const StagingResult plain = optimal_staging(s, 9292.0, 3000.0, &f);
  const StagingResult r = optimal_staging_bounded(s, 9292.0, 3000.0, &f, {kInf, 1e9, 1e9});
  EXPECT_EQ(r.liftoff_mass_kg, plain.liftoff_mass_kg);
  EXPECT_TRUE(r.active_ignition_bounds.empty());
}

TEST(BoundedStaging, MatchesBruteForce) {
  const auto s = kslv2();
  const double total = 9292.0, payload = 3000.0;
  for (const bool with_fairing : {false, true}) {
    const FairingSpec f{900.0, 1, 0.43};
    const FairingSpec* fp = with_fairing ? &f : nullptr;
    const StagingResult plain = optimal_staging(s, total, payload, fp);
    const double m1 = plain.stages[1].initial_mass_kg, m2 = plain.stages[2].initial_mass_kg;
    // Bound stage 3 only, stage 2 only, both (each below the plain optimum's mass, so each binds).
    const std::vector<std::vector<double>> cases = {
        {kInf, kInf, 0.7 * m2}, {kInf, 0.8 * m1, kInf}, {kInf, 0.9 * m1, 0.6 * m2}, {kInf, 0.6 * m1, 0.9 * m2}};
    for (const auto& bound : cases) {
      const StagingResult r = optimal_staging_bounded(s, total, payload, fp, bound);
      const double bf = brute_force(s, total, payload, fp, bound);
      SCOPED_TRACE(testing::Message() << "fairing " << with_fairing << " bounds " << bound[1] << " " << bound[2]);
      EXPECT_FALSE(r.active_ignition_bounds.empty());
      for (std::size_t k = 0; k < 3; ++k) EXPECT_LE(r.stages[k].initial_mass_kg, bound[k] * (1 + 1e-9));
      EXPECT_NEAR(r.total_delta_v_m_s, total, 1e-6);
      // No feasible split found by the search is lighter, and the search comes within 1e-6 of it.
      EXPECT_GE(bf, r.liftoff_mass_kg * (1 - 1e-9));
      EXPECT_LE(bf, r.liftoff_mass_kg * (1 + 1e-6));
      EXPECT_GT(r.liftoff_mass_kg, plain.liftoff_mass_kg);  // a binding bound costs mass
    }
  }
}

TEST(BoundedStaging, MaxDeltaVIsTheInverseOfTheMinimumMass) {
  const auto s = kslv2();
  const FairingSpec f{900.0, 1, 0.43};
  for (const double dv : {3000.0, 7000.0, 9292.0}) {
    const double m = optimal_staging(s, dv, 3000.0, &f).liftoff_mass_kg;
    EXPECT_NEAR(max_delta_v_for_mass(s, m, 3000.0, &f), dv, 1e-6 * dv);
  }
  EXPECT_EQ(max_delta_v_for_mass(s, 3500.0, 3000.0, &f), 0.0);  // payload and fairing alone are heavier
}

TEST(BoundedStaging, UnreachableBoundsThrow) {
  const auto s = kslv2();
  EXPECT_THROW(optimal_staging_bounded(s, 9292.0, 3000.0, nullptr, {kInf, 4000.0, 3500.0}), std::invalid_argument);
  EXPECT_THROW(optimal_staging_bounded(s, 9292.0, 3000.0, nullptr, {kInf, 1e9}), std::invalid_argument);
}

}  // namespace
