// Range-safety constraints in the NLP (issue 13, issue 10): a polygon drop zone active at the optimum
// with the IIP on its edge, a land keep-out holding on the dense re-flight, and the antimeridian.
#include <gtest/gtest.h>

#include "liftoff/design/status.hpp"

#include <fstream>
#include <sstream>

#include "liftoff/design/optimize.hpp"
#include "liftoff/io/mission_file.hpp"

using namespace liftoff;

namespace {
std::string read(const std::string& name) {
  std::ifstream in(std::string(LIFTOFF_SOURCE_DIR) + "/cases/" + name);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
design::OptimizationOutcome solve(const io::MissionFile& m) {
  design::LaunchProblem p(m);
  design::SolverOptions so;
  so.verbose = false;
  return design::optimize(p, "ipopt", so);
}
const design::ConstraintReport& row(const design::OptimizationOutcome& o, const std::string& start) {
  for (const auto& r : o.constraints)
    if (r.name.rfind(start, 0) == 0) return r;
  throw std::runtime_error("no constraint row " + start);
}
}  // namespace

TEST(RangeSafetySolve, DropZonePolygonActiveAndLandKeepOutHolds) {
  const io::MissionFile m = io::load_mission(std::string(LIFTOFF_SOURCE_DIR) + "/cases/kslv2-case3-zones.yaml");
  const auto o = solve(m);
  ASSERT_TRUE(design::accepted(o.status)) << o.status;
  EXPECT_TRUE(o.reflown_constraints_hold);
  // Stage 1 falls on its zone's edge (the slanted east edge near 128.31 E): margin 0 to 1e-6 rad (6 m).
  const auto& z1 = row(o, "IIP inside the drop zone of stage1");
  EXPECT_NEAR(z1.value, 0.0, 1e-6);
  EXPECT_GT(z1.reflown_value, -1e-4);  // the adaptive re-flight within 0.6 km of the edge
  // The fairing's zone and the land keep-out over the stage-2 burn are not active.
  EXPECT_GT(row(o, "IIP inside the drop zone of fairing").value, 0.005);  // [rad]: 0.69 deg measured
  const auto& land = row(o, "IIP outside keep-out");
  EXPECT_GT(land.value, 0.0);
  EXPECT_GT(land.reflown_value, 0.0);  // every dense sample of the stage-2 burn off land
  // Pinned (measured 154,432 kg): the polygon's edge lies just east of Case III's 128.3 E bound.
  EXPECT_NEAR(value_of(o.flight.liftoff_mass_kg), 154432.0, 0.0005 * 154432.0);
}

// The same Case III with the site and the bound moved 52.3 deg east: the bound (180.6 E) is written
// -179.4, across the antimeridian. The Earth is axisymmetric, so the optimum must not change.
TEST(RangeSafetySolve, AntimeridianGivesTheSameOptimumAsAwayFromIt) {
  std::string shifted = read("kslv2-case3.yaml");
  auto replace = [&](const std::string& a, const std::string& b) {
    const auto at = shifted.find(a);
    ASSERT_NE(at, std::string::npos) << a;
    shifted.replace(at, a.size(), b);
  };
  replace("longitude_deg: 127.5", "longitude_deg: 179.8");
  replace("{max: 128.3}", "{max: -179.4}");
  const auto away = solve(io::parse_mission(read("kslv2-case3.yaml"), "case3.yaml"));
  const auto across = solve(io::parse_mission(shifted, "case3-antimeridian.yaml"));
  ASSERT_TRUE(design::accepted(away.status)) << away.status;
  ASSERT_TRUE(design::accepted(across.status)) << across.status;
  EXPECT_TRUE(across.reflown_constraints_hold);
  EXPECT_NEAR(value_of(across.flight.liftoff_mass_kg), value_of(away.flight.liftoff_mass_kg),
              1e-4 * value_of(away.flight.liftoff_mass_kg));
}
