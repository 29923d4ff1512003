// Engineering checks (issue 11) against hand-built trajectories and hand-computed values.
#include <gtest/gtest.h>

#include "liftoff/design/status.hpp"

#include <cmath>

#include "liftoff/atmosphere/atmosphere.hpp"
#include "liftoff/earth/constants.hpp"
#include "liftoff/earth/frames.hpp"
#include "liftoff/flight/simulate.hpp"
#include "liftoff/io/mission_file.hpp"
#include "liftoff/outputs/engineering_checks.hpp"

using namespace liftoff;
constexpr double kDeg = constants::deg;

namespace {
const outputs::EngineeringCheck& find(const std::vector<outputs::EngineeringCheck>& v, const std::string& name) {
  for (const auto& c : v)
    if (c.name.rfind(name, 0) == 0) return c;
  throw std::runtime_error("no check " + name);
}
Vec3d direction(double pitch, double yaw) {  // east, north, up
  return {std::cos(pitch) * std::sin(yaw), std::cos(pitch) * std::cos(yaw), std::sin(pitch)};
}
}  // namespace

TEST(EngineeringChecks, AttitudeAngleEqualsTheAngleBetweenDirectionVectors) {
  const double cases[][4] = {{0.3, 1.0, 0.5, 1.2}, {1.5707963, 0.0, 1.2, 2.5}, {0.1, -3.0, 0.1, 3.0}, {0.7, 0.2, 0.7, 0.2}};
  for (const auto& c : cases) {
    const double expected = std::acos(std::clamp(direction(c[0], c[1]).dot(direction(c[2], c[3])), -1.0, 1.0));
    EXPECT_NEAR(outputs::attitude_angle_rad(c[0], c[1], c[2], c[3]), expected, 1e-7);
  }
  // Vertical: the yaw does not matter.
  EXPECT_NEAR(outputs::attitude_angle_rad(constants::pi / 2, 0.0, constants::pi / 2, 2.0), 0.0, 1e-12);
}

TEST(EngineeringChecks, StepAndRateOfAHandBuiltTrajectory) {
  const io::MissionFile m = io::load_mission(std::string(LIFTOFF_SOURCE_DIR) + "/cases/kslv2-reference.yaml");
  flight::FlightResult<double> f;
  auto sample = [&](int phase, double t, double pitch_deg, double q_Pa, double alpha_deg) {
    flight::StepSample<double> s;
    s.r_eci = s.v_eci = Vec3d::Zero();  // not used by the checks
    s.phase = phase;
    s.time_s = t;
    s.pitch_rad = pitch_deg * kDeg;
    s.yaw_rad = 3.0;
    s.thrust_N = 3e6;
    s.mass_kg = 2e5;
    s.dynamic_pressure_Pa = q_Pa;
    s.alpha_rad = alpha_deg * kDeg;
    s.axial_acceleration_m_s2 = 15.0;
    f.samples.push_back(s);
  };
  f.phases.resize(2);  // phase 0 lights the first stage of the mission (lift-off), phase 1 nothing new
  sample(0, 0.0, 90.0, 0.0, 0.0);
  sample(0, 10.0, 88.0, 1e3, 1.0);    // 0.2 deg/s
  sample(0, 12.0, 82.0, 2e4, 2.0);    // 3 deg/s
  sample(1, 12.0, 72.0, 2e4, -8.0);   // a 10 deg step at the boundary
  sample(1, 20.0, 70.0, 3e4, 0.5);
  const auto checks = outputs::engineering_checks(f, m, m.problem.declared_limits());
  EXPECT_NEAR(find(checks, "largest attitude step").value, 10.0, 1e-9);
  EXPECT_TRUE(find(checks, "largest attitude step").flagged);
  EXPECT_NEAR(find(checks, "largest attitude rate").value, 3.0, 1e-9);
  EXPECT_FALSE(find(checks, "largest attitude rate").flagged);
  EXPECT_NEAR(find(checks, "max q-alpha").value, 20.0 * 8.0 / 1.0, 1e-9);  // 20 kPa x 8 deg
  EXPECT_NEAR(find(checks, "max q-alpha").time_s, 12.0, 1e-12);
  EXPECT_NEAR(find(checks, "max dynamic pressure").value, 30.0, 1e-12);
  EXPECT_NEAR(find(checks, "max axial acceleration").value, 15.0 / constants::g0_m_s2, 1e-12);
  EXPECT_NEAR(find(checks, "lift-off thrust-to-weight").value, 3e6 / (2e5 * constants::g0_m_s2), 1e-12);
  EXPECT_FALSE(find(checks, "lift-off thrust-to-weight").flagged);  // 1.53 >= 1.15
}

