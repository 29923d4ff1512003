// Multiple shooting against our own single-shooting optima of Cases I-III (pinned in
// docs/validation.md), from a guess that crashes, and with a steering too fine for single shooting.
// REGRESSION PINS (issue 25): 154,406 / 175,866 / 154,437 kg are liftoff's own single-shooting optima,
// not independent answers. What is independent here is the agreement of two transcriptions with
// different variables, defects and Jacobians on the same optimum (0.05 %); the paper's published Case I-III
// figures are compared in docs/validation.md, and the Betts Delta III benchmark
// (tests/benchmarks/delta3_betts.sh) checks a published optimum to 0.01 %.
#include <gtest/gtest.h>

#include "liftoff/flight/steering/registry.hpp"
#include "liftoff/design/status.hpp"

#include <cstdio>
#include <random>

#include "liftoff/design/optimize.hpp"
#include "liftoff/io/mission_file.hpp"

using namespace liftoff;

namespace {
std::string case_path(const char* name) { return std::string(LIFTOFF_SOURCE_DIR) + "/cases/" + name; }

design::OptimizationOutcome solve_ms(io::MissionFile m) {
  m.problem.transcription = design::Transcription::multiple_shooting;
  design::LaunchProblem p(m);
  EXPECT_GT(p.num_segments(), 5);
  design::SolverOptions so;
  so.verbose = false;
  return design::optimize(p, design::Solver::ipopt, so);
}

void expect_converged(const design::OptimizationOutcome& o, double liftoff_mass_kg, const std::string& what) {
  ASSERT_TRUE(design::accepted(o.status)) << o.status << what;
  EXPECT_TRUE(o.reflown_constraints_hold) << what;
  for (const auto& r : o.constraints) EXPECT_TRUE(r.reflown_satisfied) << what << ": re-flown " << r.name << " = " << r.reflown_value;
  // Within 0.05 % of the single-shooting optimum, or lighter.
  EXPECT_LT(o.flight.liftoff_mass_kg, liftoff_mass_kg * 1.0005) << what;
  EXPECT_GT(o.flight.liftoff_mass_kg, liftoff_mass_kg * 0.9995) << what;
}
}  // namespace

TEST(MultipleShootingTest, CasesOneToThreeReachTheSingleShootingOptima) {
  // Single-shooting optima (docs/validation.md): 154,406 / 175,866 / 154,437 kg (regression pins, see above).
  const std::pair<const char*, double> cases[] = {
      {"kslv2-case1.yaml", 154406.0}, {"kslv2-case2.yaml", 175866.0}, {"kslv2-case3.yaml", 154437.0}};
  for (const auto& [file, mass] : cases) expect_converged(solve_ms(io::load_mission(case_path(file))), mass, file);
}

TEST(MultipleShootingTest, ConvergesFromAGuessThatCrashes) {
  io::MissionFile m = io::load_mission(case_path("kslv2-case1.yaml"));
  m.phases[1].steering.values[0] = 30.0 * constants::deg;  // pitch-over to 30 deg: hits the ground
  expect_converged(solve_ms(m), 154406.0, "pitch-over at 30 deg");
}

TEST(MultipleShootingTest, TwentyNodesPerSteeredPhase) {
  io::MissionFile m = io::load_mission(case_path("kslv2-case1.yaml"));
  for (auto& ph : m.phases)
    if (ph.steering.law == flight::PitchYawLaw::name) {
      const double pitch = ph.steering.values[ph.steering.values.size() - 2], yaw = ph.steering.values.back();
      ph.steering.values.clear();
      for (int j = 0; j < 20; ++j) ph.steering.values.insert(ph.steering.values.end(), {pitch, yaw});
    }
  const auto o = solve_ms(m);
  ASSERT_TRUE(design::accepted(o.status)) << o.status;
  EXPECT_TRUE(o.reflown_constraints_hold);
  EXPECT_LT(o.flight.liftoff_mass_kg, 154406.0);  // finer steering: lighter
}

