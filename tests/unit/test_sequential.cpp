// The sequential staging-trajectory method (src/liftoff/sequential) against the simultaneous optimum.
#include <gtest/gtest.h>

#include "liftoff/design/status.hpp"

#include <chrono>
#include <cmath>

#include "liftoff/design/launch_problem.hpp"
#include "liftoff/design/optimize.hpp"
#include "liftoff/io/mission_file.hpp"
#include "liftoff/io/sequential_json.hpp"
#include "liftoff/sequential/sequential.hpp"

namespace {

using namespace liftoff;

io::MissionFile case1() { return io::load_mission(std::string(LIFTOFF_SOURCE_DIR) + "/cases/kslv2-case1.yaml"); }

TEST(Sequential, IdealVelocityGainAndFairingBooking) {
  const io::MissionFile m = case1();
  // Reference README section 1: 7725.76 - 383.76 = 7342 m/s.
  EXPECT_NEAR(sequential::ideal_velocity_gain_m_s(m), 7342.0, 0.5);
  const auto b = sequential::fairing_booking(m);
  ASSERT_TRUE(b.present);
  EXPECT_EQ(b.stage_index, 1);
  EXPECT_FALSE(b.at_burnout);
  EXPECT_DOUBLE_EQ(b.time_into_burn_s, 60.0);
  // The sized stage 2 drops the fairing after 60 s of its burn: fraction = 60 mdot / m_p.
  const auto r = sequential::size_with_losses(m, 7342.0, {1500, 300, 100});
  const auto f = sequential::fairing_spec(m, b, r.serial.stages[1].propellant_mass_kg);
  EXPECT_NEAR(f.jettison_fraction_of_stage_propellant * r.serial.stages[1].propellant_mass_kg, 60.0 * 240.0, 1e-6);
  EXPECT_NEAR(r.serial.stages[0].delta_v_m_s + r.serial.stages[1].delta_v_m_s + r.serial.stages[2].delta_v_m_s, 7342.0 + 1900.0, 1e-6);
}

TEST(Sequential, Case1EndsWithAStatusAndIsNotLighterThanSimultaneous) {
  const io::MissionFile m = case1();
  sequential::SequentialOptions opt;
  opt.max_iterations = 30;
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = sequential::run(m, opt);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // From the defaults the loop must converge on Case I: a failing sequential method fails this test.
  ASSERT_EQ(r.status, sequential::SequentialStatus::converged) << r.message;
  EXPECT_FALSE(r.message.empty());
  ASSERT_GE(r.history.size(), 1u);
  EXPECT_LE(int(r.history.size()), opt.max_iterations);
  for (std::size_t i = 0; i < r.history.size(); ++i) {
    const auto& h = r.history[i];
    EXPECT_EQ(h.index, int(i) + 1);
    EXPECT_EQ(h.stages.size(), 3u);
    EXPECT_GT(h.liftoff_mass_kg, 0.0);
    EXPECT_FALSE(h.inner_status.empty());
    EXPECT_GE(h.wall_time_s, 0.0);
    if (i + 1 < r.history.size()) {
      EXPECT_TRUE(std::isfinite(h.payload_optimal_kg));  // every completed iteration
    }
  }
  const auto j = io::sequential_json(r);
  EXPECT_EQ(j["history"].size(), r.history.size());
  EXPECT_EQ(j["iterations"].get<int>(), int(r.history.size()));
  EXPECT_EQ(j["status"].get<std::string>(), design::name_of(r.status));
  EXPECT_LT(elapsed, 60.0);

  {
    EXPECT_LT(std::abs(r.history.back().payload_error), 1e-3);
    ASSERT_TRUE(r.design_flown);
    const double seq_mass = j["liftoff_mass_kg"].get<double>();
    EXPECT_NEAR(seq_mass, r.history.back().liftoff_mass_kg, 1e-6 * seq_mass);
    design::LaunchProblem problem(m);
    design::SolverOptions so;
    so.verbose = false;
    const auto sim = design::optimize(problem, m.problem.solver, so);
    ASSERT_TRUE(design::accepted(sim.status)) << sim.status;
    const double sim_mass = sim.flight.liftoff_mass_kg;
    // Both are feasible designs of the same problem: the simultaneous optimum is never heavier
    // (up to the 0.1 % payload tolerance of the sequential criterion).
    EXPECT_GE(seq_mass, sim_mass * (1.0 - 1e-3)) << "sequential " << seq_mass << " kg vs simultaneous " << sim_mass;
  }
}

}  // namespace

