// `flight: auto` (io/auto_sequence): the sequences liftoff writes for a two-stage, a three-stage and
// boosted vehicles, that `liftoff sequence`'s text reloads to the same phases, and a solve of Case I's
// vehicle with no flight list (docs/mission-file.md, "flight: auto").
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "liftoff/design/launch_problem.hpp"
#include "liftoff/design/optimize.hpp"
#include "liftoff/design/status.hpp"
#include "liftoff/io/auto_sequence.hpp"
#include "liftoff/io/mission_file.hpp"

using namespace liftoff;

namespace {

std::string read_case(const std::string& rel) {
  std::ifstream f(std::string(LIFTOFF_SOURCE_DIR) + "/" + rel);
  std::stringstream t;
  t << f.rdbuf();
  return t.str();
}

// The case file with its flight list removed (an empty block spliced in its place).
std::string without_flight(const std::string& rel) { return io::splice_flight(read_case(rel), ""); }

// The case with its flight list removed and `key` replaced by `value`, loaded.
io::MissionFile load_auto_with(const std::string& rel, const std::string& key, const std::string& value) {
  std::string text = without_flight(rel);
  text.replace(text.find(key), key.size(), value);
  return io::parse_mission(text, rel + " (edited, flight: auto)");
}

io::MissionFile load_auto(const std::string& rel) { return io::parse_mission(without_flight(rel), rel + " (flight: auto)"); }

std::string law(const mission::Phase& p) { return p.steering.law; }
std::string element(const io::MissionFile& m, int e) { return m.vehicle.elements[e].name; }

bool separates(const io::MissionFile& m, const mission::Phase& p, const std::string& name) {
  for (const auto& ev : p.events)
    if (ev.kind == mission::EventKind::separate && element(m, ev.element) == name) return true;
  return false;
}

bool jettisons(const mission::Phase& p) {
  for (const auto& ev : p.events)
    if (ev.kind == mission::EventKind::jettison_fairing) return true;
  return false;
}

// Node count of a pitch/yaw phase (values: pitch and yaw per node).
std::size_t nodes(const mission::Phase& p) { return p.steering.values.size() / 2; }

// What every auto sequence must be: vertical from the pad, a pitch-over of at least two nodes, a
// gravity turn, every element separated once in order, the fairing dropped once.
void expect_common_shape(const io::MissionFile& m) {
  ASSERT_GE(m.phases.size(), 4u);
  EXPECT_EQ(law(m.phases[0]), "vertical");
  EXPECT_EQ(m.phases[0].duration_kind, mission::DurationKind::fixed);
  EXPECT_EQ(law(m.phases[1]), "pitch_yaw");
  EXPECT_GE(nodes(m.phases[1]), 2u);
  EXPECT_EQ(law(m.phases[2]), "gravity_turn");
  int jettisoned = 0;
  for (const auto& p : m.phases) jettisoned += jettisons(p) ? 1 : 0;
  EXPECT_EQ(jettisoned, m.vehicle.fairing ? 1 : 0);
  EXPECT_EQ(m.phases.back().duration_kind, mission::DurationKind::burnout);
  EXPECT_NE(law(m.phases.back()), "gravity_turn");
}

}  // namespace

// Falcon 9: vertical, pitch-over, gravity turn to stage-1 burn-out, stage 2 with the fairing
// dropped in its first phase, then to burn-out with three nodes.
TEST(AutoSequence, TwoStageVehicle) {
  const auto m = load_auto("cases/launchers/falcon9-min-mass.yaml");
  expect_common_shape(m);
  ASSERT_EQ(m.phases.size(), 5u);
  EXPECT_TRUE(separates(m, m.phases[2], "stage1"));
  EXPECT_EQ(m.phases[2].duration_kind, mission::DurationKind::burnout);
  EXPECT_TRUE(jettisons(m.phases[3]));
  EXPECT_EQ(m.phases[3].duration_kind, mission::DurationKind::fixed);
  EXPECT_EQ(element(m, m.phases[4].burning.at(0)), "stage2");
  EXPECT_EQ(nodes(m.phases[4]), 3u);
}

