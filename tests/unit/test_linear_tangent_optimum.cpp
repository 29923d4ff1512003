// A known optimum (issue 25): the vacuum flat-Earth ascent of Bryson and Ho (Applied Optimal Control,
// 1975, sec. 2.7). Uniform gravity g, no air, thrust F of a constant mass flow from rest: the minimum time
// to altitude h, vertical speed 0 and horizontal speed U is flown with tan(theta) = tan(theta_0) - c t
// (the costates of u and y are constant, that of v linear in t), whatever the thrust acceleration's history.
// The three unknowns (tan theta_0, c, t_f) follow from the three end conditions, solved here by Newton on
// quadratures of the closed-form steering, independently of liftoff's flight code.
//
// liftoff flies it on a sphere of radius 1e11 m with GM = g R^2, no rotation, no J2, no atmosphere (the
// flight model has no flat Earth: its gravity is central). Over the ~300 km flown the local vertical turns
// by x/R ~ 3e-6 rad and g changes by 2h/R ~ 2e-6: the sphere is flat to a few 1e-6. The optimiser is given
// the linear-tangent law with all three of its values free and maximises the final mass (free cut-off),
// i.e. minimises the burn time, from a guess 25 deg off in pitch_0. Measured 2026-12-22 (both transcriptions):
// t_f 185.867888 s against 185.867878 s (5e-8), tan theta_0 and c within 1e-6; the tolerances below
// (1e-5 in t_f and the final mass, 1e-4 in tan theta_0, 1e-3 in c) sit above the sphere's 1e-6.
// Multiple shooting gives the same figures; it needed the bound on its segment start positions to follow the
// central body's size (design/launch_problem.cpp: 2e7 m, or 3 radii), else this Earth's starts were outside it.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "liftoff/design/optimize.hpp"
#include "liftoff/design/status.hpp"
#include "liftoff/io/mission_file.hpp"

using namespace liftoff;

namespace {

constexpr double kG = 9.80665;                      // [m/s^2]
constexpr double kRadius = 1e11;                    // [m]
constexpr double kVex = 3000.0, kMdot = 100.0;      // [m/s], [kg/s]
constexpr double kM0 = 2000.0 + 20000.0 + 1000.0;   // structure + propellant + payload [kg]
constexpr double kH = 100e3, kU = 3000.0;           // target altitude [m], horizontal speed [m/s]

// End state (u, v, y) of the linear-tangent flight tan(theta) = p - c t over [0, tf] (Simpson, 20000 intervals).
std::array<double, 3> end_state(double p, double c, double tf) {
  const int n = 20000;
  const double h = tf / n;
  double u = 0, v = 0, y = 0;
  for (int i = 0; i <= n; ++i) {
    const double t = i * h;
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    const double a = kVex * kMdot / (kM0 - kMdot * t);
    const double th = std::atan(p - c * t);
    u += w * a * std::cos(th);
    v += w * (a * std::sin(th) - kG);
    y += w * (tf - t) * (a * std::sin(th) - kG);  // y(tf) = int (tf - t) vdot dt
  }
  return {u * h / 3 - kU, v * h / 3, y * h / 3 - kH};
}

struct Optimum {
  double tan_theta0, c, tf;
};

// Newton on (p, c, tf) with a central-difference Jacobian.
Optimum independent_optimum() {
  std::array<double, 3> x{1.5, 0.01, 150.0};
  for (int it = 0; it < 50; ++it) {
    const auto f = end_state(x[0], x[1], x[2]);
    if (std::abs(f[0]) < 1e-9 && std::abs(f[1]) < 1e-9 && std::abs(f[2]) < 1e-7) break;
    double J[3][3];
    for (int j = 0; j < 3; ++j) {
      const double d = 1e-6 * std::max(1.0, std::abs(x[j]));
      auto xp = x, xm = x;
      xp[j] += d;
      xm[j] -= d;
      const auto fp = end_state(xp[0], xp[1], xp[2]), fm = end_state(xm[0], xm[1], xm[2]);
      for (int i = 0; i < 3; ++i) J[i][j] = (fp[i] - fm[i]) / (2 * d);
    }
    // Cramer's rule for the 3x3 step.
    auto det = [](const double m[3][3]) {
      return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
             m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    };
    const double D = det(J);
    for (int j = 0; j < 3; ++j) {
      double Mj[3][3];
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k) Mj[r][k] = k == j ? f[r] : J[r][k];
      x[j] -= det(Mj) / D;
    }
  }
  return {x[0], x[1], x[2]};
}

std::string mission_text(const char* transcription) {
  return std::string(R"(name: flat-Earth linear-tangent ascent (Bryson and Ho 1975, sec. 2.7)
launch_site: {latitude_deg: 0, longitude_deg: 0, altitude_m: 0}
earth: {model: sphere, rotation_rad_s: 0, j2: 0}
atmosphere: {model: none}
vehicle:
  payload_mass_kg: 1000
  stages:
    - name: stage
      exhaust_velocity_m_s: 3000
      mass_flow_kg_s: 100
      nozzle_exit_area_m2: 0.1
      structural_mass_kg: 2000
      propellant_mass_kg: 20000
      reference_area_m2: 1.0
      drag_coefficient: 0.0
flight:
  - phase: ascent
    burn: [stage]
    free_duration_s: 150
    steering: {law: linear_tangent, pitch_deg: 55, tan_pitch_rate_per_s: 0.01, yaw_deg: 90}
optimize:
  objective: max_final_mass
  transcription: )") + transcription + R"(
  target_orbit: {altitude_km: 100, flight_path_angle_deg: 0, inertial_speed_m_s: 3000}
)";
}

void expect_known_optimum(const char* transcription) {
  SCOPED_TRACE(transcription);
  const Optimum ref = independent_optimum();
  const auto check = end_state(ref.tan_theta0, ref.c, ref.tf);
  ASSERT_LT(std::abs(check[0]) + std::abs(check[1]), 1e-6);
  ASSERT_LT(std::abs(check[2]), 1e-4);
  io::MissionFile m = io::parse_mission(mission_text(transcription), "linear-tangent.yaml");
  // The loader keeps an Earth plausible; the flat one is set here.
  m.earth.equatorial_radius_m = kRadius;
  m.earth.gm_m3_s2 = kG * kRadius * kRadius;
  design::LaunchProblem p(m);
  design::SolverOptions so;
  so.verbose = false;
  const auto o = design::optimize(p, design::Solver::ipopt, so);
  ASSERT_TRUE(design::accepted(o.status)) << o.status << ": " << o.status_reason;
  const double tf = o.inputs.duration_s.at(0);
  const auto& law = o.inputs.steering.at(0);
  std::printf("[ measured ] %s: t_f %.6f s (independent %.6f s), tan theta_0 %.6f (%.6f), c %.6e (%.6e) 1/s\n",
              transcription, tf, ref.tf, std::tan(law[0]), ref.tan_theta0, law[1], ref.c);
  EXPECT_NEAR(tf, ref.tf, 1e-5 * ref.tf);
  EXPECT_NEAR(o.flight.final.mass_kg, kM0 - kMdot * ref.tf, 1e-5 * kMdot * ref.tf);
  EXPECT_NEAR(std::tan(law[0]), ref.tan_theta0, 1e-4 * ref.tan_theta0);
  EXPECT_NEAR(law[1], ref.c, 1e-3 * std::abs(ref.c));
}

}  // namespace

TEST(KnownOptimum, LinearTangentAscentSingleShooting) { expect_known_optimum("single_shooting"); }
TEST(KnownOptimum, LinearTangentAscentMultipleShooting) { expect_known_optimum("multiple_shooting"); }
