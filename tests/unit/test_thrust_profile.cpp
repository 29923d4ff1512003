// Thrust profiles of solid motors (issue 11, docs/models/thrust-profile.md): a published curve
// flies as published (burn time, thrust at the curve's points, total impulse, propellant burnt),
// and the derivatives of a problem with a profiled stage match central differences.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "liftoff/design/launch_problem.hpp"
#include "liftoff/flight/flight_inputs.hpp"
#include "liftoff/flight/simulate.hpp"
#include "liftoff/io/mission_file.hpp"
#include "jacobian_check.hpp"

using namespace liftoff;

namespace {
std::string case_path(const char* name) { return std::string(LIFTOFF_SOURCE_DIR) + "/cases/" + name; }

std::string read(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// Estes C6 (18 mm black-powder motor), RASP file "made from NAR published data" of 3 Oct 2000,
// thrustcurve.org (Estes_C6.eng): time [s], thrust [N]; the file's implicit (0, 0) first point
// added. Propellant 0.0108 kg, total 0.0231 kg, burn time 1.86 s.
const std::vector<double> kC6Time_s = {0.0,   0.031, 0.092, 0.139, 0.192, 0.209, 0.231, 0.248, 0.292,
                                       0.370, 0.475, 0.671, 0.702, 0.723, 0.850, 1.063, 1.211, 1.242,
                                       1.303, 1.468, 1.656, 1.821, 1.834, 1.847, 1.860};
const std::vector<double> kC6Thrust_N = {0.0,   0.946, 4.826, 9.936, 14.090, 11.446, 7.381, 6.151, 5.489,
                                         4.921, 4.448, 4.258, 4.542, 4.164, 4.448,  4.353,  4.353, 4.069,
                                         4.258, 4.353, 4.448, 4.448, 2.933, 1.325,  0.0};
constexpr double kC6Propellant_kg = 0.0108;
constexpr double kC6Total_kg = 0.0231;

std::string yaml_list(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += fmt::format("{}{:.17g}", i ? ", " : "", v[i]);
  return s + "]";
}

double curve_impulse_Ns() {  // trapezoids: the RASP curve is linear between its points
  double impulse = 0.0;
  for (std::size_t i = 1; i < kC6Time_s.size(); ++i)
    impulse += 0.5 * (kC6Thrust_N[i] + kC6Thrust_N[i - 1]) * (kC6Time_s[i] - kC6Time_s[i - 1]);
  return impulse;
}
}  // namespace

TEST(ThrustProfile, InverseAndMeanOfTheNormalisedCurve) {
  const auto p = vehicle::ThrustProfile::from_curve(kC6Time_s, kC6Thrust_N);
  EXPECT_DOUBLE_EQ(p.burnt_at(1.0), 1.0);
  EXPECT_NEAR(p.time_at(1.0), 1.0, 1e-9);
  for (double u : {0.0, 0.003, 0.05, 0.1, 0.1033, 0.5, 0.99, 0.999}) EXPECT_NEAR(p.time_at(p.burnt_at(u)), u, 1e-9) << u;
  // The mean thrust fraction is 1: f at the peak is the peak over the mean thrust.
  EXPECT_NEAR(p.thrust_at(0.192 / 1.86), 14.090 / (curve_impulse_Ns() / 1.86), 1e-9);
}

// A vertical C6 flight: the motor burns for the curve's 1.86 s, its thrust at each point of the
// published curve is the published one, the impulse is the curve's integral and m_p is burnt.
TEST(ThrustProfile, EstesC6FliesItsPublishedCurve) {
  const std::string text = fmt::format(R"(name: Estes C6 vertical
launch_site: {{latitude_deg: 0, longitude_deg: 0, altitude_m: 0}}
vehicle:
  payload_mass_kg: 10
  stages:
    - name: c6
      exhaust_velocity_m_s: 800
      mass_flow_kg_s: 10
      nozzle_exit_area_m2: 0
      structural_mass_kg: 12.3
      propellant_mass_kg: 10.8
      reference_area_m2: 1
      drag_coefficient: 0
      thrust_profile: {{time_s: {}, relative_thrust: {}}}
flight:
  - phase: boost
    burn: [c6]
    steering: vertical
    until: burnout
    steps: 1860
)", yaml_list(kC6Time_s), yaml_list(kC6Thrust_N));
  io::MissionFile m = io::parse_mission(text, "c6.yaml");
  // The motor itself, below the loader's plausibility floors for launch vehicles.
  auto& el = m.vehicle.elements[0];
  const double impulse_Ns = curve_impulse_Ns();
  el.structural_mass_kg = kC6Total_kg - kC6Propellant_kg;
  el.structural_fraction = el.structural_mass_kg / kC6Total_kg;
  el.engine.exhaust_velocity_m_s = impulse_Ns / kC6Propellant_kg;
  el.engine.mass_flow_kg_s = kC6Propellant_kg / 1.86;
  m.vehicle.payload_mass_kg = 0.030;  // a light model rocket
  flight::FlightInputs<double> in = flight::nominal_inputs(m);
  in.structural_mass_kg[0] = el.structural_mass_kg;
  in.payload_mass_kg = m.vehicle.payload_mass_kg;
  const auto r = flight::simulate(m, in, {});
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_EQ(r.phases.size(), 1u);
  EXPECT_NEAR(r.phases[0].duration_s, 1.86, 0.005 * 1.86);
  EXPECT_NEAR(r.liftoff_mass_kg - r.final.mass_kg, kC6Propellant_kg, 1e-9);
  // Impulse of the flown thrust (trapezoids over the 1 ms samples, the end sample included).
  double flown_Ns = 0.0, peak_N = 0.0;
  for (std::size_t i = 1; i < r.samples.size(); ++i) {
    flown_Ns += 0.5 * (r.samples[i].thrust_N + r.samples[i - 1].thrust_N) * (r.samples[i].time_s - r.samples[i - 1].time_s);
    peak_N = std::max(peak_N, r.samples[i].thrust_N);
  }
  EXPECT_NEAR(flown_Ns, impulse_Ns, 0.005 * impulse_Ns);
  EXPECT_NEAR(peak_N, 14.090, 0.005 * 14.090);
  // The thrust at each published point (nearest 1 ms sample, which are on the points' times).
  for (std::size_t k = 1; k + 1 < kC6Time_s.size(); ++k) {
    const auto& s = r.samples.at(static_cast<std::size_t>(std::lround(kC6Time_s[k] / 0.001)));
    EXPECT_NEAR(s.time_s, kC6Time_s[k], 1e-9);
    EXPECT_NEAR(s.thrust_N, kC6Thrust_N[k], 1e-6) << "t = " << kC6Time_s[k];
  }
  // The mass follows the burnt impulse: at the peak, m0 - m = m_p * I(0.192 s) / I.
  double impulse_to_peak_Ns = 0.0;
  for (std::size_t i = 1; i <= 4; ++i)
    impulse_to_peak_Ns += 0.5 * (kC6Thrust_N[i] + kC6Thrust_N[i - 1]) * (kC6Time_s[i] - kC6Time_s[i - 1]);
  EXPECT_NEAR(r.liftoff_mass_kg - r.samples.at(192).mass_kg, kC6Propellant_kg * impulse_to_peak_Ns / impulse_Ns, 1e-12);
  std::printf("C6: burn %.4f s, flown impulse %.5f N s, curve %.5f N s, peak %.3f N\n", r.phases[0].duration_s,
              flown_Ns, impulse_Ns, peak_N);
}

// Case I with a profiled first stage (burning over three phases, the last to burnout): the
// Jacobian and gradient of the NLP against central differences, for both transcriptions.
TEST(ThrustProfile, JacobianMatchesCentralDifferences) {
  std::string text = read(case_path("kslv2-case1.yaml"));
  const std::string from = "      nozzle_exit_area_m2: 3.6\n";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(),
               from + "      thrust_profile: {time_s: [0, 40, 90, 126], relative_thrust: [1.25, 0.95, 1.05, 0.6]}\n");
  for (auto t : {design::Transcription::single_shooting, design::Transcription::multiple_shooting}) {
    io::MissionFile m = io::parse_mission(text, "case1-profiled.yaml");
    ASSERT_TRUE(m.vehicle.elements[0].thrust_profile.has_value());
    m.problem.transcription = t;
    design::LaunchProblem p(m);
    const int checked = test::expect_columns_match_central_differences(p, [](design::VariableKind k) {
      return k == design::VariableKind::structural_mass || k == design::VariableKind::duration;
    });
    EXPECT_GE(checked, 3);
  }
}
