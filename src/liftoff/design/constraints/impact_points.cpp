// Impact-point limits (paper eqs. 27-28, docs/range-safety.md): latitude/longitude boxes and
// polygon drop zones for the IIP of a separated object at its separation, and keep-out zones
// for the IIP at every sample of the chosen phases. Three families, in this order of rows with
// the gravity-turn alignment between the boxes and the zones (registry.cpp).
#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "liftoff/design/constraints/family.hpp"
#include "liftoff/safety/range_constraints.hpp"

namespace liftoff::design {
namespace {

constexpr double kDeg = constants::deg;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kGroundTolerance_rad = 0.01 * kDeg;  // about 1 km on the ground

int event_of(const DeclareContext& ctx, const std::string& object) {
  const int ev = separation_event(ctx.first, object);
  if (ev < 0)
    throw std::invalid_argument(fmt::format("{}: optimize.impact_points: '{}' is never separated in the flight sequence",
                                            ctx.mission.source_file, object));
  return ev;
}

Constraint ground_row(const ConstraintFamily* f, int kind, RowReads reads, int at, double lower, double upper, std::string name) {
  Constraint c;
  c.family = f;
  c.kind = kind;
  c.index = c.at = at;
  c.scale = kDeg;
  c.lower = lower;
  c.upper = upper;
  c.name = std::move(name);
  c.reads = reads;
  return c;
}

enum BoxQuantity { latitude, longitude };

class ImpactBoxes final : public FamilyOf<ImpactBoxes> {
 public:
  std::string_view name() const override { return "impact-point boxes"; }

  void declare(const DeclareContext& ctx, std::vector<Constraint>& rows) const override {
    for (const ImpactConstraint& ic : ctx.spec.impacts) {
      const int ev = event_of(ctx, ic.object);
      if (ic.latitude_rad.is_set())
        rows.push_back(ground_row(this, latitude, RowReads::event, ev, ic.latitude_rad.lower, ic.latitude_rad.upper,
                                  fmt::format("IIP latitude of {} [rad]", ic.object)));
      if (ic.longitude_rad.is_set()) {
        // A box with min > max runs east across 180 deg; longitudes are compared near the box's
        // centre (or its one finite bound), so neither case has a jump at the antimeridian.
        double lo = ic.longitude_rad.lower, hi = ic.longitude_rad.upper;
        if (std::isfinite(lo) && std::isfinite(hi) && lo > hi) hi += 2.0 * constants::pi;
        Constraint c = ground_row(this, longitude, RowReads::event, ev, lo, hi, fmt::format("IIP longitude of {} [rad]", ic.object));
        c.centre_rad = std::isfinite(lo) && std::isfinite(hi) ? 0.5 * (lo + hi) : std::isfinite(lo) ? lo : hi;
        rows.push_back(c);
      }
    }
  }

  template <class T>
  T value_of(const Constraint& c, const EvalContext<T>& ctx) const {
    const auto& p = ctx.iip(c.index);
    if (!p) return T(10.0);  // no impact (the object would orbit): far outside any bound, the row reads violated
    if (c.kind == latitude) return p->latitude_rad;
    using std::atan2; using std::cos; using std::sin;
    const T d = p->longitude_rad - c.centre_rad;
    return c.centre_rad + atan2(sin(d), cos(d));  // within pi of the centre
  }

  double tolerance(const Constraint&, const OrbitTarget&) const override { return kGroundTolerance_rad; }
};

// Signed distance of the IIP at separation to the zone's polygon, >= 0 inside.
class DropZones final : public FamilyOf<DropZones> {
 public:
  std::string_view name() const override { return "drop zones"; }

  void declare(const DeclareContext& ctx, std::vector<Constraint>& rows) const override {
    const auto& zones = ctx.spec.safety.drop_zones;
    for (std::size_t z = 0; z < zones.size(); ++z) {
      Constraint c = ground_row(this, 0, RowReads::event, event_of(ctx, zones[z].object), 0.0, kInf,
                                fmt::format("IIP inside the drop zone of {} [rad]", zones[z].object));
      c.component = int(z);
      rows.push_back(c);
    }
  }

  template <class T>
  T value_of(const Constraint& c, const EvalContext<T>& ctx) const {
    const auto& p = ctx.iip(c.index);
    return p ? safety::zone_margin_rad(*p, ctx.spec.safety.drop_zones[c.component].zone) : T(safety::kNoImpactZoneMargin_rad);
  }

  double tolerance(const Constraint&, const OrbitTarget&) const override { return kGroundTolerance_rad; }
};

// Margin of the instantaneous impact point outside a keep-out zone, at every sample of its phases.
class KeepOutZones final : public FamilyOf<KeepOutZones> {
 public:
  std::string_view name() const override { return "keep-out zones"; }

  void declare(const DeclareContext& ctx, std::vector<Constraint>& rows) const override {
    const auto& zones = ctx.spec.safety.keep_out;
    for (std::size_t z = 0; z < zones.size(); ++z) {
      const std::string group = fmt::format("IIP outside keep-out '{}' [rad]", zones[z].zone.name);
      for (std::size_t i = 0; i < ctx.first.samples.size(); ++i)
        if (safety::applies_to(zones[z], ctx.first.samples[i].phase)) {
          Constraint c = ground_row(this, 0, RowReads::sample, int(i), 0.0, kInf,
                                    fmt::format("IIP outside keep-out '{}' at sample {} [rad]", zones[z].zone.name, i));
          c.group = group;
          c.component = int(z);
          rows.push_back(c);
        }
    }
  }

  template <class T>
  T value_of(const Constraint& c, const EvalContext<T>& ctx) const {
    const auto& s = ctx.flight.samples.at(c.index);
    return safety::corridor_margin_rad(s.r_eci, s.v_eci, s.time_s, ctx.spec.safety.keep_out[c.component], ctx.mission.earth);
  }

  double tolerance(const Constraint&, const OrbitTarget&) const override { return kGroundTolerance_rad; }

  // The smallest margin over the re-flight's dense samples.
  double reflown_value(const Constraint& c, const ReflownContext& ctx) const override {
    const auto& k = ctx.spec.safety.keep_out[c.component];
    double v = std::numeric_limits<double>::infinity();
    for (const auto& s : ctx.reflown.samples)
      if (safety::applies_to(k, s.phase)) v = std::min(v, safety::corridor_margin_rad(s.r_eci, s.v_eci, s.time_s, k, ctx.mission.earth));
    return v;
  }
};

}  // namespace

const ConstraintFamily& impact_boxes() {
  static const ImpactBoxes family;
  return family;
}
const ConstraintFamily& drop_zones() {
  static const DropZones family;
  return family;
}
const ConstraintFamily& keep_out_zones() {
  static const KeepOutZones family;
  return family;
}

}  // namespace liftoff::design