namespace {

using namespace liftoff;

io::MissionFile test_vehicle(const char* file) {
  return io::load_mission(std::string(LIFTOFF_SOURCE_DIR) + "/tests/staging/" + file);
}

TEST(Sequential, BoosterGroupsOfTheMissionFile) {
  const io::MissionFile m = test_vehicle("solids-in-two-groups.yaml");
  const auto v = sequential::parallel_vehicle(m);
  ASSERT_EQ(v.stages.size(), 2u);
  ASSERT_EQ(v.boosters.size(), 2u);
  EXPECT_DOUBLE_EQ(v.core_mass_flow_kg_s, 400.0);
  EXPECT_DOUBLE_EQ(v.boosters[0].mass_flow_kg_s, 6 * 90.0);
  EXPECT_EQ(v.boosters[0].lit_by, -1);
  EXPECT_DOUBLE_EQ(v.boosters[1].mass_flow_kg_s, 3 * 90.0);
  EXPECT_EQ(v.boosters[1].lit_by, 0);  // air-lit at the ground-lit group's separation
  const auto b = sequential::fairing_booking(m);
  EXPECT_EQ(b.stage_index, 1);
  EXPECT_DOUBLE_EQ(b.time_into_burn_s, 30.0);
}

TEST(Sequential, StagedBoosterVehicleIsWrittenPerUnit) {
  // The loss-free sizing written into the mission: per-unit booster masses, eps held, the lift-off mass of the
  // mission's elements equal to the staging's.
  // (one group with a fairing: the two-group optimum with its fairing booking takes seconds; its brute-force
  // check is in test_parallel_staging.cpp)
  for (const char* file : {"core-four-liquid-strapons.yaml"}) {
    io::MissionFile m = test_vehicle(file);
    const auto r = sequential::loss_free_staging(m, 9300.0);
    ASSERT_EQ(r.boosters.size(), m.vehicle.elements.size() - r.serial.stages.size()) << file;
    sequential::apply_sizing(r, m);
    double total = m.vehicle.payload_mass_kg + m.vehicle.fairing->mass_kg;
    for (const auto& el : m.vehicle.elements)
      total += el.count * (el.structural_mass_kg + el.propellant_mass_kg(el.structural_mass_kg));
    EXPECT_NEAR(total, r.serial.liftoff_mass_kg, 1e-6 * total) << file;
    const int n = int(r.serial.stages.size());
    for (std::size_t g = 0; g < r.boosters.size(); ++g) {
      const auto& el = m.vehicle.elements[n + g];
      EXPECT_NEAR(el.count * el.structural_mass_kg, r.boosters[g].structural_mass_kg, 1e-9 * r.boosters[g].structural_mass_kg);
    }
    double dv = 0;
    for (const auto& s : r.serial.stages) dv += s.delta_v_m_s;
    EXPECT_NEAR(dv, 9300.0, 1e-6 * 9300.0) << file;
  }
}

// H-IIA 202's solid boosters burn beside a hydrogen core at a lower exhaust velocity: the loss-free P_S drops
// them, so they are held at the file's size (the flight needs their thrust) and the core and stage 2 are sized.
TEST(Sequential, BoostersTheLossFreeOptimumDropsAreHeldAtTheFileSize) {
  const io::MissionFile m = io::load_mission(std::string(LIFTOFF_SOURCE_DIR) + "/cases/launchers/h2a-202-min-mass.yaml");
  const auto r = sequential::loss_free_staging(m, 9300.0);
  ASSERT_EQ(r.held_groups.size(), 1u);
  EXPECT_EQ(r.held_groups[0], "srb_a");
  const auto& el = m.vehicle.elements[2];
  EXPECT_NEAR(r.boosters[0].propellant_mass_kg, el.count * el.propellant_mass_kg(el.structural_mass_kg), 1e-6);
  double dv = 0;
  for (const auto& s : r.serial.stages) dv += s.delta_v_m_s;
  EXPECT_NEAR(dv, 9300.0, 1e-6 * 9300.0);
  const auto lossy = sequential::size_with_losses(m, 7300.0, {1500, 300});
  EXPECT_EQ(lossy.held_groups.size(), 1u);
}

TEST(Sequential, FailedTrajectoryStepNamesIterationStepAndCause) {
  const io::MissionFile m = io::load_mission(std::string(LIFTOFF_SOURCE_DIR) + "/cases/kslv2-case1.yaml");
  sequential::SequentialOptions opt;
  opt.inner_max_iterations = 2;  // the trajectory step cannot finish
  opt.enlargements = 0;
  opt.max_iterations = 3;
  const auto r = sequential::run(m, opt);
  EXPECT_EQ(r.status, sequential::SequentialStatus::failed);
  EXPECT_EQ(r.stopped_iteration, 1);
  EXPECT_EQ(r.stopped_step, sequential::SequentialStep::trajectory);
  EXPECT_NE(r.cause.find("iteration_limit"), std::string::npos) << r.cause;
  EXPECT_NE(r.message.find("iteration 1, step 'trajectory'"), std::string::npos) << r.message;
  ASSERT_EQ(r.history.size(), 1u);
  const auto j = io::sequential_json(r);
  EXPECT_EQ(j["stopped_step"].get<std::string>(), "trajectory");
  // The program's first guess (docs/first-guess.md) reaches the orbit: the first losses come from its flight.
  EXPECT_EQ(j["initial_losses_source"].get<std::string>(), "first flight");
}

TEST(Sequential, ThrustToWeightBoundsAreTheFilesIgnitionMasses) {
  // Falcon 9 (cases/launchers/falcon9-min-mass.yaml): payload 22,800 kg, fairing 1,700 kg dropped by stage 2,
  // stage 2 3,900 + 92,670 kg: stage 2 weighs 121,070 kg at ignition in the file; stage 1 has no bound.
  const io::MissionFile m = io::load_mission(std::string(LIFTOFF_SOURCE_DIR) + "/cases/launchers/falcon9-min-mass.yaml");
  const auto b = sequential::ignition_mass_bounds(m);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_TRUE(std::isinf(b[0]));
  EXPECT_NEAR(b[1], 22800.0 + 1700.0 + 3900.0 + 92670.0, 1e-6);
  // The loss-free P_S at 9300 m/s gives stage 2 more than that: the bound holds it there, and costs lift-off mass.
  const auto bounded = sequential::loss_free_staging(m, 9300.0);
  const auto free = sequential::loss_free_staging(m, 9300.0, false);
  ASSERT_EQ(bounded.serial.active_ignition_bounds, std::vector<int>{1});
  EXPECT_NEAR(bounded.serial.stages[1].initial_mass_kg, b[1], 1e-6 * b[1]);
  EXPECT_GT(free.serial.stages[1].initial_mass_kg, b[1]);
  EXPECT_GT(bounded.serial.liftoff_mass_kg, free.serial.liftoff_mass_kg);
  // With boosters (Delta II, one stage above the core): stage 2 weighs 5,089 + 840 + 950 + 6,004 = 12,883 kg at
  // ignition in the file; the scan over the upper delta-v ends at that bound, and it is reported.
  const io::MissionFile d2 = io::load_mission(std::string(LIFTOFF_SOURCE_DIR) + "/cases/launchers/delta2-7920-min-mass.yaml");
  const auto held = sequential::loss_free_staging(d2, 9300.0);
  ASSERT_EQ(held.serial.active_ignition_bounds, std::vector<int>{1});
  EXPECT_NEAR(held.serial.stages[1].initial_mass_kg, 5089.0 + 840.0 + 950.0 + 6004.0, 1e-3);
}

}  // namespace
