// Issue 10: `earth: {model: sphere}` (flattening exactly 0) optimises. Case I on the sphere of radius a.
#include <gtest/gtest.h>

#include "liftoff/design/status.hpp"

#include <fstream>
#include <sstream>

#include "liftoff/design/optimize.hpp"
#include "liftoff/io/mission_file.hpp"

using namespace liftoff;

TEST(SphereEarth, CaseOneOptimisesOnASphere) {
  const std::string path = std::string(LIFTOFF_SOURCE_DIR) + "/cases/kslv2-case1.yaml";
  std::ifstream in(path);
  std::stringstream text;
  text << "earth: {model: sphere}\n" << in.rdbuf();
  const io::MissionFile m = io::parse_mission(text.str(), "case1-sphere.yaml");
  ASSERT_EQ(m.earth.flattening, 0.0);
  design::LaunchProblem p(m);
  design::SolverOptions so;
  so.verbose = false;
  const auto o = design::optimize(p, "ipopt", so);
  ASSERT_TRUE(design::accepted(o.status)) << o.status;
  EXPECT_TRUE(o.reflown_constraints_hold);
  // Pinned (measured 153,426 kg), and within 1 % of the WGS84 optimum (154,406 kg): the sphere of radius
  // a has the same GM and rotation, slightly higher radius at the site latitude.
  EXPECT_NEAR(value_of(o.flight.liftoff_mass_kg), 153426.0, 0.0005 * 153426.0);
  EXPECT_NEAR(value_of(o.flight.liftoff_mass_kg), 154406.0, 0.01 * 154406.0);
}
