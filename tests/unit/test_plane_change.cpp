// Issue 31: orbits the pad cannot reach directly. The references are independent of the code:
// the closed-form geocentric latitude, the textbook impulsive plane change 2 v sin(di / 2) at the
// transfer orbit's apogee (Vallado; Curtis), the rocket equation, and a hand-built flight whose
// thrust leaves the orbit plane at a known angle.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "liftoff/design/continuation.hpp"
#include "liftoff/design/plane_change_reach.hpp"
#include "liftoff/design/status.hpp"
#include "liftoff/flight/flight_inputs.hpp"
#include "liftoff/flight/simulate.hpp"
#include "liftoff/io/mission_file.hpp"
#include "liftoff/io/outcome_json.hpp"
#include "liftoff/outputs/plane_change.hpp"

using namespace liftoff;

namespace {
constexpr double kDeg = constants::deg;

std::string source(const std::string& rel) { return std::string(LIFTOFF_SOURCE_DIR) + "/" + rel; }

std::string text_of(const std::string& rel) {
  std::ifstream f(source(rel));
  std::stringstream t;
  t << f.rdbuf();
  return t.str();
}

design::SolverOptions quiet() {
  design::SolverOptions so;
  so.verbose = false;
  return so;
}

struct Solved {
  std::string status;
  nlohmann::json result;
};

Solved solve(const io::MissionFile& m) {
  const auto c = design::solve_with_continuation(m, design::Solver::ipopt, quiet());
  return {c.outcome.status, io::outcome_json(*c.problem, c.outcome)};
}

// Speed at the apogee of the 185 x 35,786 km transfer orbit (vis-viva, WGS-84 radius and GM).
double gto_apogee_speed() {
  const double rp = constants::wgs84_a_m + 185e3, ra = constants::wgs84_a_m + 35786e3;
  return std::sqrt(constants::wgs84_gm_m3_s2 * (2.0 / ra - 2.0 / (rp + ra)));
}
}  // namespace

// tan(phi_gc) = (1 - f)^2 tan(phi) on the ellipsoid's surface.
TEST(PlaneChange, GeocentricLatitudeIsTheClosedForm) {
  const earth::EarthModel e;
  for (double lat_deg : {28.583, 34.43, -45.0, 5.2}) {
    const double ref = std::atan((1.0 - e.flattening) * (1.0 - e.flattening) * std::tan(lat_deg * kDeg));
    EXPECT_NEAR(outputs::geocentric_latitude(lat_deg * kDeg, e), ref, 1e-12) << lat_deg;
  }
  EXPECT_NEAR(outputs::geocentric_latitude(28.583 * kDeg, e) / kDeg, 28.42, 0.005);
}

TEST(PlaneChange, NeededOnlyOutsideTheDirectlyReachablePlanes) {
  const double phi = 28.42 * kDeg;
  EXPECT_NEAR(outputs::plane_change_needed(27.0 * kDeg, phi) / kDeg, 1.42, 1e-12);
  EXPECT_EQ(outputs::plane_change_needed(28.5 * kDeg, phi), 0.0);
  EXPECT_EQ(outputs::plane_change_needed(97.4 * kDeg, 34.25 * kDeg), 0.0);
  EXPECT_NEAR(outputs::plane_change_needed(170.0 * kDeg, 34.22 * kDeg) / kDeg, 170.0 - (180.0 - 34.22), 1e-12);
  EXPECT_NEAR(outputs::plane_change_needed(0.0, -5.2 * kDeg) / kDeg, 5.2, 1e-12);  // southern pads too
}

// One phase flown with a constant acceleration a at beta out of the orbit plane for t seconds:
// out-of-plane delta-v a t sin(beta), cost a t (1 - cos(beta)), share 1.
TEST(PlaneChange, ReportIntegratesTheThrustOutOfThePlane) {
  Mission m;
  m.launch_site.latitude_rad = 28.583 * kDeg;
  const double r = 6.7e6, v = 7700.0, inc = 28.5 * kDeg, beta = 30.0 * kDeg, a = 10.0, t = 10.0;
  flight::FlightResult<double> fr;
  flight::PhaseRecord<double> ph;
  ph.name = "burn";
  ph.start.r_eci = ph.end.r_eci = Eigen::Vector3d(r, 0.0, 0.0);
  ph.start.v_eci = Eigen::Vector3d(0.0, v * std::cos(inc), v * std::sin(inc));
  const double inc_end = inc - 1.5 * kDeg;  // the end state turned about r by 1.5 deg
  ph.end.v_eci = Eigen::Vector3d(0.0, v * std::cos(inc_end), v * std::sin(inc_end));
  fr.phases.push_back(ph);
  for (int k = 0; k <= 10; ++k) {
    flight::StepSample<double> s;
    s.phase = 0;
    s.time_s = t * k / 10.0;
    s.r_eci = ph.start.r_eci;  // local frame at x: up = x, east = y, north = z
    s.v_eci = ph.start.v_eci;
    s.mass_kg = 1000.0;
    s.thrust_N = a * s.mass_kg;
    s.pitch_rad = 0.0;
    s.yaw_rad = (90.0 * kDeg - inc) + beta;  // the velocity's heading from north, turned by beta
    fr.samples.push_back(s);
  }
  fr.final = ph.end;
  const auto rep = outputs::plane_change_report(fr, m);
  ASSERT_EQ(rep.phases.size(), 1u);
  EXPECT_NEAR(rep.phases[0].plane_change_rad / kDeg, 1.5, 1e-9);
  EXPECT_NEAR(rep.phases[0].inclination_end_rad / kDeg, 27.0, 1e-9);
  EXPECT_NEAR(rep.phases[0].out_of_plane_delta_v_m_s, a * t * std::sin(beta), 1e-9);
  EXPECT_NEAR(rep.phases[0].cost_m_s, a * t * (1.0 - std::cos(beta)), 1e-9);
  EXPECT_NEAR(rep.phases[0].cost_share, 1.0, 1e-12);
  // The final state is horizontal and slower than circular (7,713 m/s at r): it is the apogee, at
  // speed v; the textbook plane change there from the Cape's 28.42 deg to 27.0 deg.
  const double need = outputs::geocentric_latitude(m.launch_site.latitude_rad, m.earth) - inc_end;
  EXPECT_NEAR(rep.textbook_apogee_delta_v_m_s, 2.0 * v * std::sin(0.5 * need), 1e-6);
}

