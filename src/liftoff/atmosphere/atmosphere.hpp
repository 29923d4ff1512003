#pragma once
// Atmosphere models, templated on the scalar T (double or liftoff::AD):
//   Us1976      U.S. Standard Atmosphere, 1976, from -5 km to 1000 km geometric altitude.
//   Exponential isothermal exponential atmosphere (closed form).
//   Vacuum      no atmosphere.
// Units are SI; the argument is the geometric altitude above the reference surface [m].
// See docs/models/atmosphere.md for the sources, the interpolation above 86 km and its accuracy.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <variant>

#include "liftoff/earth/constants.hpp"
#include "liftoff/earth/scalar.hpp"

namespace liftoff::atmosphere {

// ================================================================================================
// U.S. Standard Atmosphere, 1976 (NOAA-S/T 76-1562, NOAA/NASA/USAF, Washington DC, October 1976):
// every constant of the model lives here. Table numbers refer to that document.
// ================================================================================================
namespace us76 {

// Defining constants.
inline constexpr double g0_m_s2 = constants::g0_m_s2;        // 9.80665 m/s^2
inline constexpr double r0_m = 6356766.0;                      // Earth radius for H <-> Z [m]
inline constexpr double r0_km = r0_m / 1000.0;                 // 6356.766 km
inline constexpr double R_star = 8314.32;                      // gas constant [J/(kmol K)]
inline constexpr double M0 = 28.9644;                          // sea-level mean molar mass [kg/kmol]
inline constexpr double gamma_air = 1.4;                          // ratio of specific heats (speed of sound)
inline constexpr double p_sea_level_Pa = 101325.0;
inline constexpr double T_sea_level_K = 288.15;
inline constexpr double g0M0_over_R = g0_m_s2 * M0 / R_star;   // 0.0341632 K/m'

// 0-86 km: seven layers linear in molecular-scale temperature TM versus geopotential altitude H
// (Table 4). The base pressures are not the rounded printed ones (22632, 5474.8, 868.01, 110.90,
// 66.938, 3.9564, 0.37338 Pa): they are the standard's barometric formulas chained from 101325 Pa
// at full double precision (each rounds to the printed value), so that p is continuous at every
// layer base.
inline constexpr std::size_t kLayers = 7;
inline constexpr std::array<double, kLayers + 1> H_base_m = {
    0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0, 84852.0};
inline constexpr std::array<double, kLayers> lapse_K_m = {
    -0.0065, 0.0, 0.0010, 0.0028, 0.0, -0.0028, -0.0020};
inline constexpr std::array<double, kLayers + 1> TM_base_K = {
    288.15, 216.65, 216.65, 228.65, 270.65, 270.65, 214.65, 186.946};
inline constexpr std::array<double, kLayers + 1> p_base_Pa = {
    101325.0,           22632.06397346,     5474.888669678,     868.0186847552,
    110.9063055550,     66.93887311869,     3.956420428041,     0.3733835899762};

// 80-86 km: M/M0 (Table 8, every 0.5 km of geometric altitude from 80 km). Kinetic temperature
// is T = TM * M/M0 there; pressure, density and speed of sound depend on TM only.
inline constexpr double molar_ratio_start_m = 80000.0;
inline constexpr double molar_ratio_step_m = 500.0;
inline constexpr std::array<double, 13> molar_mass_ratio = {
    1.000000, 0.999996, 0.999989, 0.999971, 0.999941, 0.999909, 0.999870,
    0.999829, 0.999786, 0.999741, 0.999694, 0.999641, 0.999579};

// Above 86 km: the standard's kinetic-temperature formulas versus geometric altitude Z, in km.
inline constexpr double z_upper_m = 86000.0;   // Z7: start of the upper regime
inline constexpr double T7_K = 186.8673;        // 86-91 km isothermal
inline constexpr double z8_km = 91.0;           // 91-110 km elliptical segment
inline constexpr double Tc_K = 263.1905;
inline constexpr double A_ellipse_K = -76.3232;
inline constexpr double a_ellipse_km = -19.9429;
inline constexpr double z9_km = 110.0;          // 110-120 km linear
inline constexpr double T9_K = 240.0;
inline constexpr double lapse9_K_km = 12.0;
inline constexpr double z10_km = 120.0;         // above 120 km exponential approach to T_inf
inline constexpr double T10_K = 360.0;
inline constexpr double T_inf_K = 1000.0;
inline constexpr double lambda_per_km = 0.01875;

// Model limits.
inline constexpr double z_min_m = -5000.0;      // the standard's tables start at -5 km
inline constexpr double z_top_m = 1000000.0;    // and end at 1000 km

// Above 86 km the standard gives p and rho only in tables (computed from its diffusion equations
// for N2, O, O2, Ar, He, H). Nodes for the interpolation, geometric altitude [km], pressure [Pa],
// density [kg/m^3]. Sources, all U.S. Standard Atmosphere 1976:
//   Table I (geometric altitude), as printed (p converted from mb to Pa), except
//   86 km  : replaced at run time by the 0-86 km formulas at 86 km (0.373380 Pa, 6.95782e-6; printed
//            0.37338, 6.958e-6), so that p and rho are continuous there;
//   115 km : p = N k T and rho = sum(n_i M_i)/N_A from the printed Table VIII number densities
//            (N2 7.254e17, O 1.428e17, O2 9.646e16, Ar 3.386e15, He 4.648e13 m^-3) at T = 300 K;
//   105 km : no printed value was at hand. Computed from the standard's own defining diffusion
//            equations; the same computation reproduces the printed Table I p and rho at 100,
//            101, 102 and 110 km to <= 1.4e-5 and 8e-5.
// ln p and ln M (M = rho R* T / p, the mean molar mass) are interpolated with cubic Hermite
// polynomials; the kinetic temperature T comes from the formulas above and rho = p M / (R* T).
struct UpperNode {
  double z_km;
  double p_Pa;
  double rho_kg_m3;
};
inline constexpr std::array<UpperNode, 31> upper_nodes = {{
    {86.0, 3.7338e-1, 6.958e-6},   {88.0, 2.6173e-1, 4.875e-6},   {90.0, 1.8359e-1, 3.416e-6},
    {92.0, 1.2887e-1, 2.393e-6},   {94.0, 9.0560e-2, 1.670e-6},   {96.0, 6.3765e-2, 1.162e-6},
    {98.0, 4.5057e-2, 8.071e-7},   {100.0, 3.2011e-2, 5.604e-7},  {102.0, 2.3144e-2, 3.935e-7},
    {105.0, 1.4477e-2, 2.325e-7},  {110.0, 7.1042e-3, 9.708e-8},  {115.0, 4.0097e-3, 4.289e-8},
    {120.0, 2.5382e-3, 2.222e-8},  {130.0, 1.2505e-3, 8.152e-9},  {140.0, 7.2028e-4, 3.831e-9},
    {150.0, 4.5422e-4, 2.076e-9},  {160.0, 3.0395e-4, 1.233e-9},  {180.0, 1.5271e-4, 5.194e-10},
    {200.0, 8.4736e-5, 2.541e-10}, {250.0, 2.4767e-5, 6.073e-11}, {300.0, 8.7704e-6, 1.916e-11},
    {350.0, 3.4498e-6, 7.014e-12}, {400.0, 1.4518e-6, 2.803e-12}, {450.0, 6.4468e-7, 1.184e-12},
    {500.0, 3.0236e-7, 5.215e-13}, {600.0, 8.2130e-8, 1.137e-13}, {700.0, 3.1908e-8, 3.070e-14},
    {750.0, 2.2599e-8, 1.788e-14}, {800.0, 1.7036e-8, 1.136e-14}, {900.0, 1.0873e-8, 5.759e-15},
    {1000.0, 7.5138e-9, 3.561e-15},
}};
inline constexpr std::size_t kUpperNodeCount = upper_nodes.size();

}  // namespace us76

// ================================================================================================

template <class T>
struct AtmosphereState {
  T temperature_K;
  T pressure_Pa;
  T density_kg_m3;
  T speed_of_sound_m_s;
};

// U.S. Standard Atmosphere 1976. Below -5 km the state is held at its -5 km value (the first
// layer's formulas are used from -5 km to 0); above 1000 km p = rho = 0 and T and the speed of
// sound keep their 1000 km values.
struct Us1976 {
  template <class T>
  AtmosphereState<T> at(const T& geometric_altitude_m) const;
};

// Isothermal exponential atmosphere: rho = rho0 exp(-h/Hs), p = rho R* T / M0,
// a = sqrt(gamma R* T / M0) (R*, M0, gamma of US76). Closed form at every altitude.
struct Exponential {
  double density_sea_level_kg_m3 = 1.225;
  double scale_height_m = 7200.0;
  double temperature_K = 288.15;
  template <class T>
  AtmosphereState<T> at(const T& h) const;
};

// No atmosphere: zero temperature, pressure and density; speed of sound 1 m/s so that a Mach
// number computed as v / a never divides by zero.
struct Vacuum {
  template <class T>
  AtmosphereState<T> at(const T& h) const;
};

using Atmosphere = std::variant<Us1976, Exponential, Vacuum>;

struct AtmosphereSettings {
  std::string model = "us76";  // "us76", "exponential" or "none"
  double density_sea_level_kg_m3 = 1.225;
  double scale_height_m = 7200.0;
  double temperature_K = 288.15;
};

// Builds the model named in the settings. Throws std::invalid_argument for an unknown model name,
// and, for "exponential", for a parameter that is not a positive finite number.
Atmosphere make_atmosphere(const AtmosphereSettings& settings);

template <class T>
AtmosphereState<T> evaluate(const Atmosphere& atm, const T& geometric_altitude_m) {
  return std::visit([&](const auto& model) { return model.at(geometric_altitude_m); }, atm);
}

// ================================================================================================
// Implementation
// ================================================================================================
namespace detail {

// A constant with the derivative layout of x (zero derivatives of x's size for AD), so that
// constant branches mix with differentiated ones without size mismatches.
inline double constant_like(double, double c) { return c; }
inline AD constant_like(const AD& x, double c) {
  return AD(c, DerivativeVector::Zero(x.derivatives().size()));
}

// One upper-atmosphere interval: y(t) = c0 + t (c1 + t (c2 + t c3)), t = (Z - z0) / (z1 - z0).
struct UpperSegment {
  double z0_m;
  double inv_width_per_m;
  std::array<double, 4> ln_p;
  std::array<double, 4> ln_molar_mass;
};
struct UpperTable {
  std::array<double, us76::kUpperNodeCount> z_m;   // node altitudes, for the segment search
  std::array<UpperSegment, us76::kUpperNodeCount - 1> segments;
  double temperature_top_K;                         // T at 1000 km
  double speed_of_sound_top_m_s;
};
UpperTable build_upper_table();  // atmosphere.cpp
inline const UpperTable& upper_table() {
  static const UpperTable table = build_upper_table();
  return table;
}

// 0-86 km (and the extrapolation down to -5 km): the layer formulas in geopotential altitude.
template <class T>
AtmosphereState<T> us76_lower(const T& z_m) {
  using std::exp;
  using std::pow;
  using std::sqrt;
  const T H = us76::r0_m * z_m / (us76::r0_m + z_m);
  const double Hv = value_of(H);
  std::size_t b = 0;
  for (std::size_t i = 1; i < us76::kLayers; ++i) {
    if (Hv >= us76::H_base_m[i]) b = i;
  }
  const double Hb = us76::H_base_m[b];
  const double Tb = us76::TM_base_K[b];
  const double L = us76::lapse_K_m[b];
  const T TM = Tb + L * (H - Hb);
  T p;
  if (L == 0.0) {
    p = us76::p_base_Pa[b] * exp(-us76::g0M0_over_R * (H - Hb) / Tb);
  } else {
    const T ratio = Tb / TM;
    p = us76::p_base_Pa[b] * pow(ratio, us76::g0M0_over_R / L);
  }
  const T rho = p * (us76::M0 / us76::R_star) / TM;
  const T a = sqrt((us76::gamma_air * us76::R_star / us76::M0) * TM);
  const double zv = value_of(z_m);
  if (zv < us76::molar_ratio_start_m) return {TM, p, rho, a};
  // 80-86 km: kinetic temperature T = TM M/M0, M/M0 linear between the Table 8 entries.
  constexpr double last_interval = static_cast<double>(us76::molar_mass_ratio.size() - 2);
  const double s = std::clamp((zv - us76::molar_ratio_start_m) / us76::molar_ratio_step_m, 0.0,
                              last_interval);
  const auto i = static_cast<std::size_t>(s);
  const double f0 = us76::molar_mass_ratio[i];
  const double df = us76::molar_mass_ratio[i + 1] - f0;
  const double z_i = us76::molar_ratio_start_m + static_cast<double>(i) * us76::molar_ratio_step_m;
  const T ratio_M = f0 + df * ((z_m - z_i) / us76::molar_ratio_step_m);
  return {TM * ratio_M, p, rho, a};
}

// Kinetic temperature above 86 km (the standard's formulas).
template <class T>
T us76_upper_temperature(const T& z_m) {
  using std::exp;
  using std::sqrt;
  const double zv = value_of(z_m);
  const T z_km = z_m * 1e-3;
  if (zv < us76::z8_km * 1000.0) return constant_like(z_m, us76::T7_K);
  if (zv < us76::z9_km * 1000.0) {
    const T b = (z_km - us76::z8_km) / us76::a_ellipse_km;
    return us76::Tc_K + us76::A_ellipse_K * sqrt(1.0 - b * b);
  }
  if (zv < us76::z10_km * 1000.0) return us76::T9_K + us76::lapse9_K_km * (z_km - us76::z9_km);
  const T xi = (z_km - us76::z10_km) * (us76::r0_km + us76::z10_km) / (us76::r0_km + z_km);
  return us76::T_inf_K - (us76::T_inf_K - us76::T10_K) * exp(-us76::lambda_per_km * xi);
}

// 86-1000 km: T from the formulas, ln p and ln M from the Hermite segments.
template <class T>
AtmosphereState<T> us76_upper(const T& z_m) {
  using std::exp;
  using std::sqrt;
  const UpperTable& table = upper_table();
  const double zv = value_of(z_m);
  const auto it = std::upper_bound(table.z_m.begin(), table.z_m.end(), zv);
  const std::ptrdiff_t k = std::clamp<std::ptrdiff_t>((it - table.z_m.begin()) - 1, 0,
                                                      static_cast<std::ptrdiff_t>(table.segments.size()) - 1);
  const UpperSegment& seg = table.segments[static_cast<std::size_t>(k)];
  const T t = (z_m - seg.z0_m) * seg.inv_width_per_m;
  const T ln_p = seg.ln_p[0] + t * (seg.ln_p[1] + t * (seg.ln_p[2] + t * seg.ln_p[3]));
  const T ln_M = seg.ln_molar_mass[0] +
                 t * (seg.ln_molar_mass[1] + t * (seg.ln_molar_mass[2] + t * seg.ln_molar_mass[3]));
  const T temperature = us76_upper_temperature(z_m);
  const T p = exp(ln_p);
  const T rho = exp(ln_p + ln_M) / (us76::R_star * temperature);
  // The standard defines the speed of sound only below 86 km; above, the same formula is used
  // with the kinetic temperature (see docs/models/atmosphere.md).
  const T a = sqrt((us76::gamma_air * us76::R_star / us76::M0) * temperature);
  return {temperature, p, rho, a};
}

}  // namespace detail

template <class T>
AtmosphereState<T> Us1976::at(const T& geometric_altitude_m) const {
  const T& z = geometric_altitude_m;
  const double zv = value_of(z);
  if (zv > us76::z_top_m) {
    const detail::UpperTable& table = detail::upper_table();
    return {detail::constant_like(z, table.temperature_top_K), detail::constant_like(z, 0.0),
            detail::constant_like(z, 0.0), detail::constant_like(z, table.speed_of_sound_top_m_s)};
  }
  if (zv < us76::z_min_m) return detail::us76_lower(detail::constant_like(z, us76::z_min_m));
  if (zv < us76::z_upper_m) return detail::us76_lower(z);
  return detail::us76_upper(z);  // also reached by NaN, which then propagates
}

template <class T>
AtmosphereState<T> Exponential::at(const T& h) const {
  using std::exp;
  using std::sqrt;
  const T rho = density_sea_level_kg_m3 * exp(-h / scale_height_m);
  const double p_over_rho = us76::R_star * temperature_K / us76::M0;
  return {detail::constant_like(h, temperature_K), rho * p_over_rho, rho,
          detail::constant_like(h, sqrt(us76::gamma_air * p_over_rho))};
}

template <class T>
AtmosphereState<T> Vacuum::at(const T& h) const {
  return {detail::constant_like(h, 0.0), detail::constant_like(h, 0.0),
          detail::constant_like(h, 0.0), detail::constant_like(h, 1.0)};
}

}  // namespace liftoff::atmosphere
