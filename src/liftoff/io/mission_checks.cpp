#include "liftoff/io/mission_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "liftoff/flight/throttle.hpp"
#include "liftoff/io/input_limits.hpp"

namespace liftoff::io {
namespace {

using mission::DurationKind;

std::string phase_key(std::size_t p) { return fmt::format("flight[{}]", p); }

// Full-thrust seconds per second of phase of element e: its mean throttle (docs/models/throttle.md).
double thrust_share(const Mission& m, const mission::Phase& ph, int e) {
  return flight::throttles(m, ph, e) ? flight::throttle_mean(ph.throttle.nodes) : 1.0;
}

// The node that states a phase's duration, for the line of a message.
YAML::Node duration_node(const YAML::Node& ph) {
  for (const char* k : {"duration_s", "free_duration_s", "until"})
    if (ph[k]) return ph[k];
  return ph;
}

std::string duration_key(const YAML::Node& ph, std::size_t p) {
  for (const char* k : {"duration_s", "free_duration_s", "until"})
    if (ph[k]) return phase_key(p) + "." + k;
  return phase_key(p);
}

// Every element burns, none after its burn-out, fixed burns fit in the propellant.
void check_burns(const YamlReader& rd, const YAML::Node& root, const Mission& m) {
  const YAML::Node seq = root["flight"];
  const auto& els = m.vehicle.elements;
  std::vector<double> used_s(els.size(), 0.0);   // burn time spent in fixed / free phases
  std::vector<int> burnout_phase(els.size(), -1);
  std::vector<bool> burns(els.size(), false);
  for (std::size_t p = 0; p < m.phases.size(); ++p) {
    const auto& ph = m.phases[p];
    for (std::size_t i = 0; i < ph.burning.size(); ++i) {
      const int e = ph.burning[i];
      burns[e] = true;
      if (burnout_phase[e] >= 0)
        rd.fail(seq[p]["burn"][i], fmt::format("{}.burn[{}]", phase_key(p), i),
                fmt::format("'{}' has no propellant left: it burned out at the end of {} ('{}')", els[e].name,
                            phase_key(burnout_phase[e]), m.phases[burnout_phase[e]].name));
      const double available_s = els[e].burn_time_s(els[e].structural_mass_kg);
      if (ph.duration_kind == DurationKind::burnout) {
        if (ph.burnout_element == e && used_s[e] >= available_s)
          rd.fail(seq[p]["until"], phase_key(p) + ".until",
                  fmt::format("'{}' has no propellant left for this phase: the phases before burn it for {:.6g} s, its "
                              "propellant lasts {:.6g} s",
                              els[e].name, used_s[e], available_s));
        continue;
      }
      used_s[e] += ph.duration_s * thrust_share(m, ph, e);
      if (used_s[e] > available_s * (1.0 + 1e-9))
        rd.fail(duration_node(seq[p]), duration_key(seq[p], p),
                fmt::format("'{}' would burn {:.6g} s in all by the end of this phase, but its propellant lasts {:.6g} s "
                            "(at the given masses)",
                            els[e].name, used_s[e], available_s));
    }
    if (ph.duration_kind == DurationKind::burnout) burnout_phase[ph.burnout_element] = static_cast<int>(p);
  }
  for (std::size_t e = 0; e < els.size(); ++e)
    if (!burns[e]) {
      const bool booster = els[e].kind == vehicle::ElementKind::booster;
      std::size_t idx = e;
      if (booster)
        idx = e - static_cast<std::size_t>(std::count_if(els.begin(), els.end(), [](const auto& x) {
                return x.kind == vehicle::ElementKind::stage;
              }));
      const YAML::Node at = root["vehicle"][booster ? "boosters" : "stages"][idx];
      rd.fail(at, fmt::format("vehicle.{}[{}]", booster ? "boosters" : "stages", idx),
              fmt::format("'{}' never burns in the flight sequence", els[e].name));
    }
}

// Serial stages leave from the bottom: a stage drops only after every stage below it.
void check_separations(const YamlReader& rd, const YAML::Node& root, const Mission& m) {
  const auto& els = m.vehicle.elements;
  std::vector<bool> gone(els.size(), false);
  for (std::size_t p = 0; p < m.phases.size(); ++p) {
    const auto& evs = m.phases[p].events;
    for (std::size_t i = 0; i < evs.size(); ++i) {
      if (evs[i].kind != mission::EventKind::separate) continue;
      const int e = evs[i].element;
      if (els[e].kind == vehicle::ElementKind::stage)
        for (int below = 0; below < e; ++below)
          if (els[below].kind == vehicle::ElementKind::stage && !gone[below])
            rd.fail(root["flight"][p]["events"][i], fmt::format("{}.events[{}]", phase_key(p), i),
                    fmt::format("'{}' cannot be separated while '{}' below it is still attached (separate '{}' first)",
                                els[e].name, els[below].name, els[below].name));
      gone[e] = true;
    }
  }
}

// Each impact bound needs its object dropped at some event (the IIP is taken there).
void check_impacts(const YamlReader& rd, const YAML::Node& root, const MissionFile& m) {
  const auto& impacts = m.problem.impacts;
  for (std::size_t k = 0; k < impacts.size(); ++k) {
    bool dropped = false;
    for (const auto& ph : m.phases)
      for (const auto& ev : ph.events)
        dropped = dropped || (ev.kind == mission::EventKind::separate ? m.vehicle.elements[ev.element].name == impacts[k].object
                                                                     : m.vehicle.fairing && m.vehicle.fairing->name == impacts[k].object);
    if (!dropped)
      rd.fail(root["optimize"]["impact_points"][k]["object"], fmt::format("optimize.impact_points[{}].object", k),
              fmt::format("'{}' is never separated or jettisoned, so it has no impact point", impacts[k].object));
  }
}

// An estimate of the fixed RK4 steps of one flight (burn-out phases at the given masses).
void check_step_budget(const YamlReader& rd, const YAML::Node& root, const Mission& m) {
  const auto& els = m.vehicle.elements;
  std::vector<double> used_s(els.size(), 0.0);
  bool first_attached = true;
  double total = 0.0;
  for (std::size_t p = 0; p < m.phases.size(); ++p) {
    const auto& ph = m.phases[p];
    double duration = ph.duration_s;
    if (ph.duration_kind == DurationKind::burnout) {
      const auto& el = els[ph.burnout_element];
      duration = std::max(0.0, el.burn_time_s(el.structural_mass_kg) - used_s[ph.burnout_element]) /
                 thrust_share(m, ph, ph.burnout_element);
    }
    for (int e : ph.burning) used_s[e] += duration * thrust_share(m, ph, e);
    const double step = first_attached ? m.integration.max_step_atmosphere_s : m.integration.max_step_vacuum_s;
    total += ph.steps > 0 ? ph.steps : std::ceil(duration / step);
    if (total > limits::max_total_steps)
      rd.fail(root["flight"][p], phase_key(p),
              fmt::format("the flight would take more than {:.0f} integration steps by the end of this phase; "
                          "use larger steps or shorter phases (limits: docs/reliability.md)",
                          limits::max_total_steps));
    for (const auto& ev : ph.events)
      if (ev.kind == mission::EventKind::separate && ev.element == 0) first_attached = false;
  }
}

// Orbit sizes a launch vehicle's insertion can mean (limits in input_limits.hpp, docs/mission-file.md):
// the insertion altitude up to beyond GEO, apogee and semi-major axis up to beyond the Moon and inside
// the Earth's Hill sphere (1.5e6 km), where a two-body orbit about the Earth still means something.
void check_orbit_range(const YamlReader& rd, const YAML::Node& root, const MissionFile& m) {
  const auto& o = m.problem.orbit;
  const YAML::Node n = root["optimize"] ? root["optimize"]["target_orbit"] : YAML::Node();
  auto check = [&](const std::optional<double>& x_m, const char* key, double max_km, const char* why) {
    if (x_m && *x_m > max_km * 1e3)
      rd.fail(n[key], fmt::format("optimize.target_orbit.{}", key),
              fmt::format("{:g} km is beyond {:g} km, {} (limits: docs/mission-file.md)", *x_m / 1e3, max_km, why));
  };
  check(o.altitude_m, "altitude_km", limits::max_insertion_altitude_km, "higher than any launch vehicle's insertion");
  check(o.perigee_altitude_m, "perigee_altitude_km", limits::max_orbit_altitude_km, "outside the Earth's sphere of influence");
  check(o.apogee_altitude_m, "apogee_altitude_km", limits::max_orbit_altitude_km, "outside the Earth's sphere of influence");
  check(o.semi_major_axis_m, "semi_major_axis_km", limits::max_orbit_altitude_km, "outside the Earth's sphere of influence");
}

}  // namespace

void check_separation_order(const YamlReader& rd, const YAML::Node& root, const Mission& m) {
  check_separations(rd, root, m);
}

void check_mission(const YamlReader& rd, const YAML::Node& root, const MissionFile& m) {
  check_burns(rd, root, m);
  check_impacts(rd, root, m);
  check_step_budget(rd, root, m);
  check_orbit_range(rd, root, m);
}

}  // namespace liftoff::io