// The mission's own limits are the ranges, converted from SI to the display units (kPa, kPa deg, g):
// a q-alpha limit of 100 kPa deg given in the file is 100 kPa deg on the check (it was shown as
// 0.0305 kPa deg, converted by deg twice, and flagged every q-alpha).
TEST(EngineeringChecks, MissionLimitsAreTheRangesInDisplayUnits) {
  io::MissionFile m = io::load_mission(std::string(LIFTOFF_SOURCE_DIR) + "/cases/kslv2-reference.yaml");
  m.problem.max_dynamic_pressure_Pa = 25e3;                    // 25 kPa
  m.problem.max_q_alpha_Pa_rad = 100e3 * kDeg;                 // 100 kPa deg
  m.problem.max_axial_acceleration_m_s2 = 6.0 * constants::g0_m_s2;  // 6 g
  flight::FlightResult<double> f;
  f.phases.resize(1);
  for (int k = 0; k < 3; ++k) {
    flight::StepSample<double> s;
    s.r_eci = s.v_eci = Vec3d::Zero();
    s.phase = 0;
    s.time_s = 10.0 * k;
    s.pitch_rad = 80.0 * kDeg;
    s.yaw_rad = 1.0;
    s.thrust_N = 3e6;
    s.mass_kg = 2e5;
    s.dynamic_pressure_Pa = 1e4 * (k + 1);               // 10, 20, 30 kPa
    s.alpha_rad = (k == 1 ? 6.0 : 1.0) * kDeg;           // q-alpha 10, 120, 30 kPa deg
    s.axial_acceleration_m_s2 = 15.0 + k;
    f.samples.push_back(s);
  }
  const auto checks = outputs::engineering_checks(f, m, m.problem.declared_limits());
  const auto& qa = find(checks, "max q-alpha");
  EXPECT_NEAR(qa.value, 120.0, 1e-9);
  ASSERT_TRUE(qa.upper.has_value());
  EXPECT_NEAR(*qa.upper, 100.0, 1e-9);
  EXPECT_TRUE(qa.flagged);
  const auto& q = find(checks, "max dynamic pressure");
  EXPECT_NEAR(*q.upper, 25.0, 1e-12);
  EXPECT_TRUE(q.flagged);  // 30 kPa > 25 kPa
  const auto& ax = find(checks, "max axial acceleration");
  EXPECT_NEAR(*ax.upper, 6.0, 1e-12);
  EXPECT_FALSE(ax.flagged);  // 17 / g0 = 1.73 g < 6 g
  m.problem.max_q_alpha_Pa_rad = 150e3 * kDeg;  // 150 kPa deg: 120 is within it
  EXPECT_FALSE(find(outputs::engineering_checks(f, m, m.problem.declared_limits()), "max q-alpha").flagged);
}

