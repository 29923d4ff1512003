// Path limits on every integration sample (paper eq. 26): dynamic pressure and q alpha on the
// samples below 150 km of the initial flight, axial acceleration on all. One smooth row per
// sample, where a single max() would not be; reported as one row (the group's maximum).
#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "liftoff/design/constraints/family.hpp"

namespace liftoff::design {
namespace {

enum Quantity { dynamic_pressure, q_alpha, axial_acceleration };

template <class T>
T quantity(Quantity k, const flight::StepSample<T>& s) {
  switch (k) {
    case dynamic_pressure: return s.dynamic_pressure_Pa;
    case q_alpha: return s.dynamic_pressure_Pa * s.alpha_rad;
    case axial_acceleration: return s.axial_acceleration_m_s2;
  }
  return T(0.0);
}

class PathLimits final : public FamilyOf<PathLimits> {
 public:
  std::string_view name() const override { return "path limits"; }

  void declare(const DeclareContext& ctx, std::vector<Constraint>& rows) const override {
    const auto& first = ctx.first;
    std::vector<int> atmospheric, all;
    for (std::size_t i = 0; i < first.samples.size(); ++i) {
      all.push_back(int(i));
      const int p = first.samples[i].phase;
      if (first.phases[p].start.r_eci.norm() - ctx.mission.earth.equatorial_radius_m < 150e3) atmospheric.push_back(int(i));
    }
    auto add = [&](Quantity k, const std::optional<double>& limit, const std::vector<int>& samples, const char* what,
                   const char* unit, const char* group) {
      if (!limit) return;
      for (int i : samples) {
        Constraint c;
        c.family = this;
        c.kind = k;
        c.index = c.at = i;
        c.scale = *limit;
        c.lower = -std::numeric_limits<double>::infinity();
        c.upper = *limit;
        c.name = fmt::format("{} at sample {} {}", what, i, unit);
        c.group = group;
        c.reads = RowReads::sample;
        rows.push_back(c);
      }
    };
    add(dynamic_pressure, ctx.spec.max_dynamic_pressure_Pa, atmospheric, "dynamic pressure", "[Pa]", "max dynamic pressure [Pa]");
    add(q_alpha, ctx.spec.max_q_alpha_Pa_rad, atmospheric, "q alpha", "[Pa rad]", "max q alpha [Pa rad]");
    add(axial_acceleration, ctx.spec.max_axial_acceleration_m_s2, all, "axial acceleration", "[m/s^2]", "max axial acceleration [m/s^2]");
  }

  template <class T>
  T value_of(const Constraint& c, const EvalContext<T>& ctx) const {
    return quantity(Quantity(c.kind), ctx.flight.samples.at(c.index));
  }

  // The maximum over the re-flight's dense samples.
  double reflown_value(const Constraint& c, const ReflownContext& ctx) const override {
    double v = 0.0;
    for (const auto& s : ctx.reflown.samples) v = std::max(v, quantity(Quantity(c.kind), s));
    return v;
  }
};

}  // namespace

const ConstraintFamily& path_limits() {
  static const PathLimits family;
  return family;
}

}  // namespace liftoff::design
