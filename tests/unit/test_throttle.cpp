// Throttle nodes of liquid stages (issue 11, docs/models/throttle.md): the closed forms against
// quadrature, a throttled flight against the rocket equation and the integral of throttle x mass
// flow, and the point of the feature: Case I under a 5 g axial limit and Case II (40 kPa) are lighter
// when stage 1 can throttle, with the throttle at its bound where the limit is inactive. The Jacobian with throttle
// nodes is checked in test_launch_problem.cpp (LaunchProblem.JacobianMatchesCentralDifferencesWithThrottleNodes).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "liftoff/design/continuation.hpp"
#include "liftoff/design/optimize.hpp"
#include "liftoff/design/status.hpp"
#include "liftoff/flight/simulate.hpp"
#include "liftoff/flight/throttle.hpp"
#include "liftoff/io/mission_file.hpp"
#include "liftoff/outputs/engineering_checks.hpp"
#include "case_tools.hpp"

using namespace liftoff;
using test::case_text;
using test::solve_quietly;

namespace {

// Piecewise-linear throttle through `k` at equal fractions, evaluated directly (the reference).
double k_ref(const std::vector<double>& k, double s) {
  if (k.size() == 1) return k[0];
  const double x = s * double(k.size() - 1);
  const std::size_t j = std::min(k.size() - 2, std::size_t(x));
  return k[j] + (x - double(j)) * (k[j + 1] - k[j]);
}

// Integral of k_ref from 0 to s by trapezoids between its kinks and s (exact for linear pieces,
// and not the closed form the code uses).
double k_integral_ref(const std::vector<double>& k, double s) {
  std::vector<double> at{0.0};
  for (std::size_t j = 1; j + 1 < k.size(); ++j)
    if (double(j) / double(k.size() - 1) < s) at.push_back(double(j) / double(k.size() - 1));
  at.push_back(s);
  double sum = 0.0;
  for (std::size_t i = 1; i < at.size(); ++i) sum += 0.5 * (k_ref(k, at[i - 1]) + k_ref(k, at[i])) * (at[i] - at[i - 1]);
  return sum;
}

// One stage, no atmosphere, no gravity, no Earth rotation, thrust along the local vertical: the
// motion is a straight line, and the speed gained is exactly v_ex ln(m0 / m1) whatever the throttle.
constexpr double kVex = 3000.0, kMdot = 100.0, kDry = 2000.0, kProp = 20000.0, kPayload = 1000.0;

Mission vacuum_mission(const std::string& phases) {
  const std::string text = R"(name: throttle reference
atmosphere: {model: none}
launch_site: {latitude_deg: 0, longitude_deg: 0, altitude_m: 0}
vehicle:
  payload_mass_kg: 1000
  stages:
    - name: core
      exhaust_velocity_m_s: 3000
      mass_flow_kg_s: 100
      structural_mass_kg: 2000
      propellant_mass_kg: 20000
      throttle: {min: 0.4, max: 1.0}
flight:
)" + phases;
  Mission m = io::parse_mission(text, "throttle-reference.yaml");
  m.earth.gm_m3_s2 = 0.0;
  m.earth.j2 = 0.0;
  m.earth.rotation_rad_s = 0.0;
  return m;
}

}  // namespace

TEST(Throttle, ClosedFormsMatchQuadrature) {
  for (const std::vector<double>& k : {std::vector<double>{0.7}, {1.0, 0.6}, {1.0, 0.6, 0.8}, {0.5, 1.0, 0.9, 0.55, 0.8}}) {
    for (double s : {0.0, 0.1, 0.25, 0.5, 0.61, 0.75, 0.99, 1.0}) {
      EXPECT_NEAR(flight::throttle_at(k, s), k_ref(k, s), 1e-15) << s;
      EXPECT_NEAR(flight::throttle_integral(k, s), k_integral_ref(k, s), 1e-12) << s;
    }
    EXPECT_NEAR(flight::throttle_mean(k), k_integral_ref(k, 1.0), 1e-12);
  }
}

