// The flight simulation against independent references: the adaptive integrator, the
// burn times m_p / mdot, the rocket equation, and ground contact.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "liftoff/design/launch_problem.hpp"
#include "liftoff/earth/frames.hpp"
#include "liftoff/flight/simulate.hpp"
#include "liftoff/io/mission_file.hpp"

using namespace liftoff;

namespace {
std::string case_path(const char* name) { return std::string(LIFTOFF_SOURCE_DIR) + "/cases/" + name; }
}  // namespace

TEST(Flight, BurnTimesAreMpOverMdot) {
  const io::MissionFile m = io::load_mission(case_path("kslv2-reference.yaml"));
  const auto in = flight::nominal_inputs(m);
  const auto fr = flight::simulate(m, in);
  ASSERT_TRUE(fr.ok()) << fr.message;
  // Table 2: 128200/1017, 36600/240, 10800/21.5 s (reference README section 1).
  const double t1 = fr.phases[0].duration_s + fr.phases[1].duration_s + fr.phases[2].duration_s;
  const double t2 = fr.phases[3].duration_s + fr.phases[4].duration_s;
  EXPECT_NEAR(t1, 128200.0 / 1017.0, 1e-9);
  EXPECT_NEAR(t2, 36600.0 / 240.0, 1e-9);
  EXPECT_NEAR(fr.phases[5].duration_s, 10800.0 / 21.5, 1e-9);
  // Mass bookkeeping: lift-off = payload + fairing + stages; dropped masses at separation.
  EXPECT_NEAR(fr.liftoff_mass_kg, 3000 + 900 + 143100 + 41900 + 12600, 1e-6);
  EXPECT_NEAR(fr.final.mass_kg, 3000 + 1800, 1e-6);
  // Ideal delta-v of stage 3 is the rocket equation v_ex ln(m_i / m_f).
  EXPECT_NEAR(fr.phases[5].ideal_delta_v_m_s, 3188.0 * std::log((3000.0 + 12600.0) / (3000.0 + 1800.0)), 1e-6);
}

TEST(Flight, FixedStepMatchesAdaptiveReferenceAtInsertion) {
  // The optimum of Case I, flown with the fixed RK4 steps and with Dormand-Prince at 1e-11.
  const io::MissionFile m = io::load_mission(case_path("kslv2-case1.yaml"));
  design::LaunchProblem p(m);
  design::SolverOptions so;
  so.verbose = false;
  const auto r = design::solve_ipopt(p, so);
  ASSERT_EQ(r.status, design::SolveStatus::optimal);
  const auto in = p.inputs_at(r.x);
  const auto fixed = flight::simulate(p.mission(), in);
  flight::SimulationOptions ao;
  ao.adaptive = true;
  const auto ref = flight::simulate(p.mission(), in, ao);
  ASSERT_TRUE(fixed.ok() && ref.ok());
  EXPECT_LT((fixed.final.r_eci - ref.final.r_eci).norm(), 10.0);
  EXPECT_LT((fixed.final.v_eci - ref.final.v_eci).norm(), 0.01);
}

TEST(Flight, ReferenceFlightFixedStepMatchesAdaptive) {
  io::MissionFile m = io::load_mission(case_path("kslv2-reference.yaml"));
  const auto in = flight::nominal_inputs(m);
  const auto fixed = flight::simulate(m, in);
  flight::SimulationOptions ao;
  ao.adaptive = true;
  const auto ref = flight::simulate(m, in, ao);
  ASSERT_TRUE(fixed.ok() && ref.ok());
  EXPECT_LT((fixed.final.r_eci - ref.final.r_eci).norm(), 10.0);
  EXPECT_LT((fixed.final.v_eci - ref.final.v_eci).norm(), 0.01);
  // The events happen at the same times in both (durations do not depend on the integrator).
  ASSERT_EQ(fixed.events.size(), ref.events.size());
  for (std::size_t k = 0; k < fixed.events.size(); ++k)
    EXPECT_NEAR(fixed.events[k].state.time_s, ref.events[k].state.time_s, 1e-9);
}

TEST(Flight, HittingTheGroundEndsCleanly) {
  // Pitch over to the horizon right after the vertical rise: the vehicle comes down.
  io::MissionFile m = io::load_mission(case_path("kslv2-reference.yaml"));
  m.phases[1].steering.values[0] = 0.0;
  const auto fr = flight::simulate(m, flight::nominal_inputs(m));
  EXPECT_EQ(fr.status, flight::FlightStatus::ground_impact);
  EXPECT_NE(fr.message.find("hit the ground"), std::string::npos);
  for (const auto& s : fr.samples) ASSERT_TRUE(std::isfinite(s.altitude_m) && std::isfinite(s.dynamic_pressure_Pa));
}