// Case I's vehicle (lift-off T/W 1.32): the rule gives the paper's 10 s vertical rise and 15 s
// pitch-over within a second; three stages separated in order.
TEST(AutoSequence, ThreeStageVehicle) {
  const auto m = load_auto("cases/kslv2-case1.yaml");
  expect_common_shape(m);
  ASSERT_EQ(m.phases.size(), 6u);
  EXPECT_NEAR(m.phases[0].duration_s, 10.0, 1.0);
  EXPECT_NEAR(m.phases[1].duration_s, 15.0, 1.0);
  EXPECT_TRUE(separates(m, m.phases[2], "stage1"));
  EXPECT_TRUE(jettisons(m.phases[3]));
  EXPECT_TRUE(separates(m, m.phases[4], "stage2"));
  EXPECT_EQ(element(m, m.phases[5].burning.at(0)), "stage3");
  EXPECT_TRUE(m.phases[5].events.empty());
}

// Low lift-off T/W (Atlas V 401, 1.17) gets a longer vertical rise than Case I's 1.32.
TEST(AutoSequence, VerticalRiseFollowsThrustToWeight) {
  const auto atlas = load_auto("cases/launchers/atlas-v-401-min-mass.yaml");
  const auto case1 = load_auto("cases/kslv2-case1.yaml");
  EXPECT_GT(atlas.phases[0].duration_s, 1.5 * case1.phases[0].duration_s);
  EXPECT_LE(atlas.phases[0].duration_s, 40.0);
}

// Strap-ons burn from the pad with the core and drop at their burn-out; the core goes on alone,
// steered (it burns more than 100 s longer than its strap-ons in all three) and drops the fairing.
TEST(AutoSequence, BoostedVehicles) {
  for (const char* rel : {"cases/launchers/soyuz-2-1a-min-mass.yaml", "cases/launchers/ariane5-eca-min-mass.yaml",
                          "cases/launchers/h2a-202-max-payload.yaml"}) {
    SCOPED_TRACE(rel);
    const auto m = load_auto(rel);
    expect_common_shape(m);
    const int booster = static_cast<int>(m.vehicle.elements.size()) - 1;  // one group in each
    ASSERT_EQ(m.vehicle.elements[booster].kind, vehicle::ElementKind::booster);
    for (int k : {0, 1, 2}) EXPECT_EQ(m.phases[k].burning.size(), 2u);
    EXPECT_EQ(m.phases[2].burnout_element, booster);
    EXPECT_TRUE(separates(m, m.phases[2], element(m, booster)));
    EXPECT_EQ(law(m.phases[3]), "pitch_yaw");
    EXPECT_EQ(m.phases[3].burning, std::vector<int>{0});
    EXPECT_TRUE(jettisons(m.phases[3]));
    EXPECT_EQ(m.phases[4].burning, std::vector<int>{0});
    EXPECT_TRUE(separates(m, m.phases[4], element(m, 0)));
  }
}

// Delta II's two strap-on groups burn equally long: both lit on the pad, dropped together.
TEST(AutoSequence, StrapOnGroupsWithOneBurnOutDropTogether) {
  const auto m = load_auto("cases/launchers/delta2-7920-min-mass.yaml");
  expect_common_shape(m);
  EXPECT_EQ(m.phases[0].burning.size(), 3u);
  EXPECT_TRUE(separates(m, m.phases[2], "gem_ground"));
  EXPECT_TRUE(separates(m, m.phases[2], "gem_air"));
}

// Minotaur I (four solids, vacuum Isp below 300 s): no restart, so no coast even to a high orbit.
TEST(AutoSequence, FourSolidStagesNeverCoast) {
  const auto m = load_auto_with("cases/launchers/minotaur1-min-mass.yaml", "altitude_km: 185", "altitude_km: 1500");
  expect_common_shape(m);
  for (const auto& p : m.phases) EXPECT_FALSE(p.burning.empty()) << p.name;
}

