// Regression of the paper's Cases I-III (Tables 3-5): the solves converge, every constraint
// holds within the acceptance tolerances, lift-off masses are within a few percent of the paper's.
#include <gtest/gtest.h>

#include "liftoff/design/status.hpp"

#include <fstream>
#include <random>
#include <sstream>

#include "liftoff/design/optimize.hpp"
#include "liftoff/io/mission_file.hpp"
#include "liftoff/outputs/engineering_checks.hpp"
#include "case_tools.hpp"

using namespace liftoff;

namespace {
std::string case_path(const char* name) { return std::string(LIFTOFF_SOURCE_DIR) + "/cases/" + name; }

design::OptimizationOutcome solve_mission(const io::MissionFile& m) {
  design::LaunchProblem p(m);
  design::SolverOptions so;
  so.verbose = false;
  return design::optimize(p, design::Solver::ipopt, so);
}

design::OptimizationOutcome solve_case(const char* file) { return solve_mission(io::load_mission(case_path(file))); }

// Case I with one more line under `optimize:` (the file ends in that section).
io::MissionFile case1_with(const std::string& optimize_line, const char* name) {
  std::ifstream f(case_path("kslv2-case1.yaml"));
  std::stringstream text;
  text << f.rdbuf() << "  " << optimize_line << "\n";
  return io::parse_mission(text.str(), name);
}
}  // namespace

struct PaperCase {
  const char* file;
  double liftoff_mass_kg;  // paper, simultaneous column
  double tolerance;        // relative; see docs/validation.md for Case II
  double pinned_kg;        // our own optimum (docs/validation.md, session 6), held to 1e-6 relative
};

class Cases : public ::testing::TestWithParam<PaperCase> {};

TEST_P(Cases, ConvergeWithinTolerancesOfThePaper) {
  const auto c = GetParam();
  const auto o = solve_case(c.file);
  ASSERT_TRUE(design::accepted(o.status)) << o.status << c.file;
  for (const auto& r : o.constraints) {
    EXPECT_TRUE(r.satisfied) << c.file << ": " << r.name << " = " << r.value;
    EXPECT_TRUE(r.reflown_satisfied) << c.file << ": re-flown " << r.name << " = " << r.reflown_value;
  }
  EXPECT_NEAR(o.flight.liftoff_mass_kg / c.liftoff_mass_kg, 1.0, c.tolerance) << c.file;
  EXPECT_NEAR(o.flight.liftoff_mass_kg / c.pinned_kg, 1.0, 1e-6) << c.file << ": our optimum moved";
}

INSTANTIATE_TEST_SUITE_P(Paper, Cases,
                         ::testing::Values(PaperCase{"kslv2-case1.yaml", 154185.0, 0.02, 154406.4397},
                                           PaperCase{"kslv2-case2.yaml", 166224.0, 0.07, 175866.2132},
                                           PaperCase{"kslv2-case3.yaml", 155388.0, 0.02, 154436.7515}),
                         [](const ::testing::TestParamInfo<PaperCase>& i) {
                           std::string n = i.param.file;
                           return n.substr(6, 5);  // "case1"
                         });

TEST(Cases, Case2DynamicPressureLimitIsActive) {
  const auto o = solve_case("kslv2-case2.yaml");
  ASSERT_TRUE(design::accepted(o.status)) << o.status;
  double qmax = 0;
  for (const auto& s : o.flight.samples) qmax = std::max(qmax, s.dynamic_pressure_Pa);
  EXPECT_NEAR(qmax, 40e3, 40.0);                       // active at the nodes
  EXPECT_LT(o.reflown_max_dynamic_pressure_Pa, 40e3 * 1.005);  // true maximum between nodes
}

TEST(Cases, Case3ImpactLongitudeIsActive) {
  const auto o = solve_case("kslv2-case3.yaml");
  ASSERT_TRUE(design::accepted(o.status)) << o.status;
  int rows = 0;
  for (const auto& r : o.constraints)
    if (r.name.find("IIP longitude of stage1") != std::string::npos) {
      ++rows;
      EXPECT_NEAR(r.value / constants::deg, 128.3, 1e-4);
    }
  EXPECT_EQ(rows, 1) << "no constraint row named 'IIP longitude of stage1': the check would be skipped";
}