// The reference flight of Table 2: lift-off T/W from eq. 17 by hand (US76 layer-0 pressure formula),
// and the heat flux at fairing jettison as 0.5 rho v_rel^3 of the flown state.
TEST(EngineeringChecks, ReferenceFlightLiftoffThrustToWeightByHand) {
  const io::MissionFile m = io::load_mission(std::string(LIFTOFF_SOURCE_DIR) + "/cases/kslv2-reference.yaml");
  const auto in = flight::nominal_inputs(m);
  const auto f = flight::simulate(m, in);
  ASSERT_TRUE(f.ok());
  const auto checks = outputs::engineering_checks(f, m, m.problem.declared_limits());
  // Thrust at the pad: v_ex mdot - A_e p(140 m); US76 p(140 m) = 99,654 Pa (geopotential 139.997 m, layer 0).
  const double p_site = 101325.0 * std::pow(1.0 - 0.0065 * 139.997 / 288.15, 9.80665 * 28.9644 / (8314.32 * 0.0065));
  const double thrust = 2923.0 * 1017.0 - 3.6 * p_site;
  const double tw = thrust / (f.liftoff_mass_kg * constants::g0_m_s2);
  EXPECT_NEAR(find(checks, "lift-off thrust-to-weight").value, tw, 1e-6 * tw);
  const auto& heat = find(checks, "heat flux at fairing jettison");
  const auto& ev = f.events.at(1);
  ASSERT_TRUE(ev.is_fairing);
  const auto geo = earth::geodetic_from_ecef(earth::ecef_from_eci(ev.state.r_eci, ev.state.time_s, m.earth), m.earth);
  const double rho = atmosphere::evaluate(atmosphere::make_atmosphere(m.atmosphere_settings), geo.altitude_m).density_kg_m3;
  const double v = earth::relative_velocity_eci(ev.state.r_eci, ev.state.v_eci, m.earth).norm();
  EXPECT_NEAR(heat.value, 0.5 * rho * v * v * v, 1e-9 * heat.value);
  EXPECT_NEAR(heat.time_s, ev.state.time_s, 1e-12);
  EXPECT_EQ(heat.flagged, heat.value > 1135.0);
}

// Issue 11: the paper's Case I steps its attitude by about 10 deg into the gravity turn (flagged);
// Case I with continuous attitude (gravity_turn_start: aligned, two pitch-over nodes) does not
// (<= 0.1 deg on the adaptive re-flight), at a pinned lift-off mass.
#include "liftoff/design/optimize.hpp"

namespace {
design::OptimizationOutcome solve_file(const char* name) {
  const io::MissionFile m = io::load_mission(std::string(LIFTOFF_SOURCE_DIR) + "/cases/" + name);
  design::LaunchProblem p(m);
  design::SolverOptions so;
  so.verbose = false;
  return design::optimize(p, "ipopt", so);
}
}  // namespace

TEST(EngineeringChecks, PaperCaseOneStepsItsAttitudeAndTheContinuousCaseDoesNot) {
  const auto paper = solve_file("kslv2-case1.yaml");
  ASSERT_TRUE(design::accepted(paper.status)) << paper.status;
  const io::MissionFile mp = io::load_mission(std::string(LIFTOFF_SOURCE_DIR) + "/cases/kslv2-case1.yaml");
  const auto paper_checks = outputs::engineering_checks(paper.reflown, mp, mp.problem.declared_limits());  // kept: find() returns into it
  const auto& step_paper = find(paper_checks, "largest attitude step");
  EXPECT_NEAR(step_paper.value, 10.19, 0.05);  // measured; issue 11 measured 10.2 deg by hand
  EXPECT_TRUE(step_paper.flagged);

  const auto cont = solve_file("kslv2-case1-continuous.yaml");
  ASSERT_TRUE(design::accepted(cont.status)) << cont.status;
  EXPECT_TRUE(cont.reflown_constraints_hold);
  const io::MissionFile mc = io::load_mission(std::string(LIFTOFF_SOURCE_DIR) + "/cases/kslv2-case1-continuous.yaml");
  const auto checks = outputs::engineering_checks(cont.reflown, mc, mc.problem.declared_limits());
  EXPECT_LT(find(checks, "largest attitude step").value, 0.1);
  EXPECT_FALSE(find(checks, "largest attitude step").flagged);
  EXPECT_LT(find(checks, "max q-alpha").value, 0.6 * find(paper_checks, "max q-alpha").value);
  EXPECT_NEAR(value_of(cont.flight.liftoff_mass_kg), 154282.0, 0.0005 * 154282.0);  // measured
}
