// Fairing jettison by heat flux (issue 11, `optimize.max_fairing_heat_flux_W_m2`): the
// free-molecular heat flux 0.5 rho v_rel^3 at the jettison event at most the limit (ranges jettison
// at about 1135 W/m^2, Falcon User's Guide sec. 4.3.9). With a free duration for the phase that ends
// with the jettison the optimizer drops the fairing as early as the limit allows.
#include <fmt/format.h>

#include <limits>

#include "liftoff/atmosphere/atmosphere.hpp"
#include "liftoff/design/constraints/family.hpp"
#include "liftoff/earth/frames.hpp"

namespace liftoff::design {
namespace {

class FairingHeatFlux final : public FamilyOf<FairingHeatFlux> {
 public:
  std::string_view name() const override { return "fairing heat flux"; }

  void declare(const DeclareContext& ctx, std::vector<Constraint>& rows) const override {
    if (!ctx.spec.max_fairing_heat_flux_W_m2) return;
    for (std::size_t k = 0; k < ctx.first.events.size(); ++k) {
      if (!ctx.first.events[k].is_fairing) continue;
      Constraint c;
      c.family = this;
      c.index = c.at = int(k);
      c.scale = *ctx.spec.max_fairing_heat_flux_W_m2;
      c.lower = -std::numeric_limits<double>::infinity();
      c.upper = *ctx.spec.max_fairing_heat_flux_W_m2;
      c.name = "heat flux at fairing jettison [W/m^2]";
      c.reads = RowReads::event;
      rows.push_back(c);
    }
  }

  template <class T>
  T value_of(const Constraint& c, const EvalContext<T>& ctx) const {
    const auto& m = ctx.mission;
    const auto& s = ctx.flight.events.at(c.index).state;
    const auto geo = earth::geodetic_from_ecef(earth::ecef_from_eci(s.r_eci, s.time_s, m.earth), m.earth);
    const auto atm = atmosphere::make_atmosphere(m.atmosphere_settings);
    const T rho = atmosphere::evaluate(atm, geo.altitude_m).density_kg_m3;
    const T v = earth::relative_velocity_eci(s.r_eci, s.v_eci, m.earth).norm();
    return 0.5 * rho * v * v * v;
  }
};

}  // namespace

const ConstraintFamily& fairing_heat_flux() {
  static const FairingHeatFlux family;
  return family;
}

}  // namespace liftoff::design