TEST(Cases, PerturbedStartsReachTheSameOptimum) {
  const io::MissionFile m = io::load_mission(case_path("kslv2-case1.yaml"));
  design::SolverOptions so;
  so.verbose = false;
  design::LaunchProblem base(m);
  const auto ref = design::solve_ipopt(base, so);
  ASSERT_TRUE(ref.status == design::SolveStatus::optimal || ref.status == design::SolveStatus::acceptable);
  const double m_ref = base.inputs_at(ref.x).structural_mass_kg[0];
  (void)m_ref;
  const double lo_ref = ref.objective;
  for (unsigned seed : {1u, 2u, 3u}) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> mass(-0.1, 0.1), angle(-3.0, 3.0);
    design::LaunchProblem p(m);
    Eigen::VectorXd x = p.initial_point();
    for (int i = 0; i < p.num_variables(); ++i) {
      const auto kind = p.variables()[i].kind;
      if (kind == design::VariableKind::structural_mass) x(i) *= 1.0 + mass(gen);
      else if (kind == design::VariableKind::steering) x(i) += angle(gen) * constants::deg;
    }
    p.set_initial_point(x);
    const auto r = design::solve_ipopt(p, so);
    ASSERT_TRUE(r.status == design::SolveStatus::optimal || r.status == design::SolveStatus::acceptable) << "seed " << seed;
    EXPECT_NEAR(r.objective / lo_ref, 1.0, 1e-3) << "seed " << seed;
  }
}

TEST(Cases, StructuralLoadLimitIsActiveAndInDegrees) {
  // Case I plus q alpha <= 10 kPa deg: the pitch-over softens and the limit is active.
  const io::MissionFile m = case1_with("max_q_alpha_kPa_deg: 10", "case1-qalpha.yaml");
  EXPECT_NEAR(*m.problem.max_q_alpha_Pa_rad, 10e3 * constants::deg, 1e-9);  // 174.5 Pa rad
  const auto o = solve_mission(m);
  ASSERT_TRUE(design::accepted(o.status)) << o.status;
  double qa_max = 0;
  for (const auto& s : o.flight.samples) qa_max = std::max(qa_max, s.dynamic_pressure_Pa * std::abs(s.alpha_rad));
  EXPECT_NEAR(qa_max / constants::deg, 10e3, 10.0);  // [Pa deg], active
  EXPECT_GT(o.flight.liftoff_mass_kg, 154406.0 * 1.05);  // it costs mass
}

TEST(Cases, Case1AxialAccelerationLimitIsActive) {
  // Case I peaks at 5.80 g (stage-1 burn-out); with a 5 g limit the optimum is heavier and the
  // limit is active, and the engineering check sits on it without being flagged.
  const io::MissionFile m = case1_with("max_axial_acceleration_g: 5", "case1-axial.yaml");
  const auto o = solve_mission(m);
  ASSERT_TRUE(design::accepted(o.status)) << o.status;
  double axial_max = 0;
  for (const auto& s : o.flight.samples) axial_max = std::max(axial_max, s.axial_acceleration_m_s2);
  EXPECT_NEAR(axial_max / constants::g0_m_s2, 5.0, 5e-3);  // active
  EXPECT_GT(o.flight.liftoff_mass_kg, 154406.0 * 1.01);    // it costs mass (158,077 kg measured)
  for (const auto& c : outputs::engineering_checks(o.reflown, m, m.problem.declared_limits()))
    if (c.name == "max axial acceleration") {
      EXPECT_NEAR(c.value, 5.0, 5e-3);
      EXPECT_FALSE(c.flagged) << c.value;
    }
}

TEST(Cases, MaxFinalMassWithAFreeCutOff) {
  // The Table 2 vehicle, masses fixed, stage 3 cut off when the orbit is reached.
  const auto o = solve_case("kslv2-max-final-mass.yaml");
  ASSERT_TRUE(design::accepted(o.status)) << o.status;
  const auto& last = o.flight.phases.back();
  EXPECT_LT(last.duration_s, 10800.0 / 21.5);            // cut off before burn-out
  const double left = 10800.0 - 21.5 * last.duration_s;  // propellant still on board
  EXPECT_GT(left, 0.0);
  EXPECT_NEAR(o.flight.final.mass_kg, 3000.0 + 1800.0 + left, 1e-6);
}

// A launch from the equator (Sea Launch's site latitude): the pad lies on the equatorial plane, where
// the generic AD arithmetic of the geodetic height is NaN (IPOPT stopped at iteration 0 with
// "invalid number"); with the height's preaccumulated derivatives (earth/frames.hpp) it converges,
// lighter than Case I's 80 deg from 34.4 deg N (eastward into 10 deg: the Earth's turn helps).
TEST(Cases, ALaunchFromTheEquatorConverges) {
  std::string text = liftoff::test::case_text("kslv2-case1.yaml");
  text = liftoff::test::replaced(text, "latitude_deg: 34.4, longitude_deg: 127.5, altitude_m: 140",
                                 "latitude_deg: 0, longitude_deg: 154, altitude_m: 0");
  text = liftoff::test::replaced(text, "inclination_deg: 80", "inclination_deg: 10");
  const auto o = solve_mission(io::parse_mission(text, "equator.yaml"));
  ASSERT_TRUE(design::accepted(o.status)) << o.status << ": " << o.status_reason;
  for (const auto& r : o.constraints) EXPECT_TRUE(r.reflown_satisfied) << r.name << " = " << r.reflown_value;
  EXPECT_LT(o.flight.liftoff_mass_kg, 154406.0);
}
