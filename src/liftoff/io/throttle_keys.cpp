#include "liftoff/io/throttle_keys.hpp"

#include <fmt/format.h>

#include <cmath>

#include "liftoff/flight/throttle.hpp"
#include "liftoff/io/input_limits.hpp"

namespace liftoff::io {
namespace {

constexpr double kMinThrottle = 0.05;  // deeper throttling makes burn-out times run away
constexpr double kMaxThrottle = 1.2;   // a little above the rated thrust (some engines run above their rated level)

}  // namespace

void parse_throttle_range(const YamlReader& rd, const YAML::Node& el, const std::string& path, vehicle::Element& e) {
  if (!rd.has(el, "throttle")) return;
  const YAML::Node n = el["throttle"];
  const std::string p = path + ".throttle";
  const bool solid = e.thrust_profile || (e.engine_sizing && e.engine_sizing->propellant == "solid");
  if (solid)
    rd.fail(n, p, fmt::format("a solid motor cannot throttle ('{}' has {}): its thrust follows its grain, as its "
                              "thrust_profile gives it (docs/models/thrust-profile.md)",
                              e.name, e.thrust_profile ? "a thrust_profile" : "engine_sizing propellant solid"));
  rd.require_map(n, p);
  rd.check_keys(n, p, {"min", "max"});
  vehicle::ThrottleRange r;
  if (!rd.has(n, "min")) rd.fail(n, p + ".min", "missing (required): the lowest fraction of the rated thrust");
  r.min = rd.number(n, p, "min");
  r.max = rd.has(n, "max") ? rd.number(n, p, "max") : 1.0;
  if (r.min < kMinThrottle || r.min > kMaxThrottle)
    rd.fail(n["min"], p + ".min", fmt::format("must lie in [{}, {}], got {}", kMinThrottle, kMaxThrottle, r.min));
  if (r.max < kMinThrottle || r.max > kMaxThrottle)
    rd.fail(n["max"], p + ".max", fmt::format("must lie in [{}, {}], got {}", kMinThrottle, kMaxThrottle, r.max));
  if (r.min > r.max) rd.fail(n["min"], p + ".min", fmt::format("is above max ({} > {})", r.min, r.max));
  e.throttle = r;
}

void parse_phase_throttle(const YamlReader& rd, const YAML::Node& n, const std::string& path, mission::Phase& ph) {
  if (!rd.has(n, "throttle")) return;
  const YAML::Node t = n["throttle"];
  const std::string p = path + ".throttle";
  rd.require_map(t, p);
  rd.check_keys(t, p, {"relative_thrust"});
  if (!rd.has(t, "relative_thrust")) rd.fail(t, p + ".relative_thrust", "missing (required): the throttle nodes");
  rd.require_sequence(t["relative_thrust"], p + ".relative_thrust", std::size_t(limits::max_nodes_per_phase));
  ph.throttle.nodes = rd.numbers(t, p, "relative_thrust");
  if (ph.throttle.nodes.empty()) rd.fail(t["relative_thrust"], p + ".relative_thrust", "must list at least one node");
}

void check_throttle(const YamlReader& rd, const YAML::Node& root, const Mission& m) {
  for (std::size_t p = 0; p < m.phases.size(); ++p) {
    const auto& ph = m.phases[p];
    if (!ph.throttle.given()) continue;
    const YAML::Node t = root["flight"][p]["throttle"];
    const std::string key = fmt::format("flight[{}].throttle.relative_thrust", p);
    bool any = false;
    for (int e : ph.burning) any = any || m.vehicle.elements[e].throttle.has_value();
    if (!any)
      rd.fail(t, fmt::format("flight[{}].throttle", p),
              ph.burning.empty() ? "a coast phase has nothing to throttle"
                                 : fmt::format("no element burning in this phase can throttle (give '{}' a throttle: "
                                               "{{min, max}} range; solids cannot throttle)",
                                               m.vehicle.elements[ph.burning.front()].name));
    const vehicle::ThrottleRange r = flight::phase_throttle_range(m, ph);
    if (r.min > r.max)
      rd.fail(t, fmt::format("flight[{}].throttle", p),
              fmt::format("the throttle ranges of the burning elements do not overlap ({} > {})", r.min, r.max));
    for (std::size_t j = 0; j < ph.throttle.nodes.size(); ++j) {
      const double k = ph.throttle.nodes[j];
      if (!(k >= r.min && k <= r.max))
        rd.fail(t["relative_thrust"][j], fmt::format("{}[{}]", key, j),
                fmt::format("{} lies outside the throttle range [{}, {}] of the burning elements", k, r.min, r.max));
    }
  }
}

}  // namespace liftoff::io