// A circular target above 1,000 km with a liquid upper stage: burn to a transfer, coast (free),
// circularise with the rest of the propellant.
TEST(AutoSequence, HighCircularTargetCoastsAndCircularises) {
  const auto m = load_auto_with("cases/kslv2-case1.yaml", "altitude_km: 300", "altitude_km: 1500");
  expect_common_shape(m);
  const std::size_t n = m.phases.size();
  ASSERT_EQ(n, 8u);
  EXPECT_EQ(m.phases[n - 3].duration_kind, mission::DurationKind::free);
  EXPECT_TRUE(m.phases[n - 2].burning.empty());
  EXPECT_EQ(m.phases[n - 2].duration_kind, mission::DurationKind::free);
  EXPECT_GT(m.phases[n - 2].duration_s, 1800.0);  // half a transfer ellipse to 1,500 km: about 50 min
  EXPECT_EQ(m.phases[n - 1].burning, m.phases[n - 3].burning);
}

// With a heat-flux limit the fairing phase is free: the optimizer drops it as early as allowed.
TEST(AutoSequence, HeatFluxLimitFreesTheFairingPhase) {
  const auto m = load_auto_with("cases/kslv2-case1.yaml", "objective: min_liftoff_mass",
                                "objective: min_liftoff_mass\n  max_fairing_heat_flux_W_m2: 1135");
  ASSERT_TRUE(jettisons(m.phases[3]));
  EXPECT_EQ(m.phases[3].duration_kind, mission::DurationKind::free);
}

// `flight: auto` and no flight key give the same phases.
TEST(AutoSequence, AutoKeyEqualsNoKey) {
  const auto a = load_auto("cases/kslv2-case1.yaml");
  const auto b = io::parse_mission(io::splice_flight(read_case("cases/kslv2-case1.yaml"), "flight: auto\n"), "auto.yaml");
  ASSERT_EQ(a.phases.size(), b.phases.size());
  for (std::size_t k = 0; k < a.phases.size(); ++k) EXPECT_EQ(a.phases[k].name, b.phases[k].name);
}

// `liftoff sequence`'s text (the file with the list written out) reloads to the same phases,
// and keeps the file's other keys and comments.
TEST(AutoSequence, WrittenSequenceReloadsToTheSamePhases) {
  for (const char* rel : {"cases/kslv2-case1.yaml", "cases/launchers/soyuz-2-1a-max-payload.yaml",
                          "cases/launchers/delta2-7920-min-mass.yaml", "cases/launchers/electron-min-mass.yaml"}) {
    SCOPED_TRACE(rel);
    const std::string text = without_flight(rel);
    const auto a = io::parse_mission(text, "auto.yaml");
    const io::YamlReader rd("auto.yaml");
    const std::string written = io::splice_flight(text, io::flight_yaml(io::auto_sequence(rd, YAML::Load(text), a)));
    EXPECT_NE(written.find("\n  - phase: pitch-over\n"), std::string::npos);
    const std::string original = read_case(rel);
    EXPECT_NE(written.find(original.substr(0, original.find('\n'))), std::string::npos);  // comments kept
    const auto b = io::parse_mission(written, "written.yaml");
    EXPECT_FALSE(io::wants_auto_sequence(rd, YAML::Load(written)));
    ASSERT_EQ(a.phases.size(), b.phases.size());
    for (std::size_t k = 0; k < a.phases.size(); ++k) {
      const auto &p = a.phases[k], &q = b.phases[k];
      EXPECT_EQ(p.name, q.name);
      EXPECT_EQ(p.burning, q.burning);
      EXPECT_EQ(p.duration_kind, q.duration_kind);
      EXPECT_EQ(p.duration_s, q.duration_s);
      EXPECT_EQ(p.burnout_element, q.burnout_element);
      EXPECT_EQ(p.steering.law, q.steering.law);
      EXPECT_EQ(p.steering.values.size(), q.steering.values.size());
      for (std::size_t j = 0; j < p.steering.values.size(); ++j) EXPECT_DOUBLE_EQ(p.steering.values[j], q.steering.values[j]);
      ASSERT_EQ(p.events.size(), q.events.size());
      for (std::size_t j = 0; j < p.events.size(); ++j) EXPECT_EQ(p.events[j].element, q.events[j].element);
    }
  }
}

