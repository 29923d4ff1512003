// Atmosphere models against published values of the U.S. Standard Atmosphere 1976 (NOAA-S/T
// 76-1562): layer bases (Table 4 / reference README section 7), Table I rows by geometric and by
// geopotential altitude, Table II and VIII above 86 km; plus the exponential model's closed form,
// the limits, the factory, and AD derivatives against central finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "liftoff/atmosphere/atmosphere.hpp"

namespace {

using liftoff::AD;
using liftoff::atmosphere::Atmosphere;
using liftoff::atmosphere::AtmosphereSettings;
using liftoff::atmosphere::AtmosphereState;
using liftoff::atmosphere::evaluate;
using liftoff::atmosphere::Exponential;
using liftoff::atmosphere::make_atmosphere;
using liftoff::atmosphere::Us1976;
using liftoff::atmosphere::Vacuum;

// Constants restated from the standard (not taken from the code under test).
constexpr double kR0 = 6356766.0;      // m
constexpr double kRstar = 8314.32;     // J/(kmol K)
constexpr double kM0 = 28.9644;        // kg/kmol
constexpr double kBoltzmann = 1.380622e-23;
constexpr double kAvogadro = 6.022169e26;  // 1/kmol

double geometric_from_geopotential(double H_m) { return kR0 * H_m / (kR0 - H_m); }

AtmosphereState<double> us76(double z_m) { return Us1976{}.at(z_m); }

void expect_rel(double actual, double expected, double rel, const std::string& what) {
  EXPECT_NEAR(actual / expected, 1.0, rel) << what << ": got " << actual << ", expected "
                                           << expected;
}

struct Row {
  double altitude;  // km (geometric or geopotential, as the test says)
  double T_K;
  double p_Pa;
  double rho;
};

void check_row(const AtmosphereState<double>& s, const Row& r, double rel_T, double rel_p_rho,
               const std::string& label) {
  expect_rel(s.temperature_K, r.T_K, rel_T, label + " T");
  expect_rel(s.pressure_Pa, r.p_Pa, rel_p_rho, label + " p");
  expect_rel(s.density_kg_m3, r.rho, rel_p_rho, label + " rho");
}

// ---------------------------------------------------------------------------------------------
// 0-86 km
// ---------------------------------------------------------------------------------------------

TEST(Us1976, LayerBasesMatchPublishedValues) {
  // Geopotential km', reference README section 7 (the standard's Table 4 and Table I). At 71 km'
  // the README's 6.4261e-5 kg/m^3 differs by 7.8e-4 from its own p / (R T) = 6.4211e-5 (a slip in
  // one digit, it seems); the 1e-3 tolerance on p and rho accepts either.
  const std::vector<Row> bases = {
      {0.0, 288.15, 101325.0, 1.225},       {11.0, 216.65, 22632.0, 0.36392},
      {20.0, 216.65, 5474.8, 0.088035},     {32.0, 228.65, 868.01, 0.013225},
      {47.0, 270.65, 110.90, 0.0014275},    {51.0, 270.65, 66.938, 0.00086160},
      {71.0, 214.65, 3.9564, 6.4261e-5},    {84.852, 186.87, 0.37338, 6.958e-6},
  };
  for (const Row& r : bases) {
    const double z = geometric_from_geopotential(r.altitude * 1000.0);
    check_row(us76(z), r, 1e-4, 1e-3, "H = " + std::to_string(r.altitude) + " km'");
  }
}

TEST(Us1976, GeometricTableIValuesBelow86km) {
  // Table I, geometric altitude. (At 10 km the pair 2.6436e4 Pa, 0.41271 kg/m^3 sometimes quoted
  // is the standard's row for 10 km' geopotential, tested below; the geometric row is this one.)
  const std::vector<Row> rows = {
      {5.0, 255.676, 5.4020e4, 0.73612},    {10.0, 223.252, 2.6500e4, 0.41351},
      {20.0, 216.650, 5.5293e3, 8.8910e-2}, {30.0, 226.509, 1.1970e3, 1.8410e-2},
      {40.0, 250.350, 2.8714e2, 3.9957e-3}, {50.0, 270.650, 79.779, 1.0269e-3},
      {60.0, 247.021, 21.958, 3.0968e-4},   {70.0, 219.585, 5.2209, 8.2829e-5},
      {80.0, 198.639, 1.0524, 1.8458e-5},
  };
  for (const Row& r : rows) {
    check_row(us76(r.altitude * 1000.0), r, 1e-4, 1e-3, "Z = " + std::to_string(r.altitude) + " km");
  }
}

TEST(Us1976, GeopotentialTableIValuesBelow86km) {
  // Table I, geopotential altitude: one row or more in each layer.
  const std::vector<Row> rows = {
      {0.2, 286.850, 98945.0, 1.2017},      {5.25, 254.025, 52239.0, 0.71641},
      {9.8, 224.450, 27255.0, 0.42304},     {10.0, 223.150, 26436.0, 0.41271},
      {17.9, 216.650, 7624.1, 0.12259},
      {27.1, 223.750, 1819.4, 0.028328},    {37.2, 243.210, 408.7, 0.0058542},
      {49.4, 270.650, 81.919, 0.0010544},   {61.5, 241.250, 16.456, 0.00023764},
      {79.5, 197.650, 0.96649, 1.7035e-5},
  };
  for (const Row& r : rows) {
    const double z = geometric_from_geopotential(r.altitude * 1000.0);
    check_row(us76(z), r, 1e-4, 1e-3, "H = " + std::to_string(r.altitude) + " km'");
  }
}

TEST(Us1976, SpeedOfSoundAtSeaLevel) { EXPECT_NEAR(us76(0.0).speed_of_sound_m_s, 340.294, 1e-3); }

TEST(Us1976, KineticTemperatureUsesTable8Between80And86km) {
  // T = TM M/M0; TM from the layer formula, M/M0 linear between Table 8's
  // 0.999641 (85.5 km) and 0.999579 (86 km).
  const double z = 85750.0;
  const double H = kR0 * z / (kR0 + z);
  const double TM = 214.65 - 0.002 * (H - 71000.0);
  const auto s = us76(z);
  EXPECT_NEAR(s.temperature_K, TM * 0.5 * (0.999641 + 0.999579), 1e-9);
  // Density and speed of sound follow TM, not T.
  EXPECT_NEAR(s.density_kg_m3 / (s.pressure_Pa * kM0 / (kRstar * TM)), 1.0, 1e-12);
  EXPECT_NEAR(s.speed_of_sound_m_s, std::sqrt(1.4 * kRstar * TM / kM0), 1e-9);
}

TEST(Us1976, BelowSeaLevelExtrapolatesThenClamps) {
  // -5 km .. 0: the first layer's formulas; below -5 km: held at -5 km.
  for (double z : {-1000.0, -3000.0, -5000.0}) {
    const double H = kR0 * z / (kR0 + z);
    const double T = 288.15 - 0.0065 * H;
    const double p = 101325.0 * std::pow(288.15 / T, 9.80665 * kM0 / (kRstar * -0.0065));
    const auto s = us76(z);
    EXPECT_NEAR(s.temperature_K, T, 1e-9);
    expect_rel(s.pressure_Pa, p, 1e-12, "p");
    expect_rel(s.density_kg_m3, p * kM0 / (kRstar * T), 1e-12, "rho");
  }
  const auto deep = us76(-20000.0);
  const auto floor = us76(-5000.0);
  EXPECT_EQ(deep.pressure_Pa, floor.pressure_Pa);
  EXPECT_EQ(deep.density_kg_m3, floor.density_kg_m3);
  EXPECT_EQ(deep.temperature_K, floor.temperature_K);
}

// ---------------------------------------------------------------------------------------------
// 86-1000 km
// ---------------------------------------------------------------------------------------------

TEST(Us1976, TableIValuesAbove86km) {
  // Table I, geometric altitude (p printed in mb, here in Pa).
  const std::vector<Row> rows = {
      {86.0, 186.87, 0.37338, 6.958e-6},      {90.0, 186.87, 0.18359, 3.416e-6},
      {100.0, 195.08, 3.2011e-2, 5.604e-7},   {110.0, 240.00, 7.1042e-3, 9.708e-8},
      {120.0, 360.00, 2.5382e-3, 2.222e-8},   {130.0, 469.27, 1.2505e-3, 8.152e-9},
      {140.0, 559.63, 7.2028e-4, 3.831e-9},   {150.0, 634.39, 4.5422e-4, 2.076e-9},
      {160.0, 696.29, 3.0395e-4, 1.233e-9},   {200.0, 854.56, 8.4736e-5, 2.541e-10},
      {300.0, 976.01, 8.7704e-6, 1.916e-11},  {400.0, 995.83, 1.4518e-6, 2.803e-12},
      {500.0, 999.24, 3.0236e-7, 5.215e-13},  {600.0, 999.85, 8.2130e-8, 1.137e-13},
      {750.0, 999.99, 2.2599e-8, 1.788e-14},  {1000.0, 1000.00, 7.5138e-9, 3.561e-15},
  };
  for (const Row& r : rows) {
    check_row(us76(r.altitude * 1000.0), r, 1e-4, 1e-3, "Z = " + std::to_string(r.altitude) + " km");
  }
}

TEST(Us1976, TableIValuesBetweenInterpolationNodes) {
  // Table I rows that are not nodes of the interpolation (nodes every 2 km from 86 to 102 km).
  const std::vector<Row> rows = {
      {87.0, 186.87, 3.1259e-1, 5.824e-6},  {91.0, 186.87, 1.5381e-1, 2.860e-6},
      {93.0, 187.25, 1.0801e-1, 2.000e-6},  {95.0, 188.42, 7.5966e-2, 1.393e-6},
      {97.0, 190.40, 5.3571e-2, 9.685e-7},  {99.0, 193.28, 3.7948e-2, 6.725e-7},
      {101.0, 197.16, 2.7192e-2, 4.695e-7},
  };
  for (const Row& r : rows) {
    check_row(us76(r.altitude * 1000.0), r, 1e-4, 1e-3, "Z = " + std::to_string(r.altitude) + " km");
  }
}

TEST(Us1976, TableIIValuesBetweenInterpolationNodes) {
  // Table II (number density N, mean molar mass M) at altitudes that are not nodes:
  // p = N k T, rho = N M / N_A. The printed M has 3-4 figures.
  struct NRow {
    double z_km, T_K, N, M, rel;
  };
  // T from Table I (230 km: 915.78 K; 850 km: 1000.00 K).
  // Tolerances: print rounding plus the interpolation error (largest in density above 500 km).
  for (const NRow& r : {NRow{230.0, 915.78, 3.106e15, 19.95, 1e-3},
                        NRow{850.0, 1000.0, 9.717e11, 4.85, 3e-3}}) {
    const auto s = us76(r.z_km * 1000.0);
    const std::string label = "Z = " + std::to_string(r.z_km) + " km";
    expect_rel(s.temperature_K, r.T_K, 1e-4, label + " T");
    expect_rel(s.pressure_Pa, r.N * kBoltzmann * r.T_K, r.rel, label + " p");
    expect_rel(s.density_kg_m3, r.N * r.M / kAvogadro, r.rel, label + " rho");
  }
}

TEST(Us1976, TableVIIIComposition) {
  // Table VIII number densities (N2, O, O2, Ar, He) at 130 and 140 km: p = N k T, rho = sum n M / N_A.
  struct VRow {
    double z_km, T_K;
    double n[5];
  };
  const double M[5] = {28.0134, 15.9994, 31.9988, 39.948, 4.0026};
  for (const VRow& r : {VRow{130.0, 469.27, {1.326e17, 4.625e16, 1.375e16, 3.458e14, 2.972e13}},
                        VRow{140.0, 559.63, {6.009e16, 2.729e16, 5.702e15, 1.205e14, 2.449e13}}}) {
    double N = 0.0, mass = 0.0;
    for (int i = 0; i < 5; ++i) {
      N += r.n[i];
      mass += r.n[i] * M[i];
    }
    const auto s = us76(r.z_km * 1000.0);
    expect_rel(s.pressure_Pa, N * kBoltzmann * r.T_K, 1e-3, "p");
    expect_rel(s.density_kg_m3, mass / kAvogadro, 1e-3, "rho");
  }
}

TEST(Us1976, TemperatureFormulasAbove86km) {
  // The segments of the kinetic-temperature formulas and their joins.
  EXPECT_NEAR(us76(88000.0).temperature_K, 186.8673, 1e-9);
  EXPECT_NEAR(us76(91000.0).temperature_K, 186.8673, 1e-9);
  const double b = (100.0 - 91.0) / -19.9429;
  EXPECT_NEAR(us76(100000.0).temperature_K, 263.1905 - 76.3232 * std::sqrt(1.0 - b * b), 1e-9);
  EXPECT_NEAR(us76(110000.0 - 1e-6).temperature_K, 240.0, 1e-3);
  EXPECT_NEAR(us76(115000.0).temperature_K, 300.0, 1e-9);
  const double xi = (400.0 - 120.0) * (6356.766 + 120.0) / (6356.766 + 400.0);
  EXPECT_NEAR(us76(400000.0).temperature_K, 1000.0 - 640.0 * std::exp(-0.01875 * xi), 1e-9);
}

TEST(Us1976, BetweenNodesMonotonicAndPlausible) {
  // 125 km (between 120 and 130) and 550 km (between 500 and 600): inside the neighbours' range
  // and within a few percent of log-linear interpolation of the printed neighbours.
  struct Mid {
    double z_km;
    Row lo, hi;
  };
  for (const Mid& m : {Mid{125.0, {120.0, 360.0, 2.5382e-3, 2.222e-8}, {130.0, 469.27, 1.2505e-3, 8.152e-9}},
                       Mid{550.0, {500.0, 999.24, 3.0236e-7, 5.215e-13}, {600.0, 999.85, 8.2130e-8, 1.137e-13}}}) {
    const auto s = us76(m.z_km * 1000.0);
    EXPECT_LT(s.pressure_Pa, m.lo.p_Pa);
    EXPECT_GT(s.pressure_Pa, m.hi.p_Pa);
    EXPECT_LT(s.density_kg_m3, m.lo.rho);
    EXPECT_GT(s.density_kg_m3, m.hi.rho);
    EXPECT_GT(s.temperature_K, m.lo.T_K);
    EXPECT_LT(s.temperature_K, m.hi.T_K);
    expect_rel(s.pressure_Pa, std::sqrt(m.lo.p_Pa * m.hi.p_Pa), 0.05, "p vs log-linear");
    expect_rel(s.density_kg_m3, std::sqrt(m.lo.rho * m.hi.rho), 0.05, "rho vs log-linear");
  }
}

TEST(Us1976, PressureAndDensityDecreaseEverywhere) {
  auto prev = us76(-5000.0);
  for (double z = -4950.0; z <= 1000000.0; z += 50.0) {
    const auto s = us76(z);
    ASSERT_LT(s.pressure_Pa, prev.pressure_Pa) << "z = " << z;
    ASSERT_LT(s.density_kg_m3, prev.density_kg_m3) << "z = " << z;
    ASSERT_GT(s.temperature_K, 150.0) << "z = " << z;
    ASSERT_GT(s.speed_of_sound_m_s, 250.0) << "z = " << z;
    prev = s;
  }
}

TEST(Us1976, ContinuousAcross86kmAndNodes) {
  const double eps = 1e-6;
  for (double z_km : {86.0, 100.0, 110.0, 120.0, 200.0, 500.0, 900.0}) {
    const double z = z_km * 1000.0;
    const auto lo = us76(z - eps);
    const auto hi = us76(z + eps);
    const std::string label = "Z = " + std::to_string(z_km) + " km";
    expect_rel(hi.pressure_Pa, lo.pressure_Pa, 1e-8, label + " p");
    // 2e-6 for rho = p M / (R T) and T: the standard's printed ellipse constants miss 240 K at
    // 110 km by 2.7e-4 K (1.1e-6 relative); elsewhere both are continuous to rounding.
    expect_rel(hi.density_kg_m3, lo.density_kg_m3, 2e-6, label + " rho");
    expect_rel(hi.temperature_K, lo.temperature_K, 2e-6, label + " T");
  }
  // Speed of sound: TM below 86 km, kinetic T above (documented step of (M7/M0)^1/2 - 1 = -2.1e-4).
  const auto lo = us76(86000.0 - 1e-6);
  const auto hi = us76(86000.0 + 1e-6);
  EXPECT_NEAR(hi.speed_of_sound_m_s / lo.speed_of_sound_m_s, std::sqrt(0.999579), 1e-6);
}

TEST(Us1976, VacuumAbove1000km) {
  const auto top = us76(1000000.0);
  for (double z : {1000000.0 + 1.0, 2.0e6, 4.0e7}) {
    const auto s = us76(z);
    EXPECT_EQ(s.pressure_Pa, 0.0);
    EXPECT_EQ(s.density_kg_m3, 0.0);
    EXPECT_DOUBLE_EQ(s.temperature_K, top.temperature_K);
    EXPECT_DOUBLE_EQ(s.speed_of_sound_m_s, std::sqrt(1.4 * kRstar * top.temperature_K / kM0));
  }
}

TEST(Us1976, NaNPropagates) {
  const auto s = us76(std::numeric_limits<double>::quiet_NaN());
  EXPECT_TRUE(std::isnan(s.density_kg_m3));
  EXPECT_TRUE(std::isnan(s.pressure_Pa));
}

// ---------------------------------------------------------------------------------------------
// Exponential, vacuum, factory, dispatch
// ---------------------------------------------------------------------------------------------

TEST(Exponential, MatchesClosedForm) {
  Exponential m;
  m.density_sea_level_kg_m3 = 1.3;
  m.scale_height_m = 8000.0;
  m.temperature_K = 250.0;
  for (double h : {-1000.0, 0.0, 8000.0, 50000.0, 300000.0}) {
    const auto s = m.at(h);
    const double rho = 1.3 * std::exp(-h / 8000.0);
    expect_rel(s.density_kg_m3, rho, 1e-14, "rho");
    expect_rel(s.pressure_Pa, rho * kRstar * 250.0 / kM0, 1e-14, "p");
    EXPECT_EQ(s.temperature_K, 250.0);
    EXPECT_NEAR(s.speed_of_sound_m_s, std::sqrt(1.4 * kRstar * 250.0 / kM0), 1e-12);
  }
  // Defaults: sea-level pressure close to the standard's 101325 Pa.
  EXPECT_NEAR(Exponential{}.at(0.0).pressure_Pa, 101325.0, 5.0);
}

TEST(Vacuum, ZeroEverythingButSpeedOfSound) {
  const auto s = Vacuum{}.at(12345.0);
  EXPECT_EQ(s.temperature_K, 0.0);
  EXPECT_EQ(s.pressure_Pa, 0.0);
  EXPECT_EQ(s.density_kg_m3, 0.0);
  EXPECT_EQ(s.speed_of_sound_m_s, 1.0);
}

TEST(MakeAtmosphere, BuildsEachModel) {
  EXPECT_TRUE(std::holds_alternative<Us1976>(make_atmosphere({})));
  EXPECT_TRUE(std::holds_alternative<Vacuum>(make_atmosphere({"none"})));
  const Atmosphere e = make_atmosphere({"exponential", 1.1, 6500.0, 240.0});
  ASSERT_TRUE(std::holds_alternative<Exponential>(e));
  EXPECT_EQ(std::get<Exponential>(e).density_sea_level_kg_m3, 1.1);
  EXPECT_EQ(std::get<Exponential>(e).scale_height_m, 6500.0);
  EXPECT_EQ(std::get<Exponential>(e).temperature_K, 240.0);
}

TEST(MakeAtmosphere, RejectsUnknownNamesAndBadParameters) {
  for (const char* name : {"US76", "isa", ""}) {
    try {
      make_atmosphere({name});
      ADD_FAILURE() << "no exception for model \"" << name << "\"";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("unknown model \"" + std::string(name) + "\""),
                std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("exponential"), std::string::npos) << e.what();
    }
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<AtmosphereSettings> bad = {
      {"exponential", 0.0, 7200.0, 288.15},   {"exponential", -1.0, 7200.0, 288.15},
      {"exponential", 1.225, 0.0, 288.15},    {"exponential", 1.225, -7200.0, 288.15},
      {"exponential", 1.225, 7200.0, 0.0},    {"exponential", 1.225, 7200.0, -10.0},
      {"exponential", nan, 7200.0, 288.15},   {"exponential", 1.225, inf, 288.15},
  };
  for (const AtmosphereSettings& s : bad) {
    EXPECT_THROW(make_atmosphere(s), std::invalid_argument);
  }
  try {
    make_atmosphere({"exponential", 1.225, -7200.0, 288.15});
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("scale_height_m"), std::string::npos) << e.what();
  }
}

