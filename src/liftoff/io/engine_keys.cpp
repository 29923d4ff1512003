#include "liftoff/io/engine_keys.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "liftoff/atmosphere/atmosphere.hpp"
#include "liftoff/earth/constants.hpp"
#include "liftoff/mission/engine_sizing.hpp"

namespace liftoff::io {

namespace {
// Engine thrust-to-weight W_e = T_vac / (m_engine g0) typical of each type: the median of the
// published engines of the class (docs/models/engine-sizing.md lists them with their sources).
struct PropellantRow {
  const char* name;
  double engine_thrust_to_weight;  // 0: no engine mass model (solids)
};
constexpr PropellantRow propellant_rows[] = {
    {"lox_kerosene", 90.0},           // 8 engines, median 94: F-1 94, RS-27A 94, RD-107A 87, RD-180 77
    {"lox_lh2", 60.0},                // engines of 1 MN and more, median 63: RS-68 52, LE-7A 62, Vulcain 2 66
    {"lox_lh2_upper_stage", 40.0},    // small upper-stage engines, median 39.5: RL10 50, RL10B-2 41, HM7B 38
    {"storable", 90.0},               // pump-fed, median 87: RD-0210 105, 11D49 87, Bell 8096 55
    {"storable_pressure_fed", 35.0},  // pressure-fed upper stages: AJ10-118K 45, Aestus 26
    {"solid", 0.0},                   // the motor case and nozzle are in eps; thrust is a grain design
};
}  // namespace

std::string engine_propellant_types() {
  std::string out;
  for (const PropellantRow& r : propellant_rows) out += (out.empty() ? "" : ", ") + std::string(r.name);
  return out;
}

double engine_mass_per_thrust_kg_N(const std::string& propellant) {
  for (const PropellantRow& r : propellant_rows)
    if (propellant == r.name)
      return r.engine_thrust_to_weight > 0.0 ? 1.0 / (r.engine_thrust_to_weight * constants::g0_m_s2) : 0.0;
  throw std::out_of_range(propellant);
}

void parse_engine_sizing(const YamlReader& rd, const YAML::Node& el, const std::string& path, vehicle::Element& e) {
  if (!rd.has(el, "engine_sizing")) return;
  const YAML::Node n = el["engine_sizing"];
  const std::string p = path + ".engine_sizing";
  rd.require_map(n, p);
  rd.check_keys(n, p, {"thrust_to_weight", "propellant", "engine_mass_per_thrust_kg_kN"});
  vehicle::EngineSizing s;
  s.thrust_to_weight = rd.positive(n, p, "thrust_to_weight");
  if (s.thrust_to_weight < 0.05 || s.thrust_to_weight > 10.0)
    rd.fail(n["thrust_to_weight"], p + ".thrust_to_weight", fmt::format("must lie in [0.05, 10], got {}", s.thrust_to_weight));
  if (rd.has(n, "propellant") == rd.has(n, "engine_mass_per_thrust_kg_kN"))
    rd.fail(n, p, fmt::format("give exactly one of propellant ({}) or engine_mass_per_thrust_kg_kN", engine_propellant_types()));
  if (rd.has(n, "propellant")) {
    s.propellant = rd.string(n, p, "propellant");
    try {
      s.engine_mass_per_thrust_kg_N = engine_mass_per_thrust_kg_N(s.propellant);
    } catch (const std::out_of_range&) {
      rd.fail(n["propellant"], p + ".propellant",
              fmt::format("unknown propellant '{}' ({})", s.propellant, engine_propellant_types()));
    }
  } else {
    s.propellant = "given";
    const double k = rd.non_negative(n, p, "engine_mass_per_thrust_kg_kN");
    if (k > 10.0)
      rd.fail(n["engine_mass_per_thrust_kg_kN"], p + ".engine_mass_per_thrust_kg_kN",
              fmt::format("implausibly large ({} kg/kN: an engine thrust-to-weight below 10)", k));
    s.engine_mass_per_thrust_kg_N = k * 1e-3;
  }
  // The engines must lift themselves: k g0 T/W < 1 (the closed-form sizing divides by 1 - sum).
  if (s.engine_mass_per_thrust_kg_N * constants::g0_m_s2 * s.thrust_to_weight > 0.5)
    rd.fail(n, p, "the engines alone would weigh more than half the ignition mass at this thrust-to-weight");
  e.engine_sizing = s;
  // The file's engine, k T_vac,file, is part of the file's structural mass (counted once,
  // mission/engine_sizing.hpp): it must be lighter than that mass.
  const double engine_kg = mission::file_engine_mass_kg(e);
  if (!(engine_kg < e.structural_mass_kg))
    rd.fail(n, p, fmt::format("the file's engine would weigh {:.4g} kg ({:.3g} kg/kN times {:.4g} kN), not less than the "
                              "structural mass {:.4g} kg that contains it: lower the engine mass per thrust",
                              engine_kg, s.engine_mass_per_thrust_kg_N * 1e3, e.engine.vacuum_thrust_N() / 1e3,
                              e.structural_mass_kg));
}

void parse_sea_level_engine(const YamlReader& rd, const YAML::Node& el, const std::string& path, vehicle::Element& e) {
  const bool thrust = rd.has(el, "thrust_sea_level_kN"), isp = rd.has(el, "isp_sea_level_s");
  if (!thrust && !isp) return;
  if (int(thrust) + int(isp) + int(rd.has(el, "nozzle_exit_area_m2")) > 1)
    rd.fail(el[thrust ? "thrust_sea_level_kN" : "isp_sea_level_s"], path + (thrust ? ".thrust_sea_level_kN" : ".isp_sea_level_s"),
            "give at most one of nozzle_exit_area_m2, thrust_sea_level_kN or isp_sea_level_s");
  const char* key = thrust ? "thrust_sea_level_kN" : "isp_sea_level_s";
  const double t_vac = e.engine.vacuum_thrust_N();
  const double t_sl = thrust ? rd.positive(el, path, key) * 1e3
                             : rd.positive(el, path, key) * constants::g0_m_s2 * e.engine.mass_flow_kg_s;
  if (!(t_sl < t_vac))
    rd.fail(el[key], path + "." + key,
            fmt::format("gives a sea-level thrust of {:.6g} kN, not below the vacuum thrust {:.6g} kN", t_sl / 1e3, t_vac / 1e3));
  e.engine.nozzle_exit_area_m2 = (t_vac - t_sl) / atmosphere::us76::p_sea_level_Pa;
  if (e.engine.nozzle_exit_area_m2 > 1e3) rd.fail(el[key], path + "." + key, "implies a nozzle exit area above 1e3 m^2");
}

namespace {

// The engine_sizing node of element e (stages first, then boosters, as the vehicle lists them).
YAML::Node sizing_node(const YAML::Node& vehicle, const Mission& m, std::size_t e, std::string& key) {
  for (const char* list : {"stages", "boosters"}) {
    if (!vehicle[list]) continue;
    for (std::size_t i = 0; i < vehicle[list].size(); ++i)
      if (vehicle[list][i]["name"] && vehicle[list][i]["name"].as<std::string>() == m.vehicle.elements[e].name) {
        key = fmt::format("vehicle.{}[{}].engine_sizing", list, i);
        return vehicle[list][i]["engine_sizing"];
      }
  }
  key = "vehicle";
  return vehicle;
}

// Per group of elements igniting together (size_engines' closed form): the engines must lift
// themselves together (sum of k g0 T/W < 1, with margin), and a lift-off whose thrust is all sized
// must have a total thrust-to-weight above 1, or the vehicle cannot leave the pad.
void check_sized_groups(const YamlReader& rd, const YAML::Node& root, const Mission& m) {
  const auto& v = m.vehicle;
  const std::vector<int> ign = mission::ignition_phases(v, m.phases);
  for (std::size_t p = 0; p < m.phases.size(); ++p) {
    double sum_ab = 0.0, sum_tw = 0.0;
    bool all_sized = true;
    long first = -1;
    for (std::size_t e = 0; e < v.elements.size(); ++e) {
      if (ign[e] != int(p)) continue;
      const auto& el = v.elements[e];
      if (!el.engine_sizing) {
        all_sized = false;
        continue;
      }
      if (first < 0) first = long(e);
      const double tv = el.engine.vacuum_thrust_N();
      const double pressure = p == 0 ? atmosphere::us76::p_sea_level_Pa : 0.0;  // conservative on the pad
      const double f_ref = el.count * (tv - el.engine.nozzle_exit_area_m2 * pressure);
      sum_ab += f_ref > 0.0 ? el.count * el.engine_sizing->engine_mass_per_thrust_kg_N * tv *
                                  el.engine_sizing->thrust_to_weight * constants::g0_m_s2 / f_ref
                            : 1.0;
      sum_tw += el.engine_sizing->thrust_to_weight;
    }
    if (first < 0) continue;
    std::string key;
    const YAML::Node at = sizing_node(root["vehicle"], m, std::size_t(first), key);
    if (sum_ab > 0.9)
      rd.fail(at, key, fmt::format("the engines sized to ignite together in phase '{}' would weigh {:.0f} % of their "
                                   "ignition mass: lower thrust_to_weight or the engine mass per thrust",
                                   m.phases[p].name, 100.0 * sum_ab));
    if (p == 0 && all_sized && sum_tw <= 1.0)
      rd.fail(at["thrust_to_weight"] ? at["thrust_to_weight"] : at, key + ".thrust_to_weight", fmt::format("the engines burning at lift-off are sized to a total thrust-to-weight of {:.3g}, "
                                   "not above 1: the vehicle cannot leave the pad", sum_tw));
  }
}

}  // namespace

void check_engine_sizing(const YamlReader& rd, const YAML::Node& root, const Mission& m) {
  const std::string why = mission::engine_sizing_problem(m.vehicle, m.phases);
  if (why.empty()) {
    check_sized_groups(rd, root, m);
    return;
  }
  const YAML::Node v = root["vehicle"];
  for (const char* list : {"stages", "boosters"}) {
    if (!v[list]) continue;
    for (std::size_t i = 0; i < v[list].size(); ++i)
      if (v[list][i]["engine_sizing"] && why.rfind(v[list][i]["name"].as<std::string>() + " ", 0) == 0)
        rd.fail(v[list][i]["engine_sizing"], fmt::format("vehicle.{}[{}].engine_sizing", list, i),
                "not defined here: " + why);
  }
  rd.fail(v, "vehicle", "engine sizing not defined: " + why);
}

}  // namespace liftoff::io