TEST(Flight, EveryMethodEndsAtTheGroundContactState) {
  // One ground-contact rule (issue 25): the fixed-step, the adaptive and the sample-free flight all end at
  // the first state below flight::ground_altitude_m, with that state's time, position and mass (the
  // adaptive flight used to report the phase-end position with the contact time).
  io::MissionFile m = io::load_mission(case_path("kslv2-reference.yaml"));
  m.phases[1].steering.values[0] = 0.0;
  flight::SimulationOptions fixed, adaptive, no_samples;
  adaptive.adaptive = true;
  no_samples.record_samples = false;
  const double ground = flight::ground_altitude_m(m);
  for (const flight::SimulationOptions& o : {fixed, adaptive, no_samples}) {
    const auto fr = flight::simulate(m, flight::nominal_inputs(m), o);
    ASSERT_EQ(fr.status, flight::FlightStatus::ground_impact);
    const double h = earth::geodetic_altitude(Vec3d(fr.final.r_eci), m.earth);
    EXPECT_LT(h, ground);
    EXPECT_GT(h, ground - 500.0);  // the first state below (one step or output interval of a fall)
    EXPECT_GT(fr.final.time_s, 1.0);
    if (!fr.samples.empty()) {
      EXPECT_EQ(fr.samples.back().time_s, fr.final.time_s);
      EXPECT_EQ(fr.samples.back().r_eci, fr.final.r_eci);
      EXPECT_EQ(fr.samples.back().mass_kg, fr.final.mass_kg);
    }
    EXPECT_NE(fr.message.find(fmt::format("T+{:.1f} s", fr.final.time_s)), std::string::npos) << fr.message;
  }
}

TEST(Flight, LossesAddUpToTheDeltaVBudget) {
  // sum of ideal stage delta-v = (V_f - V_i) + losses, up to the drag direction and J2
  // (paper Tables 3-5 identity): 31 m/s of 9828 on the reference flight.
  const io::MissionFile m = io::load_mission(case_path("kslv2-reference.yaml"));
  const auto fr = flight::simulate(m, flight::nominal_inputs(m));
  double ideal = 0.0;
  for (const auto& p : fr.phases) ideal += p.ideal_delta_v_m_s;
  const double gain = fr.final.v_eci.norm() - fr.initial.v_eci.norm();
  EXPECT_NEAR(ideal, gain + fr.final.losses.total_m_s(), 0.005 * ideal);
}

TEST(Flight, StrapOnBoostersBurnBesideTheCoreAndDrop) {
  // Two identical boosters ignite with stage 1 and are dropped at their burn-out.
  const std::string yaml = R"(
name: boosters
launch_site: {latitude_deg: 34.4, longitude_deg: 127.5, altitude_m: 140}
vehicle:
  payload_mass_kg: 3000
  stages:
    - {name: core, exhaust_velocity_m_s: 2923, mass_flow_kg_s: 1017, nozzle_exit_area_m2: 3.6,
       structural_mass_kg: 14900, propellant_mass_kg: 128200, reference_area_m2: 9.6, drag_coefficient: 0.3}
    - {name: upper, exhaust_velocity_m_s: 3188, mass_flow_kg_s: 60, structural_mass_kg: 3000, propellant_mass_kg: 30000}
  boosters:
    - {name: srb, count: 2, exhaust_velocity_m_s: 2600, mass_flow_kg_s: 200, structural_mass_kg: 2000,
       propellant_mass_kg: 12000}
flight:
  - {phase: rise, burn: [core, srb], duration_s: 10, steering: vertical}
  - {phase: kick, burn: [core, srb], duration_s: 10, steering: {pitch_deg: [86], yaw_deg: [90]}}
  - {phase: boosters, burn: [core, srb], until: burnout srb, steering: gravity_turn, events: [separate srb]}
  - {phase: core, burn: [core], until: burnout, steering: gravity_turn, events: [separate core]}
  - {phase: upper, burn: [upper], until: burnout, steering: {pitch_deg: [20, 0], yaw_deg: [90, 90]}}
)";
  const io::MissionFile m = io::parse_mission(yaml, "boosters.yaml");
  const auto fr = flight::simulate(m, flight::nominal_inputs(m));
  ASSERT_TRUE(fr.ok()) << fr.message;
  EXPECT_NEAR(fr.liftoff_mass_kg, 3000 + 143100 + 33000 + 2 * 14000, 1e-6);
  // Boosters burn m_p / mdot = 60 s; the core then burns the rest of its 126.06 s.
  EXPECT_NEAR(fr.phases[0].duration_s + fr.phases[1].duration_s + fr.phases[2].duration_s, 60.0, 1e-9);
  EXPECT_NEAR(fr.phases[3].duration_s, 128200.0 / 1017.0 - 60.0, 1e-9);
  ASSERT_EQ(fr.events.size(), 2u);
  EXPECT_EQ(fr.events[0].object, "srb");
  EXPECT_NEAR(fr.events[0].dropped_mass_kg, 2 * 2000.0, 1e-6);  // empty casings
  // Mass right after the booster drop: lift-off minus all burnt propellant minus the casings.
  const double burnt = 60.0 * (1017.0 + 2 * 200.0);
  EXPECT_NEAR(fr.phases[3].start.mass_kg, fr.liftoff_mass_kg - burnt - 4000.0, 1e-6);
  // The boosters' delta-v and losses count to the core stage they burn beside.
  EXPECT_EQ(fr.phases[2].stage_of_record, 0);
  EXPECT_NEAR(fr.final.mass_kg, 3000 + 3000, 1e-6);
}