// The loader: a plane change the stages can pay for is accepted (the file refused before issue 31),
// one they cannot is refused with the reason and the key.
TEST(PlaneChange, LoaderRefusesOnlyWhatTheStagesCannotPay) {
  std::string case1 = text_of("cases/kslv2-case1.yaml");
  const std::string key = "inclination_deg: 80";
  ASSERT_NE(case1.find(key), std::string::npos);
  case1.replace(case1.find(key), key.size(), "inclination_deg: 20");
  const io::MissionFile m = io::parse_mission(case1, "case1-20deg.yaml");
  const auto b = design::plane_change_budget(m);
  ASSERT_TRUE(b.has_value());
  EXPECT_NEAR(b->plane_change_rad / kDeg, 34.22 - 20.0, 0.01);
  // A circular target: every textbook manoeuvre is 2 v sin(di / 2) or the escape detour, 2 (sqrt 2 - 1) v.
  const double v = std::sqrt(m.earth.gm_m3_s2 / (m.earth.equatorial_radius_m + 300e3));
  EXPECT_NEAR(b->plane_change_m_s, std::min(2.0 * v * std::sin(0.5 * b->plane_change_rad), 2.0 * (std::sqrt(2.0) - 1.0) * v), 1e-6);
  try {
    io::load_mission(source("tests/bad-input/inclination-unreachable.yaml"));
    FAIL() << "a retrograde target out of the stages' reach was accepted";
  } catch (const io::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("optimize.target_orbit.inclination_deg"), std::string::npos) << what;
    EXPECT_NE(what.find("cannot be reached"), std::string::npos) << what;
    EXPECT_NE(what.find("textbook impulsive plane change"), std::string::npos) << what;
  }
}

// The example: 185 x 35,786 km from the Cape at 27.0 and 28.5 deg (parking orbit, coast, transfer
// burn), both optimal from the program's guess; 27.0 deg carries less, and the price of its 1.5 deg
// is no more than the textbook plane change at the transfer orbit's apogee, 2 v_a sin(0.75 deg) =
// 41.8 m/s: neither as the Centaur's delta-v the payload difference is worth (rocket equation) nor
// as the steering cost flown. The plane turns in both Centaur burns, most in the transfer burn.
TEST(PlaneChange, GtoAt27DegreesCostsLessThanTheTextbookApogeeChange) {
  const Solved at285 = solve(io::load_mission(source("cases/gto-dogleg-28p5.yaml")));
  const Solved at27 = solve(io::load_mission(source("cases/gto-dogleg.yaml")));
  ASSERT_EQ(at285.status, "optimal");
  ASSERT_EQ(at27.status, "optimal");
  EXPECT_NEAR(at27.result["final_orbit"]["inclination_deg"].get<double>(), 27.0, 1e-3);
  EXPECT_NEAR(at27.result["final_orbit"]["argument_of_perigee_deg"].get<double>(), 180.0, 1e-3);
  const double p285 = at285.result["payload_mass_kg"].get<double>(), p27 = at27.result["payload_mass_kg"].get<double>();
  EXPECT_LT(p27, p285);
  const double textbook = 2.0 * gto_apogee_speed() * std::sin(0.75 * kDeg);
  EXPECT_NEAR(textbook, 41.8, 0.1);
  // The Centaur (v_ex = 450.5 s g0, 2,316 kg dry, 20,830 kg burnt in its two burns) with either payload.
  const double v_ex = 450.5 * constants::g0_m_s2, dry = 2316.0, prop = 20830.0;
  auto centaur_dv = [&](double p) { return v_ex * std::log((p + dry + prop) / (p + dry)); };
  const double equivalent = centaur_dv(p27) - centaur_dv(p285);
  EXPECT_GT(equivalent, 0.0);
  EXPECT_LE(equivalent, textbook);
  const auto& pc = at27.result["plane_change"];
  EXPECT_NEAR(pc["needed_deg"].get<double>(), 28.42 - 27.0, 0.01);
  EXPECT_LE(pc["cost_m_s"].get<double>(), textbook);
  double parking = 0.0, transfer = 0.0;
  for (const auto& ph : pc["phases"]) {
    if (ph["name"] == "centaur burn to parking orbit") parking = ph["cost_share"].get<double>();
    if (ph["name"] == "centaur transfer burn") transfer = ph["cost_share"].get<double>();
  }
  EXPECT_GT(parking, 0.05);
  EXPECT_GT(transfer, 0.5);
}