// Splicing: an absent flight goes before optimize (and the comment above it); a present one is replaced.
TEST(AutoSequence, SpliceKeepsTheRestOfTheFile) {
  const std::string text = "name: x\n# the vehicle\nvehicle: {}\n# the problem\noptimize: {}\n";
  EXPECT_EQ(io::splice_flight(text, "flight: auto\n"), "name: x\n# the vehicle\nvehicle: {}\nflight: auto\n\n# the problem\noptimize: {}\n");
  const std::string with = "name: x\nflight:\n  - phase: a\n  # inner\n  - phase: b\n\n# next\noptimize: {}\n";
  EXPECT_EQ(io::splice_flight(with, "flight: auto\n"), "name: x\nflight: auto\n\n# next\noptimize: {}\n");
}

// Case I's vehicle with no flight list (under the file's `gravity_turn_start: free`) converges near
// Case I's 154,406 kg: 152,704 kg measured (two pitch-over nodes instead of one, the fairing dropped
// after 40 s of stage 2 instead of 60 s). IPOPT stops at its acceptable tolerances, as it does on the
// Case I file with a two-node pitch-over (154,280 kg, acceptable): docs/validation.md.
TEST(AutoSequence, CaseOneVehicleConverges) {
  const auto m = load_auto("cases/kslv2-case1.yaml");
  design::LaunchProblem p(m);
  design::SolverOptions so;
  so.verbose = false;
  const auto o = design::optimize(p, design::Solver::ipopt, so);
  EXPECT_TRUE(o.status == "optimal" || o.status == "acceptable") << o.status << ": " << o.status_reason;
  EXPECT_NEAR(o.flight.liftoff_mass_kg, 154406.0, 0.02 * 154406.0);
  fmt::print("Case I vehicle, flight: auto: {} in {} iterations, lift-off mass {:.1f} kg\n", o.status, o.solve.iterations, o.flight.liftoff_mass_kg);
}

namespace {
// A single stage (Atlas-like "stage and a half" when `boosters`), no flight list.
std::string single_stage(bool boosters) {
  std::string s = R"(launch_site: {latitude_deg: 28.5, longitude_deg: -80.6}
vehicle:
  payload_mass_kg: 1000
  fairing: {name: fairing, mass_kg: 200}
  stages:
    - {name: core, isp_vacuum_s: 340, thrust_vacuum_kN: 2000, isp_sea_level_s: 300, structural_mass_kg: 8000, propellant_mass_kg: 100000}
)";
  if (boosters)
    s += "  boosters:\n    - {name: srb, count: 2, isp_vacuum_s: 280, mass_flow_kg_s: 300, isp_sea_level_s: 250, structural_mass_kg: 3000, "
         "propellant_mass_kg: 27000}\n";
  return s + "optimize:\n  objective: max_payload\n  target_orbit: {altitude_km: 200, circular: true, inclination_deg: 30}\n";
}
}  // namespace

// One stage: the gravity turn ends after the strap-ons (or after half the remaining burn) and the
// core is steered to burn-out with three nodes, dropping the fairing there.
TEST(AutoSequence, SingleStageWithAndWithoutStrapOns) {
  for (bool boosters : {true, false}) {
    SCOPED_TRACE(boosters);
    const auto m = io::parse_mission(single_stage(boosters), "single.yaml");
    expect_common_shape(m);
    ASSERT_EQ(m.phases.size(), 4u);
    EXPECT_EQ(m.phases[2].duration_kind, boosters ? mission::DurationKind::burnout : mission::DurationKind::fixed);
    if (boosters) {
      EXPECT_TRUE(separates(m, m.phases[2], "srb"));
    } else {  // 167 s of burn: half of what is left after the vertical rise and pitch-over
      const double burn_s = 100000.0 / (2000e3 / (340 * 9.80665));
      EXPECT_NEAR(m.phases[2].duration_s, 0.5 * (burn_s - m.phases[0].duration_s - m.phases[1].duration_s), 1.0);
    }
    EXPECT_EQ(nodes(m.phases[3]), 3u);
    EXPECT_TRUE(jettisons(m.phases[3]));
  }
}