TEST(Evaluate, DispatchesToTheHeldModel) {
  const Atmosphere us = Us1976{};
  const Atmosphere ex = Exponential{};
  const Atmosphere none = Vacuum{};
  EXPECT_EQ(evaluate(us, 30000.0).density_kg_m3, us76(30000.0).density_kg_m3);
  EXPECT_EQ(evaluate(ex, 30000.0).density_kg_m3, Exponential{}.at(30000.0).density_kg_m3);
  EXPECT_EQ(evaluate(none, 30000.0).density_kg_m3, 0.0);
  const AD x(30000.0, 1, 0);
  EXPECT_DOUBLE_EQ(evaluate(us, x).density_kg_m3.value(), us76(30000.0).density_kg_m3);
}

// ---------------------------------------------------------------------------------------------
// Derivatives
// ---------------------------------------------------------------------------------------------

double derivative_or_zero(const AD& y) { return y.derivatives().size() ? y.derivatives()[0] : 0.0; }

TEST(Us1976, AutoDiffDerivativesMatchFiniteDifferences) {
  // Altitudes inside every 0-86 km layer, the 80-86 km Table 8 region, and the upper segments
  // (each temperature formula, several interpolation intervals), away from joins.
  const double h = 1.0;  // m
  for (double z : {-2000.0, 500.0, 5000.0, 15000.0, 25000.0, 40000.0, 49000.0, 60000.0, 75000.0,
                   83250.0, 87300.0, 93500.0, 103000.0, 107700.0, 112500.0, 117000.0, 125000.0,
                   175000.0, 333000.0, 650000.0, 950000.0}) {
    const AD x(z, 1, 0);
    const auto s = Us1976{}.at(x);
    const auto up = us76(z + h);
    const auto dn = us76(z - h);
    const auto fd = [&](double a, double b) { return (a - b) / (2.0 * h); };
    const std::string label = "z = " + std::to_string(z);
    expect_rel(derivative_or_zero(s.density_kg_m3), fd(up.density_kg_m3, dn.density_kg_m3), 1e-5,
               label + " drho/dh");
    expect_rel(derivative_or_zero(s.pressure_Pa), fd(up.pressure_Pa, dn.pressure_Pa), 1e-5,
               label + " dp/dh");
    const double dT = fd(up.temperature_K, dn.temperature_K);
    EXPECT_NEAR(derivative_or_zero(s.temperature_K), dT, 1e-5 * std::abs(dT) + 1e-12) << label;
    const double da = fd(up.speed_of_sound_m_s, dn.speed_of_sound_m_s);
    EXPECT_NEAR(derivative_or_zero(s.speed_of_sound_m_s), da, 1e-5 * std::abs(da) + 1e-12) << label;
    EXPECT_DOUBLE_EQ(s.density_kg_m3.value(), us76(z).density_kg_m3);
  }
}

TEST(Us1976, AutoDiffOutsideTheModelRangeHasZeroDerivatives) {
  for (double z : {-8000.0, 1.5e6}) {
    const AD x(z, 1, 0);
    const auto s = Us1976{}.at(x);
    EXPECT_EQ(derivative_or_zero(s.density_kg_m3), 0.0);
    EXPECT_EQ(derivative_or_zero(s.pressure_Pa), 0.0);
    EXPECT_EQ(derivative_or_zero(s.temperature_K), 0.0);
    EXPECT_EQ(s.density_kg_m3.derivatives().size(), 1);
  }
}

TEST(Exponential, AutoDiffDerivative) {
  const Exponential m;
  const AD x(20000.0, 1, 0);
  const auto s = m.at(x);
  expect_rel(derivative_or_zero(s.density_kg_m3),
             -1.225 / 7200.0 * std::exp(-20000.0 / 7200.0), 1e-14, "drho/dh");
  EXPECT_EQ(derivative_or_zero(s.temperature_K), 0.0);
}

}  // namespace