// The first guess of a restart coast (design/coasts.hpp) flies a parking orbit: the guessed flight
// completes, and the coast starts on an orbit whose perigee (osculating elements of the state)
// lies near the target's 185 km (one law over the whole flight, the rule before, came down during the coast).
TEST(PlaneChange, CoastGuessFliesAParkingOrbit) {
  const io::MissionFile m = io::load_mission(source("cases/gto-dogleg.yaml"));
  flight::SimulationOptions opts;
  const auto f = flight::simulate(m, flight::nominal_inputs(m), opts);
  ASSERT_TRUE(f.ok()) << f.message;
  int coast = -1;
  for (std::size_t p = 0; p < m.phases.size(); ++p)
    if (m.phases[p].name == "coast") coast = int(p);
  ASSERT_GE(coast, 0);
  const auto& s = f.phases[coast].start;
  const auto el = outputs::orbital_elements(s.r_eci, s.v_eci, m.earth.gm_m3_s2);
  EXPECT_NEAR(el.perigee_radius_m - m.earth.equatorial_radius_m, 185e3, 10e3);
  EXPECT_LT(el.eccentricity, 0.01);
}

// The same orbits inserted directly by one Centaur burn (a dog-leg during the ascent alone): both
// optimal, 27.0 deg below 28.5 deg, the payload difference below the textbook figure too.
TEST(PlaneChange, GtoDirectAscentDogLeg) {
  auto direct = [](std::string text) {
    const std::string from = "  - phase: centaur burn to parking orbit", to = "optimize:";
    text.replace(text.find(from), text.find(to) - text.find(from),
                 "  - phase: centaur burn\n    burn: [centaur]\n    until: burnout\n    steering: {nodes: 3}\n\n");
    const std::string w = "argument_of_perigee_deg: 180, ";
    text.erase(text.find(w), w.size());
    return text;
  };
  const Solved at285 = solve(io::parse_mission(direct(text_of("cases/gto-dogleg-28p5.yaml")), "gto-direct-28p5.yaml"));
  const Solved at27 = solve(io::parse_mission(direct(text_of("cases/gto-dogleg.yaml")), "gto-direct-27.yaml"));
  ASSERT_EQ(at285.status, "optimal");
  ASSERT_EQ(at27.status, "optimal");
  const double p285 = at285.result["payload_mass_kg"].get<double>(), p27 = at27.result["payload_mass_kg"].get<double>();
  EXPECT_LT(p27, p285);
  const double v_ex = 450.5 * constants::g0_m_s2, dry = 2316.0, prop = 20830.0;
  const double equivalent = v_ex * (std::log((p27 + dry + prop) / (p27 + dry)) - std::log((p285 + dry + prop) / (p285 + dry)));
  EXPECT_LE(equivalent, 2.0 * gto_apogee_speed() * std::sin(0.75 * kDeg));
}

// Naro to SSO, south, stage 2 kept east of the direct track: the dog-leg solves, meets the impact
// limit, and costs lift-off mass against the same case without the limit.
TEST(PlaneChange, NaroSsoDogLegSolves) {
  const std::string text = text_of("cases/naro-sso-dogleg.yaml");
  const Solved dogleg = solve(io::parse_mission(text, "naro-sso-dogleg.yaml"));
  ASSERT_TRUE(dogleg.status == "optimal" || dogleg.status == "acceptable") << dogleg.status;
  EXPECT_NEAR(dogleg.result["final_orbit"]["inclination_deg"].get<double>(), 97.4, 1e-3);
  bool found = false;
  for (const auto& ip : dogleg.result["impact_points"])
    if (ip["object"] == "stage2") {
      found = true;
      EXPECT_GE(ip["longitude_deg"].get<double>(), 124.5 - 1e-3);
    }
  EXPECT_TRUE(found);
  const std::string limit = "    - {object: stage2, longitude_deg: {min: 124.5}}\n";
  std::string direct_text = text;
  ASSERT_NE(direct_text.find(limit), std::string::npos);
  direct_text.erase(direct_text.find(limit), limit.size());
  const Solved direct = solve(io::parse_mission(direct_text, "naro-sso-direct.yaml"));
  ASSERT_TRUE(design::accepted(direct.status)) << direct.status;
  EXPECT_GT(dogleg.result["liftoff_mass_kg"].get<double>(), direct.result["liftoff_mass_kg"].get<double>());
}
