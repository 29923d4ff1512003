// Atmosphere models: the US76 upper-atmosphere interpolation table and the model factory.
#include "liftoff/atmosphere/atmosphere.hpp"

#include <cmath>
#include <stdexcept>

namespace liftoff::atmosphere {

namespace detail {

namespace {

// Cubic Hermite on [0, 1] in power form, from end values y0, y1 and end slopes m0, m1 (already
// scaled by the interval width).
std::array<double, 4> hermite_coefficients(double y0, double y1, double m0, double m1) {
  return {y0, m0, 3.0 * (y1 - y0) - 2.0 * m0 - m1, 2.0 * (y0 - y1) + m0 + m1};
}

}  // namespace

UpperTable build_upper_table() {
  constexpr std::size_t n = us76::kUpperNodeCount;
  std::array<double, n> z{}, ln_p{}, dln_p{}, ln_M{}, dln_M{};
  for (std::size_t i = 0; i < n; ++i) {
    z[i] = us76::upper_nodes[i].z_km * 1000.0;
    double p = us76::upper_nodes[i].p_Pa;
    double rho = us76::upper_nodes[i].rho_kg_m3;
    if (i == 0) {
      // Start from the 0-86 km formulas so that p and rho (and dp/dZ) are continuous at 86 km.
      const AtmosphereState<double> lower = us76_lower(z[0]);
      p = lower.pressure_Pa;
      rho = lower.density_kg_m3;
    }
    const double temperature = us76_upper_temperature(z[i]);
    const double g = us76::g0_m_s2 * std::pow(us76::r0_m / (us76::r0_m + z[i]), 2);
    ln_p[i] = std::log(p);
    dln_p[i] = -rho * g / p;  // hydrostatic equilibrium, dp/dZ = -rho g
    ln_M[i] = std::log(rho * us76::R_star * temperature / p);
  }
  // ln M slopes: three-point (parabolic) estimates, one-sided at the ends.
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = z[i] - z[i - 1];
    const double h1 = z[i + 1] - z[i];
    const double d0 = (ln_M[i] - ln_M[i - 1]) / h0;
    const double d1 = (ln_M[i + 1] - ln_M[i]) / h1;
    dln_M[i] = (h1 * d0 + h0 * d1) / (h0 + h1);
  }
  {
    const double h0 = z[1] - z[0], h1 = z[2] - z[1];
    const double d0 = (ln_M[1] - ln_M[0]) / h0, d1 = (ln_M[2] - ln_M[1]) / h1;
    dln_M[0] = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
  }
  {
    const double h0 = z[n - 1] - z[n - 2], h1 = z[n - 2] - z[n - 3];
    const double d0 = (ln_M[n - 1] - ln_M[n - 2]) / h0, d1 = (ln_M[n - 2] - ln_M[n - 3]) / h1;
    dln_M[n - 1] = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
  }

  UpperTable table{};
  table.z_m = z;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double h = z[i + 1] - z[i];
    UpperSegment& seg = table.segments[i];
    seg.z0_m = z[i];
    seg.inv_width_per_m = 1.0 / h;
    seg.ln_p = hermite_coefficients(ln_p[i], ln_p[i + 1], h * dln_p[i], h * dln_p[i + 1]);
    seg.ln_molar_mass = hermite_coefficients(ln_M[i], ln_M[i + 1], h * dln_M[i], h * dln_M[i + 1]);
  }
  table.temperature_top_K = us76_upper_temperature(us76::z_top_m);
  table.speed_of_sound_top_m_s =
      std::sqrt(us76::gamma_air * us76::R_star * table.temperature_top_K / us76::M0);
  return table;
}

}  // namespace detail

namespace {

void require_positive(double value, const char* name) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw std::invalid_argument(std::string("atmosphere: exponential model parameter ") + name +
                                " must be a positive finite number, got " +
                                std::to_string(value));
  }
}

}  // namespace

Atmosphere make_atmosphere(const AtmosphereSettings& settings) {
  if (settings.model == "us76") return Us1976{};
  if (settings.model == "none") return Vacuum{};
  if (settings.model == "exponential") {
    require_positive(settings.density_sea_level_kg_m3, "density_sea_level_kg_m3");
    require_positive(settings.scale_height_m, "scale_height_m");
    require_positive(settings.temperature_K, "temperature_K");
    Exponential model;
    model.density_sea_level_kg_m3 = settings.density_sea_level_kg_m3;
    model.scale_height_m = settings.scale_height_m;
    model.temperature_K = settings.temperature_K;
    return model;
  }
  throw std::invalid_argument("atmosphere: unknown model \"" + settings.model +
                              "\" (expected \"us76\", \"exponential\" or \"none\")");
}

}  // namespace liftoff::atmosphere
