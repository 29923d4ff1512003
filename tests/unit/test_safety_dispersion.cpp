// Monte Carlo dispersion: sample mean and covariance against a linearised propagation of the
// same deviations (finite-difference sensitivities), and bit-identical output for a seed with
// 1 and 2 threads.
#include <gtest/gtest.h>

#include <cmath>

#include "liftoff/earth/constants.hpp"
#include "liftoff/io/dispersion_report.hpp"
#include "liftoff/io/mission_file.hpp"
#include "liftoff/safety/dispersion.hpp"

namespace {

using namespace liftoff;

std::string source_dir() {
  const char* s = std::getenv("LIFTOFF_SOURCE_DIR");
  return s ? s : LIFTOFF_SOURCE_DIR;
}

// Case III's initial guess, dispersed in four parameters only (linear enough at these sigmas),
// with the analytic impact model (fast).
io::MissionFile test_mission() {
  io::MissionFile m = io::load_mission(source_dir() + "/cases/kslv2-case3.yaml");
  auto& d = m.problem.safety.dispersions;
  d = safety::DispersionSpec{};
  d.impact_model = "analytic";
  d.mass_flow.sigma = 0.0;
  d.structural_mass.sigma = 0.0;
  d.propellant_mass.sigma = 0.0;
  d.separation_delta_v_m_s = {safety::Spread::Kind::normal, 0.0, 0.0};
  d.separation_direction_rad.sigma = 0.0;
  d.exhaust_velocity.sigma = 0.004;
  d.pitch_bias_rad.sigma = 0.05 * constants::deg;
  d.yaw_bias_rad.sigma = 0.05 * constants::deg;
  d.density.sigma = 0.05;
  return m;
}

// East/north offsets [km] of an impact from a reference point (tangent plane).
std::pair<double, double> en_km(const safety::ImpactSample& s, double lat0_deg, double lon0_deg) {
  const double k = constants::deg;
  const double R = 6378.137;
  return {R * std::cos(lat0_deg * k) * (s.longitude_deg - lon0_deg) * k, R * (s.latitude_deg - lat0_deg) * k};
}

TEST(SafetyDispersion, MeanAndCovarianceMatchTheLinearisedPropagation) {
  const io::MissionFile m = test_mission();
  const auto nominal = flight::nominal_inputs(m);
  const auto nom = safety::fly_dispersed(m, m.problem.safety.dispersions, nominal, nullptr);
  ASSERT_FALSE(nom.empty());
  ASSERT_TRUE(nom[0].impacts);
  const std::size_t ne = m.vehicle.elements.size(), nev = nom.size();
  // Sensitivities by central differences of +-1 sigma in each active parameter (stage-1 object).
  const auto& d = m.problem.safety.dispersions;
  auto zero_draw = [&] {
    safety::Draw z;
    z.mass_flow.assign(ne, 0.0); z.exhaust_velocity.assign(ne, 0.0);
    z.structural_mass.assign(ne, 0.0); z.propellant_mass.assign(ne, 0.0);
    z.separation_delta_v_m_s.assign(nev, 0.0); z.separation_cone_rad.assign(nev, 0.0); z.separation_clock_rad.assign(nev, 0.0);
    return z;
  };
  std::vector<std::function<void(safety::Draw&, double)>> params;
  for (std::size_t e = 0; e < ne; ++e) params.push_back([&, e](safety::Draw& x, double s) { x.exhaust_velocity[e] = s * d.exhaust_velocity.sigma; });
  params.push_back([&](safety::Draw& x, double s) { x.pitch_bias_rad = s * d.pitch_bias_rad.sigma; });
  params.push_back([&](safety::Draw& x, double s) { x.yaw_bias_rad = s * d.yaw_bias_rad.sigma; });
  params.push_back([&](safety::Draw& x, double s) { x.density = s * d.density.sigma; });
  const double lat0 = nom[0].latitude_deg, lon0 = nom[0].longitude_deg;
  double cee = 0, cen = 0, cnn = 0, bias_e = 0, bias_n = 0;  // covariance J J^T; mean shift 0.5 sum f''
  for (const auto& set : params) {
    safety::Draw p = zero_draw(), q = zero_draw();
    set(p, 1.0);
    set(q, -1.0);
    const auto a = en_km(safety::fly_dispersed(m, m.problem.safety.dispersions, nominal, &p)[0], lat0, lon0);
    const auto b = en_km(safety::fly_dispersed(m, m.problem.safety.dispersions, nominal, &q)[0], lat0, lon0);
    const double je = 0.5 * (a.first - b.first), jn = 0.5 * (a.second - b.second);
    cee += je * je; cen += je * jn; cnn += jn * jn;
    bias_e += 0.5 * (a.first + b.first);  // 0.5 f'' per unit-variance parameter (nominal at 0)
    bias_n += 0.5 * (a.second + b.second);
  }
  // Monte Carlo.
  safety::DispersionOptions o;
  o.samples = 1500;
  o.seed = 7;
  o.threads = 2;
  const auto r = safety::run_dispersion(m, m.problem.safety, nominal, o);
  const auto& s1 = r.objects[0];
  ASSERT_EQ(s1.impacts, o.samples);
  double me = 0, mn = 0, see = 0, sen = 0, snn = 0;
  for (const auto& s : s1.samples) { const auto p = en_km(s, lat0, lon0); me += p.first; mn += p.second; }
  me /= o.samples; mn /= o.samples;
  for (const auto& s : s1.samples) {
    const auto p = en_km(s, lat0, lon0);
    see += (p.first - me) * (p.first - me); sen += (p.first - me) * (p.second - mn); snn += (p.second - mn) * (p.second - mn);
  }
  see /= o.samples - 1; sen /= o.samples - 1; snn /= o.samples - 1;
  // Statistical tolerance: the standard error of a variance estimate is sqrt(2/N) = 3.7 %
  // (N = 1500); 15 % leaves room for the linearisation. The mean: the second-order
  // propagation (nominal + 0.5 sum of the second differences) within 4 standard errors.
  const double tot = std::sqrt(cee + cnn);
  EXPECT_NEAR(see + snn, cee + cnn, 0.15 * (cee + cnn));
  EXPECT_NEAR(see, cee, 0.15 * (cee + cnn));
  EXPECT_NEAR(snn, cnn, 0.15 * (cee + cnn));
  EXPECT_NEAR(sen, cen, 0.15 * (cee + cnn));
  EXPECT_NEAR(me, bias_e, 4.0 * tot / std::sqrt(double(o.samples)));
  EXPECT_NEAR(mn, bias_n, 4.0 * tot / std::sqrt(double(o.samples)));
  // The statistics module agrees with this independent computation (its projection differs
  // at second order only over tens of km).
  EXPECT_NEAR(s1.cov_east_east_km2 + s1.cov_north_north_km2, see + snn, 0.01 * (see + snn));
  // The 99 % ellipse: semi-axes k sqrt(lambda) with k = sqrt(-2 ln 0.01).
  const double k = std::sqrt(-2.0 * std::log(0.01));
  EXPECT_NEAR(s1.ellipse.semi_major_km * s1.ellipse.semi_major_km + s1.ellipse.semi_minor_km * s1.ellipse.semi_minor_km,
              k * k * (s1.cov_east_east_km2 + s1.cov_north_north_km2), 1e-6 * k * k * (see + snn));
  // About 99 % of the samples fall inside it (binomial: sigma 0.26 % at N = 1500).
  int inside = 0;
  const double det = s1.cov_east_east_km2 * s1.cov_north_north_km2 - s1.cov_east_north_km2 * s1.cov_east_north_km2;
  for (const auto& s : s1.samples) {
    const auto p = en_km(s, s1.mean_latitude_deg, s1.mean_longitude_deg);
    const double m2 = (s1.cov_north_north_km2 * p.first * p.first - 2 * s1.cov_east_north_km2 * p.first * p.second +
                       s1.cov_east_east_km2 * p.second * p.second) / det;
    inside += m2 <= k * k;
  }
  EXPECT_NEAR(double(inside) / o.samples, 0.99, 0.01);
}

TEST(SafetyDispersion, SameSeedSameOutputWhateverTheThreadCount) {
  io::MissionFile m = io::load_mission(source_dir() + "/cases/kslv2-case3.yaml");  // default dispersions, auto model
  const auto nominal = flight::nominal_inputs(m);
  safety::DispersionOptions o;
  o.samples = 24;
  o.seed = 42;
  o.threads = 1;
  const auto a = safety::run_dispersion(m, m.problem.safety, nominal, o);
  o.threads = 2;
  const auto b = safety::run_dispersion(m, m.problem.safety, nominal, o);
  EXPECT_EQ(io::dispersion_json(a, m, o).dump(), io::dispersion_json(b, m, o).dump());
  EXPECT_EQ(io::impacts_csv(a, m, nullptr), io::impacts_csv(b, m, nullptr));
  o.seed = 43;
  const auto c = safety::run_dispersion(m, m.problem.safety, nominal, o);
  EXPECT_NE(io::impacts_csv(a, m, nullptr), io::impacts_csv(c, m, nullptr));  // the seed matters
}

}  // namespace