TEST(Throttle, HalfThrottleBurnsTwiceAsLongAndTheRocketEquationHolds) {
  const Mission full_m = vacuum_mission("  - {phase: burn, burn: [core], until: burnout, steering: vertical}\n");
  const auto full = flight::simulate(full_m, flight::nominal_inputs(full_m));
  const std::string half_text =
      "  - {phase: burn, burn: [core], until: burnout, steering: vertical, throttle: {relative_thrust: [0.5]}}\n";
  const Mission half_m = vacuum_mission(half_text);
  const auto half = flight::simulate(half_m, flight::nominal_inputs(half_m));
  ASSERT_TRUE(full.ok() && half.ok()) << full.message << half.message;
  EXPECT_NEAR(full.phases[0].duration_s, kProp / kMdot, 1e-9);
  EXPECT_NEAR(half.phases[0].duration_s, 2.0 * kProp / kMdot, 1e-9);  // exactly twice
  const double m0 = kDry + kProp + kPayload, m1 = kDry + kPayload;
  const double dv = kVex * std::log(m0 / m1);
  for (const auto* f : {&full, &half}) {
    EXPECT_NEAR(f->final.mass_kg, m1, 1e-9);
    EXPECT_NEAR(f->final.v_eci.norm(), dv, 1e-6 * dv);
    EXPECT_NEAR(f->consumed_kg[0], kProp, 1e-9);
  }
  for (const auto& s : half.samples) {
    EXPECT_NEAR(s.thrust_N, 0.5 * kVex * kMdot, 1e-6);
    EXPECT_DOUBLE_EQ(s.throttle, 0.5);
  }
}

TEST(Throttle, PropellantBurntIsTheIntegralOfThrottleTimesMassFlow) {
  // A fixed 40 s at a throttle falling from 0.9 to 0.5, then a burn-out phase at 1 -> 0.6 -> 0.8:
  // the second lasts (m_p - burnt in the first) / (mdot * mean throttle), the mass at every sample
  // is m0 - mdot * integral of k, and the speed gained is the rocket equation's.
  const std::vector<double> k1{0.9, 0.5}, k2{1.0, 0.6, 0.8};
  const Mission m = vacuum_mission(
      "  - {phase: fixed, burn: [core], duration_s: 40, steering: vertical, throttle: {relative_thrust: [0.9, 0.5]}}\n"
      "  - {phase: out, burn: [core], until: burnout, steering: vertical, throttle: {relative_thrust: [1.0, 0.6, 0.8]}}\n");
  const auto f = flight::simulate(m, flight::nominal_inputs(m));
  ASSERT_TRUE(f.ok()) << f.message;
  const double burnt1 = kMdot * 40.0 * k_integral_ref(k1, 1.0);  // 40 s at a mean of 0.7
  EXPECT_NEAR(burnt1, 2800.0, 1e-9);
  const double d2 = (kProp - burnt1) / (kMdot * k_integral_ref(k2, 1.0));
  EXPECT_NEAR(f.phases[1].duration_s, d2, 1e-9 * d2);
  const double m0 = kDry + kProp + kPayload;
  std::size_t checked = 0;
  for (const auto& s : f.samples) {
    const double t = s.time_s;
    const double burnt = s.phase == 0 ? kMdot * 40.0 * k_integral_ref(k1, t / 40.0)
                                      : burnt1 + kMdot * d2 * k_integral_ref(k2, (t - 40.0) / d2);
    const double k = s.phase == 0 ? k_ref(k1, t / 40.0) : k_ref(k2, (t - 40.0) / d2);
    EXPECT_NEAR(s.mass_kg, m0 - burnt, 1e-8) << t;
    EXPECT_NEAR(s.thrust_N, k * kVex * kMdot, 1e-6) << t;
    ++checked;
  }
  EXPECT_GT(checked, 100u);
  EXPECT_NEAR(f.final.mass_kg, kDry + kPayload, 1e-8);
  const double dv = kVex * std::log(m0 / (kDry + kPayload));
  EXPECT_NEAR(f.final.v_eci.norm(), dv, 1e-6 * dv);
}

