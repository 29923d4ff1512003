// Issue 15: what the loader now accepts that it refused before (and must keep accepting),
// SLSQP on Case I, and the `hold` steering law.
#include <gtest/gtest.h>

#include "liftoff/design/plane_change_reach.hpp"
#include "liftoff/flight/steering/registry.hpp"
#include "liftoff/design/status.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "liftoff/design/optimize.hpp"
#include "liftoff/earth/frames.hpp"
#include "liftoff/flight/simulate.hpp"
#include "liftoff/flight/steering.hpp"
#include "liftoff/io/mission_file.hpp"

using namespace liftoff;

namespace {

std::string case_text(const char* name) {
  std::ifstream in(std::string(LIFTOFF_SOURCE_DIR) + "/cases/" + name);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

}  // namespace

// Issue 10: 28.5 deg from a site at 28.56 deg geodetic (28.39 deg geocentric) is reachable.
TEST(LoaderAccepts, InclinationReachableFromTheGeocentricLatitude) {
  std::string t = replaced(case_text("kslv2-case1.yaml"), "latitude_deg: 34.4", "latitude_deg: 28.56");
  t = replaced(t, "inclination_deg: 80", "inclination_deg: 28.5");
  EXPECT_NO_THROW(io::parse_mission(t, "cape.yaml"));
  // 28.3 deg is below the geocentric latitude: since issue 31 accepted as a plane change of
  // 28.40 - 28.3 deg, which the stages can pay (refusals: tests/unit/test_plane_change.cpp).
  io::MissionFile m;
  ASSERT_NO_THROW(m = io::parse_mission(replaced(t, "inclination_deg: 28.5", "inclination_deg: 28.3"), "cape.yaml"));
  const auto b = design::plane_change_budget(m);
  ASSERT_TRUE(b.has_value());
  const double one_f2 = (1.0 - m.earth.flattening) * (1.0 - m.earth.flattening);  // tan(gc) = (1 - f)^2 tan(gd)
  const double geocentric = std::atan(one_f2 * std::tan(28.56 * constants::deg));
  EXPECT_NEAR(b->plane_change_rad, geocentric - 28.3 * constants::deg, 1e-9);
}

// A longitude box across the antimeridian is kept as min > max (the evaluator wraps).
TEST(LoaderAccepts, ImpactLongitudeBoxAcrossTheAntimeridian) {
  const std::string t = replaced(case_text("kslv2-case1.yaml"), "optimize:",
                                 "optimize:\n  impact_points:\n    - {object: fairing, longitude_deg: {min: 170, max: -170}}");
  io::MissionFile m;
  ASSERT_NO_THROW(m = io::parse_mission(t, "wrap.yaml"));
  bool found = false;
  for (const auto& c : m.problem.impacts)
    if (c.object == "fairing") {
      found = true;
      EXPECT_NEAR(c.longitude_rad.lower / constants::deg, 170.0, 1e-12);
      EXPECT_NEAR(c.longitude_rad.upper / constants::deg, -170.0, 1e-12);
    }
  EXPECT_TRUE(found);
}

TEST(LoaderAccepts, CircularWithZeroEccentricityAndTheCasesAsTheyAre) {
  EXPECT_NO_THROW(io::parse_mission(replaced(case_text("kslv2-case1.yaml"), "circular: true,", "circular: true, eccentricity: 0,"), "c.yaml"));
  for (const char* f : {"kslv2-case1.yaml", "kslv2-case2.yaml", "kslv2-case3.yaml", "kslv2-reference.yaml", "kslv2-max-final-mass.yaml"})
    EXPECT_NO_THROW(io::parse_mission(case_text(f), f)) << f;
}

// SLSQP (NLopt) on Case I reaches the IPOPT optimum (pinned in test_cases.cpp: 154,406 kg).
TEST(Solvers, SlsqpSolvesCase1) {
  const io::MissionFile m = io::parse_mission(case_text("kslv2-case1.yaml"), "kslv2-case1.yaml");
  design::LaunchProblem p(m);
  design::SolverOptions so;
  so.verbose = false;
  const auto o = design::optimize(p, design::Solver::slsqp, so);
  ASSERT_TRUE(design::accepted(o.status)) << o.status << o.solve.message;
  for (const auto& r : o.constraints) EXPECT_TRUE(r.reflown_satisfied) << r.name << " = " << r.reflown_value;
  EXPECT_NEAR(o.flight.liftoff_mass_kg / 154406.0, 1.0, 2e-3);
}

// `hold`: the thrust keeps the inertial direction it had at the end of the previous phase.
TEST(Steering, HoldKeepsTheInertialThrustDirection) {
  std::string t = replaced(case_text("kslv2-reference.yaml"), "name:", "name:");
  const io::MissionFile m0 = io::parse_mission(t, "ref.yaml");
  // Fly the reference, then the same with the last phase's steering replaced by hold.
  const std::size_t last = m0.phases.size() - 1;
  io::MissionFile m = m0;
  m.phases[last].steering = mission::Steering{};
  m.phases[last].steering.law = flight::HoldLaw::name;
  const auto fr = flight::simulate(m, flight::nominal_inputs(m));
  ASSERT_TRUE(fr.ok()) << fr.message;
  Vec3d first = Vec3d::Zero();
  int n = 0;
  double worst = 0.0;
  for (const auto& s : fr.samples) {
    if (s.phase != int(last)) continue;
    const Vec3d e = flight::direction_from_attitude(earth::geocentric_enu_basis(s.r_eci), s.pitch_rad, s.yaw_rad);
    if (n++ == 0) first = e;
    worst = std::max(worst, (e - first).norm());
  }
  ASSERT_GT(n, 10);
  EXPECT_LT(worst, 1e-9);
  // ... and the local pitch does change (it is not a constant-attitude law in disguise).
  double pitch_lo = 1e9, pitch_hi = -1e9;
  for (const auto& s : fr.samples)
    if (s.phase == int(last)) pitch_lo = std::min(pitch_lo, s.pitch_rad), pitch_hi = std::max(pitch_hi, s.pitch_rad);
  EXPECT_GT(pitch_hi - pitch_lo, 0.5 * constants::deg);
}
