// Burnout phases keep a positive duration; free phases do not burn more propellant than their
// elements hold. Both read only the masses and durations (no segment state).
#include <fmt/format.h>

#include <limits>

#include "liftoff/design/constraints/family.hpp"

namespace liftoff::design {
namespace {

enum Quantity { phase_duration, propellant_remaining };

class DurationsAndPropellant final : public FamilyOf<DurationsAndPropellant> {
 public:
  std::string_view name() const override { return "durations and propellant"; }

  void declare(const DeclareContext& ctx, std::vector<Constraint>& rows) const override {
    const Mission& m = ctx.mission;
    auto add = [&](Quantity k, int index, double scale, double lower, std::string name) {
      Constraint c;
      c.family = this;
      c.kind = k;
      c.index = index;
      c.scale = scale;
      c.lower = lower;
      c.upper = std::numeric_limits<double>::infinity();
      c.name = std::move(name);
      c.reads = RowReads::masses_and_durations;
      rows.push_back(c);
    };
    for (std::size_t p = 0; p < m.phases.size(); ++p) {
      const auto& ph = m.phases[p];
      if (ph.duration_kind == mission::DurationKind::burnout)
        add(phase_duration, int(p), 100.0, 1.0, fmt::format("duration of {} [s]", ph.name));
      if (ph.duration_kind == mission::DurationKind::free)
        for (int e : ph.burning)
          add(propellant_remaining, e, 1e3, 0.0, fmt::format("propellant left in {} [kg]", m.vehicle.elements[e].name));
    }
  }

  template <class T>
  T value_of(const Constraint& c, const EvalContext<T>& ctx) const {
    const auto& fr = ctx.flight;
    if (c.kind == phase_duration) return fr.phases.at(c.index).duration_s;
    const auto& e = ctx.mission.vehicle.elements[c.index];
    T val = e.propellant_mass_kg(ctx.inputs.structural_mass_kg[c.index]);
    if (fr.consumed_kg.size() > std::size_t(c.index)) {
      val -= fr.consumed_kg[c.index];  // follows thrust profiles (docs/models/thrust-profile.md)
    } else {
      for (std::size_t p = 0; p < fr.phases.size(); ++p)
        for (int b : ctx.mission.phases[p].burning)
          if (b == c.index) val -= fr.mass_flow_kg_s.at(c.index) * fr.phases[p].duration_s;  // sized engines (issue 11)
    }
    return val;
  }
};

}  // namespace

const ConstraintFamily& durations_and_propellant() {
  static const DurationsAndPropellant family;
  return family;
}

}  // namespace liftoff::design
