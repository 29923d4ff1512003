// A flight resumed from a kept state (flight/checkpoint.hpp) against the whole flight flown from
// the pad: bit-identical, at every phase it may resume from, for a vehicle with strap-on boosters
// and a fairing and for Case I (samples, events, phase records, the final state); and a flight
// whose inputs differ before the kept phase is flown whole.
#include <gtest/gtest.h>

#include "liftoff/flight/checkpoint.hpp"
#include "liftoff/flight/simulate.hpp"
#include "liftoff/io/mission_file.hpp"

using namespace liftoff;

namespace {

void expect_same_record(const flight::StateRecord<double>& a, const flight::StateRecord<double>& b) {
  EXPECT_EQ(a.time_s, b.time_s);
  EXPECT_EQ(a.r_eci, b.r_eci);
  EXPECT_EQ(a.v_eci, b.v_eci);
  EXPECT_EQ(a.mass_kg, b.mass_kg);
  EXPECT_EQ(a.losses.total_m_s(), b.losses.total_m_s());
}

void expect_same_flight(const flight::FlightResult<double>& a, const flight::FlightResult<double>& b) {
  ASSERT_EQ(a.status, b.status);
  expect_same_record(a.final, b.final);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    EXPECT_EQ(a.samples[i].r_eci, b.samples[i].r_eci) << "sample " << i;
    EXPECT_EQ(a.samples[i].dynamic_pressure_Pa, b.samples[i].dynamic_pressure_Pa) << "sample " << i;
    EXPECT_EQ(a.samples[i].phase, b.samples[i].phase) << "sample " << i;
  }
  ASSERT_EQ(a.phases.size(), b.phases.size());
  for (std::size_t p = 0; p < a.phases.size(); ++p) {
    expect_same_record(a.phases[p].end, b.phases[p].end);
    EXPECT_EQ(a.phases[p].pitch_end_rad, b.phases[p].pitch_end_rad);
  }
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t e = 0; e < a.events.size(); ++e) EXPECT_EQ(a.events[e].dropped_mass_kg, b.events[e].dropped_mass_kg);
  EXPECT_EQ(a.consumed_kg, b.consumed_kg);
}

// Every steering value of the phases from `first` on moved by `delta` (a different upper ascent).
flight::FlightInputs<double> steered(flight::FlightInputs<double> in, std::size_t first, double delta) {
  for (std::size_t p = first; p < in.steering.size(); ++p)
    for (double& v : in.steering[p]) v += delta;
  return in;
}

void check_every_phase(const char* file) {
  const io::MissionFile m = io::load_mission(std::string(LIFTOFF_SOURCE_DIR) + "/cases/" + file);
  const auto nominal = flight::nominal_inputs(m);
  const std::size_t n = m.phases.size();
  int resumed = 0;
  for (std::size_t k = 1; k < n; ++k) {
    SCOPED_TRACE(std::string(file) + ", resumed at phase " + m.phases[k].name);
    flight::FlightCheckpoint c;
    c.phase = int(k);
    flight::SimulationOptions keep, resume;
    keep.save = &c;
    resume.resume = &c;
    const auto first = flight::simulate(m, nominal, keep);
    ASSERT_TRUE(first.ok()) << first.message;
    ASSERT_TRUE(c.kept);
    const auto in = steered(nominal, k, 0.3 * constants::deg);
    ASSERT_TRUE(flight::resumable(c, m, in));
    expect_same_flight(flight::simulate(m, in, resume), flight::simulate(m, in));
    ++resumed;
    // Inputs that differ before the kept phase: not resumable, the whole flight is flown.
    const auto earlier = steered(nominal, k - 1, 0.3 * constants::deg);
    bool differs = false;
    for (double v : nominal.steering[k - 1]) differs = differs || std::isfinite(v);
    if (differs) {
      EXPECT_FALSE(flight::resumable(c, m, earlier));
      expect_same_flight(flight::simulate(m, earlier, resume), flight::simulate(m, earlier));
    }
    auto heavier = in;
    heavier.payload_mass_kg += 1.0;
    EXPECT_FALSE(flight::resumable(c, m, heavier));
    const io::MissionFile other = m;  // an equal mission, another object
    EXPECT_FALSE(flight::resumable(c, other, in));
  }
  EXPECT_EQ(resumed, int(n) - 1);
}

}  // namespace

TEST(FlightCheckpoint, AResumedFlightIsTheWholeFlightBitForBit) {
  check_every_phase("kslv2-case1.yaml");
  check_every_phase("benchmarks/delta3-betts.yaml");
}

TEST(FlightCheckpoint, AFlightThatDoesNotReachThePhaseKeepsNothing) {
  const io::MissionFile m = io::load_mission(std::string(LIFTOFF_SOURCE_DIR) + "/cases/kslv2-case1.yaml");
  auto in = flight::nominal_inputs(m);
  for (double& v : in.steering[1]) v = -40.0 * constants::deg;  // pitch into the ground during the pitch-over
  flight::FlightCheckpoint c;
  c.phase = int(m.phases.size()) - 1;
  flight::SimulationOptions keep;
  keep.save = &c;
  const auto f = flight::simulate(m, in, keep);
  ASSERT_FALSE(f.ok());
  EXPECT_FALSE(c.kept);
  EXPECT_FALSE(flight::resumable(c, m, in));
}