TEST(Throttle, AnAxialLimitIsMetByThrottlingWithALighterVehicle) {
  // Case I with a 5 g limit: 158,077 kg when the trajectory and stages must meet it
  // (Cases.Case1AxialAccelerationLimitIsActive); with stage 1 throttleable in the gravity turn the
  // optimum throttles down towards stage-1 burn-out and is lighter. The same file without its throttle
  // nodes (the range alone changes nothing) is the no-throttle reference.
  const std::string text = case_text("kslv2-case1-throttle.yaml");
  const io::MissionFile throttled = io::parse_mission(text, "kslv2-case1-throttle.yaml");
  const auto o = solve_quietly(throttled);
  ASSERT_EQ(o.status, "optimal") << o.status_reason;
  const std::string plain =
      test::replaced(text, "    throttle: {relative_thrust: [1.0, 1.0, 1.0, 1.0, 1.0]}   # initial guess: full thrust\n", "");
  const auto reference = solve_quietly(io::parse_mission(plain, "case1-5g-no-throttle.yaml"));
  ASSERT_TRUE(design::accepted(reference.status)) << reference.status;
  // REGRESSION PINS (issue 25): 158,077 kg, 154,977.04 kg and the last node's 0.8878 below are what
  // liftoff itself produced (measured 2026-12-16: 31 iterations; Case I without the limit: 154,406.44 kg),
  // not independent answers: they catch a change of the result, not an error in it. The independent
  // checks of this test are the physics ones: the 5 g limit is active (axial_max), the throttle sits on its
  // bound where the limit is not, and the throttled vehicle is lighter than the unthrottled one.
  EXPECT_NEAR(reference.flight.liftoff_mass_kg, 158077.0, 1.0);
  EXPECT_NEAR(o.flight.liftoff_mass_kg, 154977.04, 0.05);
  EXPECT_LT(o.flight.liftoff_mass_kg, reference.flight.liftoff_mass_kg - 3000.0);
  // The limit is active; the throttle sits on its upper bound where it is not, and below it at the end.
  double axial_max = 0;
  for (const auto& s : o.flight.samples) axial_max = std::max(axial_max, s.axial_acceleration_m_s2);
  EXPECT_NEAR(axial_max / constants::g0_m_s2, 5.0, 5e-4);
  const auto& in = o.inputs.throttle.at(2);
  ASSERT_EQ(in.size(), 5u);
  for (int j = 0; j < 4; ++j) EXPECT_NEAR(in[j], 1.0, 1e-6) << j;
  EXPECT_NEAR(in[4], 0.8878, 5e-4);
  // The stage-1 burn-out sample sits on the limit with the last node's throttle.
  const flight::StepSample<double>* burnout = nullptr;
  for (const auto& s : o.flight.samples)
    if (s.phase == 2) burnout = &s;
  ASSERT_NE(burnout, nullptr);
  EXPECT_NEAR(burnout->throttle, in[4], 1e-12);
  EXPECT_NEAR(burnout->axial_acceleration_m_s2 / constants::g0_m_s2, 5.0, 5e-4);
  // A continuation or warm start from this optimum starts from its throttle.
  io::MissionFile next = throttled;
  design::start_from(next, o, throttled);
  EXPECT_EQ(next.phases[2].throttle.nodes, in);
  // The engineering checks report the range flown, inside the engine's range.
  int reported = 0;
  for (const auto& c : outputs::engineering_checks(o.reflown, throttled, throttled.problem.declared_limits()))
    if (c.name == "lowest throttle in gravity turn" || c.name == "highest throttle in gravity turn") {
      ++reported;
      EXPECT_FALSE(c.flagged);
      EXPECT_NEAR(c.value, c.name[0] == 'l' ? in[4] : 1.0, 1e-3) << c.name;
    }
  EXPECT_EQ(reported, 2);
}


TEST(Throttle, AQLimitIsMetByAThrottleBucket) {
  // Case II (40 kPa) is 175,866 kg: without throttling the ascent must be slower and the vehicle
  // heavier. With stage 1 throttleable the optimum throttles down around max q (a "bucket", as the
  // Space Shuttle flew) and keeps full thrust elsewhere. REGRESSION PINS (issue 25): 156,289.66 kg and
  // the bucket's 0.7546 are liftoff's own result (measured 2026-12-16: 27 iterations, IPOPT's acceptable
  // level, the constraints hold), not independent answers; the independent checks are the active 40 kPa
  // limit (q_max), full thrust away from max q and the 15 t saving against Case II.
  const io::MissionFile m = io::parse_mission(case_text("kslv2-case2-throttle.yaml"), "kslv2-case2-throttle.yaml");
  const auto o = solve_quietly(m);
  ASSERT_TRUE(design::accepted(o.status)) << o.status << " " << o.status_reason;
  EXPECT_NEAR(o.flight.liftoff_mass_kg, 156289.66, 0.5);
  EXPECT_LT(o.flight.liftoff_mass_kg, 175866.0 - 15000.0);
  double q_max = 0;
  for (const auto& s : o.flight.samples) q_max = std::max(q_max, s.dynamic_pressure_Pa);
  EXPECT_NEAR(q_max, 40000.0, 40.0);  // active
  // Nodes: pitch-over 2, gravity turn 5; only the gravity turn's second (near max q) is inside.
  const auto& turn = o.inputs.throttle.at(2);
  for (double k : o.inputs.throttle.at(1)) EXPECT_NEAR(k, 1.0, 1e-5);
  ASSERT_EQ(turn.size(), 5u);
  for (int j : {0, 2, 3, 4}) EXPECT_NEAR(turn[j], 1.0, 1e-5) << j;
  EXPECT_NEAR(turn[1], 0.7546, 2e-3);
}
