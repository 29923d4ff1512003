// Multiple shooting: the end state of segment k-1 minus the start state of segment k (a
// variable), per component, scaled like the orbit rows. The start state does not go through
// the flight: its column is the row's linear term.
#include <fmt/format.h>

#include "liftoff/design/constraints/family.hpp"

namespace liftoff::design {
namespace {

class ContinuityDefects final : public FamilyOf<ContinuityDefects> {
 public:
  std::string_view name() const override { return "continuity defects"; }

  void declare(const DeclareContext& ctx, std::vector<Constraint>& rows) const override {
    for (int k = 1; k < ctx.num_segments; ++k)
      for (int comp = 0; comp < 6; ++comp) {
        Constraint c;
        c.family = this;
        c.index = k;
        c.scale = ctx.start_scales[comp];
        c.lower = c.upper = 0.0;
        c.name = fmt::format("continuity {} {} at segment {} [{}]", comp < 3 ? "r" : "v", "xyz"[comp % 3], k, comp < 3 ? "m" : "m/s");
        c.group = comp < 3 ? "continuity defect, position [m]" : "continuity defect, velocity [m/s]";
        c.component = comp;
        c.reads = RowReads::segment;
        c.at = k - 1;
        c.linear_variable = ctx.first_state_var + 6 * (k - 1) + comp;
        c.linear_coefficient = -(ctx.variables[c.linear_variable].scale / c.scale);
        rows.push_back(c);
      }
  }

  template <class T>
  T value_of(const Constraint& c, const EvalContext<T>& ctx) const {
    const auto& sg = ctx.flight.segments;
    if (std::size_t(c.index) > sg.end_r_eci.size()) return T(0.0);  // a continuous flight has no defects
    const T end = c.component < 3 ? sg.end_r_eci[c.index - 1](c.component) : sg.end_v_eci[c.index - 1](c.component - 3);
    return end - ctx.starts[c.index](c.component);
  }

  bool priced() const override { return false; }  // the transcription's, not a bound the user set
};

}  // namespace

const ConstraintFamily& continuity_defects() {
  static const ContinuityDefects family;
  return family;
}

}  // namespace liftoff::design
