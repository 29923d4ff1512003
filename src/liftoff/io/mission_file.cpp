#include "liftoff/io/mission_file.hpp"

#include <fmt/format.h>

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "liftoff/design/initial_guess.hpp"
#include "liftoff/design/plane_change_reach.hpp"
#include "liftoff/design/phrasing.hpp"
#include "liftoff/io/auto_sequence.hpp"
#include "liftoff/io/engine_keys.hpp"
#include "liftoff/io/thrust_profile_keys.hpp"
#include "liftoff/io/throttle_keys.hpp"
#include "liftoff/io/input_limits.hpp"
#include "liftoff/io/side_file.hpp"
#include "liftoff/io/mission_checks.hpp"
#include "liftoff/io/optimize_settings.hpp"
#include "liftoff/io/provenance.hpp"
#include "liftoff/flight/steering/registry.hpp"
#include "liftoff/io/steering_keys.hpp"
#include "liftoff/io/zones_file.hpp"

namespace liftoff::io {
namespace {

constexpr double kDeg = constants::deg;

std::string at_index(const std::string& path, std::size_t i) { return fmt::format("{}[{}]", path, i); }

// A second YAML document ("---" after the first) would be ignored silently: refuse it.
[[noreturn]] void refuse_second_document(const std::string& file, const std::string& text, const YAML::Node& second) {
  int line = second.IsDefined() && second.Mark().line >= 0 ? second.Mark().line + 1 : 0;
  if (line == 0) {  // an empty second document has no mark: find its "---" or "..."
    std::istringstream in(text);
    std::string l;
    bool content = false;
    for (int k = 1; std::getline(in, l); ++k) {
      const bool marker = l.rfind("---", 0) == 0 || l.rfind("...", 0) == 0;
      if (marker && content) { line = k; break; }
      if (!l.empty() && l[0] != '#' && !marker) content = true;
    }
  }
  throw InputError(line > 0 ? fmt::format("{}:{}: (document): a second YAML document; a mission file holds exactly one", file, line)
                            : fmt::format("{}: (document): a second YAML document; a mission file holds exactly one", file));
}

earth::EarthModel parse_earth(const YamlReader& rd, const YAML::Node& n) {
  if (!n) return earth::EarthModel::wgs84();
  rd.check_keys(n, "earth", {"model", "gm_m3_s2", "equatorial_radius_m", "flattening", "rotation_rad_s", "j2"});
  earth::EarthModel e;
  if (rd.has(n, "model")) {
    const std::string model = rd.string(n, "earth", "model");
    if (model == "sphere") e = earth::EarthModel::sphere();
    else if (model != "wgs84") rd.fail(n["model"], "earth.model", fmt::format("unknown model '{}' (use wgs84 or sphere)", model));
  }
  if (rd.has(n, "gm_m3_s2")) e.gm_m3_s2 = rd.positive(n, "earth", "gm_m3_s2");
  if (e.gm_m3_s2 < 1e13 || e.gm_m3_s2 > 1e16) rd.fail(n["gm_m3_s2"], "earth.gm_m3_s2", "implausible (must lie in [1e13, 1e16]; the Earth's is 3.986e14)");
  if (rd.has(n, "equatorial_radius_m")) e.equatorial_radius_m = rd.positive(n, "earth", "equatorial_radius_m");
  if (e.equatorial_radius_m < 1e6 || e.equatorial_radius_m > 1e8)
    rd.fail(n["equatorial_radius_m"], "earth.equatorial_radius_m", "implausible (must lie in [1e6, 1e8] m)");
  if (rd.has(n, "flattening")) {
    e.flattening = rd.non_negative(n, "earth", "flattening");
    if (e.flattening >= 0.1) rd.fail(n["flattening"], "earth.flattening", "must be below 0.1 (the Earth's is 1/298.257)");
  }
  if (rd.has(n, "rotation_rad_s")) e.rotation_rad_s = rd.number(n, "earth", "rotation_rad_s");
  if (std::abs(e.rotation_rad_s) > 1e-2) rd.fail(n["rotation_rad_s"], "earth.rotation_rad_s", "implausible (|rate| > 1e-2 rad/s)");
  if (rd.has(n, "j2")) e.j2 = rd.number(n, "earth", "j2");
  if (std::abs(e.j2) > 0.1) rd.fail(n["j2"], "earth.j2", "implausible (|j2| > 0.1)");
  return e;
}

atmosphere::AtmosphereSettings parse_atmosphere(const YamlReader& rd, const YAML::Node& n) {
  atmosphere::AtmosphereSettings s;
  if (!n) return s;
  rd.check_keys(n, "atmosphere", {"model", "density_sea_level_kg_m3", "scale_height_m", "temperature_K"});
  if (rd.has(n, "model")) s.model = rd.string(n, "atmosphere", "model");
  if (s.model != "us76" && s.model != "exponential" && s.model != "none")
    rd.fail(n["model"], "atmosphere.model", fmt::format("unknown model '{}' (use us76, exponential or none)", s.model));
  if (rd.has(n, "density_sea_level_kg_m3")) s.density_sea_level_kg_m3 = rd.positive(n, "atmosphere", "density_sea_level_kg_m3");
  if (s.density_sea_level_kg_m3 > 1e3) rd.fail(n["density_sea_level_kg_m3"], "atmosphere.density_sea_level_kg_m3", "implausible (> 1e3 kg/m^3)");
  if (rd.has(n, "scale_height_m")) s.scale_height_m = rd.positive(n, "atmosphere", "scale_height_m");
  if (s.scale_height_m < 100.0 || s.scale_height_m > 1e6) rd.fail(n["scale_height_m"], "atmosphere.scale_height_m", "must lie in [100, 1e6] m");
  if (rd.has(n, "temperature_K")) s.temperature_K = rd.positive(n, "atmosphere", "temperature_K");
  if (s.temperature_K > 1e4) rd.fail(n["temperature_K"], "atmosphere.temperature_K", "implausible (> 1e4 K)");
  return s;
}

LaunchSite parse_site(const YamlReader& rd, const YAML::Node& n) {
  if (!n) rd.fail(n, "launch_site", "missing (required)");
  rd.check_keys(n, "launch_site", {"latitude_deg", "longitude_deg", "altitude_m"});
  LaunchSite s;
  const double lat = rd.number(n, "launch_site", "latitude_deg");
  const double lon = rd.number(n, "launch_site", "longitude_deg");
  if (std::abs(lat) > 90.0) rd.fail(n["latitude_deg"], "launch_site.latitude_deg", "must lie in [-90, 90]");
  if (std::abs(lon) > 360.0) rd.fail(n["longitude_deg"], "launch_site.longitude_deg", "must lie in [-360, 360]");
  s.latitude_rad = lat * kDeg;
  s.longitude_rad = lon * kDeg;
  s.altitude_m = rd.has(n, "altitude_m") ? rd.number(n, "launch_site", "altitude_m") : 0.0;
  if (s.altitude_m < -500.0 || s.altitude_m > 20000.0)
    rd.fail(n["altitude_m"], "launch_site.altitude_m", "must lie between -500 and 20000 m");
  return s;
}

vehicle::DragTable parse_drag(const YamlReader& rd, const YAML::Node& el, const std::string& path) {
  if (rd.has(el, "drag_coefficient") && rd.has(el, "drag"))
    rd.fail(el["drag"], path + ".drag", "give either drag_coefficient or drag, not both");
  if (rd.has(el, "drag_coefficient")) {
    const double cd = rd.non_negative(el, path, "drag_coefficient");
    if (cd > 10.0) rd.fail(el["drag_coefficient"], path + ".drag_coefficient", "implausible (> 10)");
    return vehicle::DragTable::constant(cd);
  }
  if (!rd.has(el, "drag")) return vehicle::DragTable::constant(0.0);
  const YAML::Node d = el["drag"];
  const std::string dp = path + ".drag";
  rd.check_keys(d, dp, {"mach", "cd", "scale_to"});
  if (rd.has(d, "mach")) rd.require_sequence(d["mach"], dp + ".mach", limits::max_drag_points);
  vehicle::DragTable t{rd.numbers(d, dp, "mach"), rd.numbers(d, dp, "cd")};
  if (t.mach.empty()) rd.fail(d["mach"], dp + ".mach", "must not be empty");
  if (t.mach.size() != t.cd.size())
    rd.fail(d["cd"], dp + ".cd", fmt::format("has {} values but mach has {}", t.cd.size(), t.mach.size()));
  for (std::size_t i = 0; i < t.mach.size(); ++i) {
    if (t.mach[i] < 0.0) rd.fail(d["mach"][i], at_index(dp + ".mach", i), "Mach numbers must not be negative");
    if (i > 0 && !(t.mach[i] > t.mach[i - 1]))
      rd.fail(d["mach"][i], at_index(dp + ".mach", i), "Mach numbers must be strictly increasing");
    if (t.cd[i] < 0.0 || t.cd[i] > 10.0) rd.fail(d["cd"][i], at_index(dp + ".cd", i), "must lie in [0, 10]");
  }
  if (rd.has(d, "scale_to")) {
    // Map the table's shape linearly onto [min, max] (our assumption for the paper's "0.35 - 1.1").
    const auto range = rd.numbers(d, dp, "scale_to");
    if (range.size() != 2 || !(range[1] > range[0]) || range[0] < 0.0 || range[1] > limits::max_cd)
      rd.fail(d["scale_to"], dp + ".scale_to", fmt::format("must be [min, max] with 0 <= min < max <= {}", limits::max_cd));
    const auto [lo, hi] = std::minmax_element(t.cd.begin(), t.cd.end());
    const double a = *lo, b = *hi;
    if (!(b > a)) rd.fail(d["cd"], dp + ".cd", "a constant table cannot be scaled to a range");
    for (double& c : t.cd) c = range[0] + (c - a) * (range[1] - range[0]) / (b - a);
  }
  return t;
}

vehicle::Element parse_element(const YamlReader& rd, const YAML::Node& el, const std::string& path,
                               vehicle::ElementKind kind) {
  rd.check_keys(el, path, {"name", "count", "exhaust_velocity_m_s", "isp_vacuum_s", "mass_flow_kg_s",
                           "thrust_vacuum_kN", "nozzle_exit_area_m2", "structural_mass_kg",
                           "propellant_mass_kg", "structural_fraction", "reference_area_m2",
                           "drag_coefficient", "drag", "engine_sizing", "thrust_sea_level_kN", "isp_sea_level_s",
                           "thrust_profile", "throttle"});
  vehicle::Element e;
  e.kind = kind;
  e.name = rd.string(el, path, "name");
  if (e.name.empty()) rd.fail(el["name"], path + ".name", "must not be empty");
  if (rd.has(el, "count")) {
    if (kind == vehicle::ElementKind::stage) rd.fail(el["count"], path + ".count", "only boosters have a count");
    e.count = rd.integer(el, path, "count");
    if (e.count < 1 || e.count > 16) rd.fail(el["count"], path + ".count", "must lie in 1..16");
  }
  // Exhaust velocity: directly, or from the vacuum Isp.
  if (rd.has(el, "exhaust_velocity_m_s") == rd.has(el, "isp_vacuum_s"))
    rd.fail(el, path, "give exactly one of exhaust_velocity_m_s or isp_vacuum_s");
  e.engine.exhaust_velocity_m_s = rd.has(el, "exhaust_velocity_m_s")
                                      ? rd.positive(el, path, "exhaust_velocity_m_s")
                                      : rd.positive(el, path, "isp_vacuum_s") * constants::g0_m_s2;
  if (e.engine.exhaust_velocity_m_s < limits::min_exhaust_velocity_m_s)
    rd.fail(el, path + (rd.has(el, "isp_vacuum_s") ? ".isp_vacuum_s" : ".exhaust_velocity_m_s"),
            fmt::format("implausibly small (exhaust velocity below {} m/s)", limits::min_exhaust_velocity_m_s));
  if (e.engine.exhaust_velocity_m_s > 20000.0)
    rd.fail(el, path + ".exhaust_velocity_m_s", "implausible for a chemical rocket (> 20 km/s)");
  if (rd.has(el, "mass_flow_kg_s") == rd.has(el, "thrust_vacuum_kN"))
    rd.fail(el, path, "give exactly one of mass_flow_kg_s or thrust_vacuum_kN");
  e.engine.mass_flow_kg_s = rd.has(el, "mass_flow_kg_s")
                                ? rd.positive(el, path, "mass_flow_kg_s")
                                : rd.positive(el, path, "thrust_vacuum_kN") * 1e3 / e.engine.exhaust_velocity_m_s;
  if (e.engine.mass_flow_kg_s < limits::min_mass_flow_kg_s)
    rd.fail(el[rd.has(el, "mass_flow_kg_s") ? "mass_flow_kg_s" : "thrust_vacuum_kN"],
            path + (rd.has(el, "mass_flow_kg_s") ? ".mass_flow_kg_s" : ".thrust_vacuum_kN"),
            fmt::format("implausibly small (mass flow below {} kg/s)", limits::min_mass_flow_kg_s));
  if (e.engine.mass_flow_kg_s > 1e6)
    rd.fail(el, path + (rd.has(el, "mass_flow_kg_s") ? ".mass_flow_kg_s" : ".thrust_vacuum_kN"), "implausibly large (mass flow > 1e6 kg/s)");
  e.engine.nozzle_exit_area_m2 = rd.has(el, "nozzle_exit_area_m2") ? rd.non_negative(el, path, "nozzle_exit_area_m2") : 0.0;
  if (e.engine.nozzle_exit_area_m2 > 1e3) rd.fail(el["nozzle_exit_area_m2"], path + ".nozzle_exit_area_m2", "implausibly large (> 1e3 m^2)");
  e.structural_mass_kg = rd.positive(el, path, "structural_mass_kg");
  if (e.structural_mass_kg < limits::min_structural_mass_kg)
    rd.fail(el["structural_mass_kg"], path + ".structural_mass_kg", fmt::format("implausibly small (< {} kg)", limits::min_structural_mass_kg));
  if (e.structural_mass_kg > 1e8) rd.fail(el["structural_mass_kg"], path + ".structural_mass_kg", "implausibly large (> 1e8 kg)");
  if (rd.has(el, "propellant_mass_kg") == rd.has(el, "structural_fraction"))
    rd.fail(el, path, "give exactly one of propellant_mass_kg or structural_fraction");
  if (rd.has(el, "propellant_mass_kg")) {
    const double mp = rd.positive(el, path, "propellant_mass_kg");
    if (mp > 1e9) rd.fail(el["propellant_mass_kg"], path + ".propellant_mass_kg", "implausibly large (> 1e9 kg)");
    e.structural_fraction = e.structural_mass_kg / (e.structural_mass_kg + mp);
  } else {
    e.structural_fraction = rd.number(el, path, "structural_fraction");
    if (!(e.structural_fraction > 0.0 && e.structural_fraction < 1.0))
      rd.fail(el["structural_fraction"], path + ".structural_fraction", fmt::format("must lie in (0, 1), got {}", e.structural_fraction));
  }
  if (e.structural_fraction < limits::min_structural_fraction || e.structural_fraction > limits::max_structural_fraction) {
    const char* key = rd.has(el, "structural_fraction") ? "structural_fraction" : "propellant_mass_kg";
    rd.fail(el[key], path + "." + key,
            fmt::format("gives a structural fraction of {:.3g}, outside the plausible [{}, {}]", e.structural_fraction,
                        limits::min_structural_fraction, limits::max_structural_fraction));
  }
  const double burn_s = e.burn_time_s(e.structural_mass_kg);
  if (burn_s > limits::max_burn_time_s)
    rd.fail(el[rd.has(el, "mass_flow_kg_s") ? "mass_flow_kg_s" : "thrust_vacuum_kN"],
            path + (rd.has(el, "mass_flow_kg_s") ? ".mass_flow_kg_s" : ".thrust_vacuum_kN"),
            fmt::format("the propellant would last {:.3g} s; at most {} s is plausible for a chemical stage", burn_s,
                        limits::max_burn_time_s));
  // A booster group's drag adds to the stack's (docs/models/booster-drag.md): a drag without the
  // area it acts on would be silently void. (An area without a drag takes the core's: parse_vehicle.)
  if (kind == vehicle::ElementKind::booster && !rd.has(el, "reference_area_m2") &&
      (rd.has(el, "drag_coefficient") || rd.has(el, "drag"))) {
    const char* key = rd.has(el, "drag") ? "drag" : "drag_coefficient";
    rd.fail(el[key], path + "." + key, "needs reference_area_m2 with it (per booster: the drag is count * S * Cd)");
  }
  e.reference_area_m2 = rd.has(el, "reference_area_m2") ? rd.non_negative(el, path, "reference_area_m2") : 0.0;
  if (e.reference_area_m2 > 1e4) rd.fail(el["reference_area_m2"], path + ".reference_area_m2", "implausibly large (> 1e4 m^2)");
  e.drag = parse_drag(rd, el, path);
  parse_sea_level_engine(rd, el, path, e);  // issue 11 (io/engine_keys.cpp)
  parse_engine_sizing(rd, el, path, e);
  parse_thrust_profile(rd, el, path, e);  // issue 11 (io/thrust_profile_keys.cpp)
  parse_throttle_range(rd, el, path, e);  // issue 11 (io/throttle_keys.cpp)
  return e;
}

vehicle::Vehicle parse_vehicle(const YamlReader& rd, const YAML::Node& n) {
  if (!n) rd.fail(n, "vehicle", "missing (required)");
  rd.check_keys(n, "vehicle", {"payload_mass_kg", "fairing", "stages", "boosters"});
  vehicle::Vehicle v;
  v.payload_mass_kg = rd.positive(n, "vehicle", "payload_mass_kg");
  if (v.payload_mass_kg < limits::min_structural_mass_kg)
    rd.fail(n["payload_mass_kg"], "vehicle.payload_mass_kg", fmt::format("implausibly small (< {} kg)", limits::min_structural_mass_kg));
  if (v.payload_mass_kg > 1e8) rd.fail(n["payload_mass_kg"], "vehicle.payload_mass_kg", "implausibly large (> 1e8 kg)");
  if (rd.has(n, "fairing")) {
    const YAML::Node f = n["fairing"];
    rd.check_keys(f, "vehicle.fairing", {"name", "mass_kg"});
    vehicle::Fairing fr;
    if (rd.has(f, "name")) fr.name = rd.string(f, "vehicle.fairing", "name");
    fr.mass_kg = rd.positive(f, "vehicle.fairing", "mass_kg");
    if (fr.name.empty()) rd.fail(f["name"], "vehicle.fairing.name", "must not be empty");
    if (fr.mass_kg < limits::min_structural_mass_kg)
      rd.fail(f["mass_kg"], "vehicle.fairing.mass_kg", fmt::format("implausibly small (< {} kg)", limits::min_structural_mass_kg));
    if (fr.mass_kg > 1e8) rd.fail(f["mass_kg"], "vehicle.fairing.mass_kg", "implausibly large (> 1e8 kg)");
    v.fairing = fr;
  }
  if (!rd.has(n, "stages")) rd.fail(n, "vehicle.stages", "missing (required)");
  rd.require_sequence(n["stages"], "vehicle.stages", limits::max_elements);
  if (n["stages"].size() == 0) rd.fail(n["stages"], "vehicle.stages", "must list at least one stage");
  for (std::size_t i = 0; i < n["stages"].size(); ++i)
    v.elements.push_back(parse_element(rd, n["stages"][i], at_index("vehicle.stages", i), vehicle::ElementKind::stage));
  if (rd.has(n, "boosters")) {
    rd.require_sequence(n["boosters"], "vehicle.boosters", limits::max_elements);
    if (n["stages"].size() + n["boosters"].size() > limits::max_elements)
      rd.fail(n["boosters"], "vehicle.boosters", fmt::format("more than {} stages and booster groups in all", limits::max_elements));
    for (std::size_t i = 0; i < n["boosters"].size(); ++i) {
      const YAML::Node b = n["boosters"][i];
      v.elements.push_back(parse_element(rd, b, at_index("vehicle.boosters", i), vehicle::ElementKind::booster));
      // An area without a drag of its own: the first stage's (the core's) C_D table on it.
      if (rd.has(b, "reference_area_m2") && !rd.has(b, "drag_coefficient") && !rd.has(b, "drag"))
        v.elements.back().drag = v.elements.front().drag;
    }
  }
  for (std::size_t i = 0; i < v.elements.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j)
      if (v.elements[i].name == v.elements[j].name)
        rd.fail(n, "vehicle", fmt::format("the name '{}' is used twice", v.elements[i].name));
    if (v.fairing && v.fairing->name == v.elements[i].name)
      rd.fail(n["fairing"], "vehicle.fairing.name", fmt::format("the name '{}' is used twice (a stage or booster has it too)", v.elements[i].name));
  }
  return v;
}

int element_ref(const YamlReader& rd, const vehicle::Vehicle& v, const YAML::Node& at,
                const std::string& key, const std::string& name) {
  const int e = v.find(name);
  if (e < 0) {
    std::string known;
    for (const auto& el : v.elements) known += (known.empty() ? "" : ", ") + el.name;
    rd.fail(at, key, fmt::format("'{}' is not a stage or booster of the vehicle (known: {})", name, known));
  }
  return e;
}

mission::Phase parse_phase(const YamlReader& rd, const YAML::Node& n, const std::string& path,
                          const vehicle::Vehicle& v) {
  rd.check_keys(n, path, {"phase", "burn", "duration_s", "until", "free_duration_s", "steering", "events", "steps", "throttle"});
  mission::Phase ph;
  ph.name = rd.string(n, path, "phase");
  if (rd.has(n, "burn")) {
    const YAML::Node b = n["burn"];
    rd.require_sequence(b, path + ".burn", limits::max_elements);
    for (std::size_t i = 0; i < b.size(); ++i) {
      if (!b[i].IsScalar()) rd.fail(b[i], at_index(path + ".burn", i), "must be an element name");
      const int e = element_ref(rd, v, b[i], at_index(path + ".burn", i), b[i].Scalar());
      if (std::find(ph.burning.begin(), ph.burning.end(), e) != ph.burning.end())
        rd.fail(b[i], at_index(path + ".burn", i), fmt::format("'{}' is listed twice in one burn", b[i].Scalar()));
      ph.burning.push_back(e);
    }
  }
  const int kinds = int(rd.has(n, "duration_s")) + int(rd.has(n, "until")) + int(rd.has(n, "free_duration_s"));
  if (kinds != 1) rd.fail(n, path, "give exactly one of duration_s, until (burnout), or free_duration_s");
  if (rd.has(n, "duration_s")) {
    ph.duration_kind = mission::DurationKind::fixed;
    ph.duration_s = rd.positive(n, path, "duration_s");
  } else if (rd.has(n, "free_duration_s")) {
    ph.duration_kind = mission::DurationKind::free;
    ph.duration_s = rd.positive(n, path, "free_duration_s");
  } else {
    const std::string u = rd.string(n, path, "until");
    ph.duration_kind = mission::DurationKind::burnout;
    if (u == "burnout") {
      if (ph.burning.empty()) rd.fail(n["until"], path + ".until", "a coast phase cannot end at burnout");
      ph.burnout_element = ph.burning.front();
    } else if (u.rfind("burnout ", 0) == 0) {
      ph.burnout_element = element_ref(rd, v, n["until"], path + ".until", u.substr(8));
      if (std::find(ph.burning.begin(), ph.burning.end(), ph.burnout_element) == ph.burning.end())
        rd.fail(n["until"], path + ".until", fmt::format("'{}' does not burn in this phase", u.substr(8)));
    } else {
      rd.fail(n["until"], path + ".until", fmt::format("must be 'burnout' or 'burnout NAME', got '{}'", u));
    }
  }
  if (ph.duration_s > limits::max_phase_duration_s)
    rd.fail(n[rd.has(n, "duration_s") ? "duration_s" : rd.has(n, "free_duration_s") ? "free_duration_s" : "until"],
            path + (rd.has(n, "duration_s") ? ".duration_s" : ".free_duration_s"),
            fmt::format("implausibly long phase (> {} s)", limits::max_phase_duration_s));
  if (!n["steering"]) rd.fail(n, path + ".steering", "missing (required): " + steering_forms());
  ph.steering = parse_steering(rd, n["steering"], path + ".steering");
  parse_phase_throttle(rd, n, path, ph);  // issue 11 (io/throttle_keys.cpp)
  if (rd.has(n, "steps")) {
    ph.steps = rd.integer(n, path, "steps");
    if (ph.steps < 1 || ph.steps > limits::max_steps_per_phase)
      rd.fail(n["steps"], path + ".steps", fmt::format("must lie in 1..{}", limits::max_steps_per_phase));
  }
  if (rd.has(n, "events")) {
    const YAML::Node evs = n["events"];
    rd.require_sequence(evs, path + ".events", limits::max_elements + 1);
    for (std::size_t i = 0; i < evs.size(); ++i) {
      const std::string key = at_index(path + ".events", i);
      if (!evs[i].IsScalar()) rd.fail(evs[i], key, "must be 'separate NAME' or 'jettison FAIRING'");
      const std::string s = evs[i].Scalar();
      mission::Event ev;
      if (s.rfind("separate ", 0) == 0) {
        ev.kind = mission::EventKind::separate;
        ev.element = element_ref(rd, v, evs[i], key, s.substr(9));
      } else if (s.rfind("jettison ", 0) == 0) {
        ev.kind = mission::EventKind::jettison_fairing;
        if (!v.fairing) rd.fail(evs[i], key, "the vehicle has no fairing to jettison");
        if (s.substr(9) != v.fairing->name)
          rd.fail(evs[i], key, fmt::format("the fairing is called '{}', not '{}'", v.fairing->name, s.substr(9)));
      } else {
        rd.fail(evs[i], key, fmt::format("unknown event '{}' (use 'separate NAME' or 'jettison FAIRING')", s));
      }
      ph.events.push_back(ev);
    }
  }
  return ph;
}

// Cross-phase rules: nothing burns or drops after it has been dropped, each thing drops once.
void check_sequence(const YamlReader& rd, const YAML::Node& seq, const Mission& m) {
  std::vector<bool> gone(m.vehicle.elements.size(), false);
  bool fairing_gone = false;
  for (std::size_t p = 0; p < m.phases.size(); ++p) {
    const auto& ph = m.phases[p];
    const std::string path = at_index("flight", p);
    for (int e : ph.burning)
      if (gone[e]) rd.fail(seq[p]["burn"], path + ".burn", fmt::format("'{}' was separated earlier", m.vehicle.elements[e].name));
    for (const auto& ev : ph.events) {
      if (ev.kind == mission::EventKind::separate) {
        if (gone[ev.element]) rd.fail(seq[p]["events"], path + ".events", fmt::format("'{}' is separated twice", m.vehicle.elements[ev.element].name));
        gone[ev.element] = true;
      } else {
        if (fairing_gone) rd.fail(seq[p]["events"], path + ".events", "the fairing is jettisoned twice");
        fairing_gone = true;
      }
    }
  }
}

design::ImpactConstraint parse_impact(const YamlReader& rd, const YAML::Node& n, const std::string& path,
                                      const Mission& m) {
  rd.check_keys(n, path, {"object", "latitude_deg", "longitude_deg", "zone"});
  design::ImpactConstraint c;
  c.object = rd.string(n, path, "object");
  const bool is_fairing = m.vehicle.fairing && m.vehicle.fairing->name == c.object;
  if (!is_fairing) element_ref(rd, m.vehicle, n["object"], path + ".object", c.object);
  auto bound = [&](const char* key, design::Bound& b, double limit) {
    if (!rd.has(n, key)) return;
    const YAML::Node bn = n[key];
    const std::string bp = path + "." + key;
    rd.check_keys(bn, bp, {"min", "max"});
    if (rd.has(bn, "min")) b.lower = rd.number(bn, bp, "min") * kDeg;
    if (rd.has(bn, "max")) b.upper = rd.number(bn, bp, "max") * kDeg;
    if (!b.is_set()) rd.fail(bn, bp, "give min, max or both");
    // A longitude box may cross the antimeridian: min > max (e.g. min 170, max -170) means the
    // box from min eastward through 180 deg to max. The evaluator compares wrapped longitudes.
    const bool wraps = limit > constants::pi && std::isfinite(b.lower) && std::isfinite(b.upper) &&
                       b.lower > b.upper && b.lower <= constants::pi && b.upper >= -constants::pi;
    if (b.lower > b.upper && !wraps)
      rd.fail(bn, bp, limit > constants::pi
                          ? "min is above max: a box across the antimeridian needs min and max within [-180, 180]"
                          : "min is above max: the constraint can never hold");
    if (std::abs(b.lower) > limit && std::isfinite(b.lower)) rd.fail(bn["min"], bp + ".min", "out of range");
    if (std::abs(b.upper) > limit && std::isfinite(b.upper)) rd.fail(bn["max"], bp + ".max", "out of range");
  };
  bound("latitude_deg", c.latitude_rad, 90.0 * kDeg);
  bound("longitude_deg", c.longitude_rad, 360.0 * kDeg);
  if (!c.latitude_rad.is_set() && !c.longitude_rad.is_set() && !rd.has(n, "zone")) rd.fail(n, path, "give latitude_deg, longitude_deg, zone or a combination");
  return c;
}

void parse_orbit(const YamlReader& rd, const YAML::Node& n, design::OrbitTarget& o, const Mission& m) {
  const std::string path = "optimize.target_orbit";
  rd.check_keys(n, path, {"altitude_km", "flight_path_angle_deg", "inertial_speed_m_s", "circular",
                          "inclination_deg", "semi_major_axis_km", "eccentricity", "raan_deg",
                          "argument_of_perigee_deg", "perigee_altitude_km", "apogee_altitude_km"});
  auto km = [&](const char* key) -> std::optional<double> {
    auto x = rd.optional_number(n, path, key);
    if (x) *x *= 1e3;
    return x;
  };
  auto deg = [&](const char* key) -> std::optional<double> {
    auto x = rd.optional_number(n, path, key);
    if (x) *x *= kDeg;
    return x;
  };
  o.altitude_m = km("altitude_km");
  o.flight_path_angle_rad = deg("flight_path_angle_deg");
  o.inertial_speed_m_s = rd.optional_number(n, path, "inertial_speed_m_s");
  o.circular_speed = rd.has(n, "circular") && rd.boolean(n, path, "circular");
  o.inclination_rad = deg("inclination_deg");
  o.semi_major_axis_m = km("semi_major_axis_km");
  o.eccentricity = rd.optional_number(n, path, "eccentricity");
  o.raan_rad = deg("raan_deg");
  o.argument_of_perigee_rad = deg("argument_of_perigee_deg");
  o.perigee_altitude_m = km("perigee_altitude_km");
  o.apogee_altitude_m = km("apogee_altitude_km");
  const double lowest = 80e3;  // nothing stays in orbit below the upper atmosphere
  if (o.altitude_m && *o.altitude_m < lowest) rd.fail(n["altitude_km"], path + ".altitude_km", "an orbit needs at least 80 km");
  if (o.perigee_altitude_m && *o.perigee_altitude_m < lowest) rd.fail(n["perigee_altitude_km"], path + ".perigee_altitude_km", "an orbit needs at least 80 km");
  if (o.semi_major_axis_m && *o.semi_major_axis_m < m.earth.equatorial_radius_m + lowest)
    rd.fail(n["semi_major_axis_km"], path + ".semi_major_axis_km", "lies below 80 km above the Earth's equatorial radius");
  if (o.inclination_rad && (*o.inclination_rad < 0.0 || *o.inclination_rad > constants::pi))
    rd.fail(n["inclination_deg"], path + ".inclination_deg", "must lie in [0, 180]");
  // An inclination outside [latitude, 180 deg - latitude] needs a plane change (a dog-leg, a later
  // burn): refused only when the stages cannot pay for it (parse_optimize, design/plane_change_reach.hpp).
  if (o.eccentricity && (*o.eccentricity < 0.0 || *o.eccentricity >= 1.0))
    rd.fail(n["eccentricity"], path + ".eccentricity", "must lie in [0, 1)");
  if (o.flight_path_angle_rad && std::abs(*o.flight_path_angle_rad) > constants::pi / 2)
    rd.fail(n["flight_path_angle_deg"], path + ".flight_path_angle_deg", "must lie in [-90, 90]");
  if (o.inertial_speed_m_s && (*o.inertial_speed_m_s <= 0.0 || *o.inertial_speed_m_s > 20000.0))
    rd.fail(n["inertial_speed_m_s"], path + ".inertial_speed_m_s", "must lie in (0, 20000]");
  if (o.circular_speed && o.eccentricity && *o.eccentricity > 1e-6)
    rd.fail(n["eccentricity"], path + ".eccentricity", fmt::format("is {} but circular: true asks for a circular orbit", *o.eccentricity));
  if (o.circular_speed && o.perigee_altitude_m && o.apogee_altitude_m && *o.apogee_altitude_m - *o.perigee_altitude_m > 1.0)
    rd.fail(n["apogee_altitude_km"], path + ".apogee_altitude_km", "differs from the perigee altitude but circular: true asks for a circular orbit");
  if (o.inertial_speed_m_s && o.circular_speed)
    rd.fail(n["circular"], path + ".circular", "give inertial_speed_m_s or circular, not both");
  if (o.perigee_altitude_m && o.apogee_altitude_m && *o.perigee_altitude_m > *o.apogee_altitude_m)
    rd.fail(n["perigee_altitude_km"], path + ".perigee_altitude_km", "is above the apogee altitude");
  const bool circular_target = (o.eccentricity && *o.eccentricity < 1e-6) || o.circular_speed;
  if (o.argument_of_perigee_rad && circular_target)
    rd.fail(n["argument_of_perigee_deg"], path + ".argument_of_perigee_deg", "is undefined for a circular orbit");
  if (o.raan_rad && o.inclination_rad && (*o.inclination_rad < 1e-6 || *o.inclination_rad > constants::pi - 1e-6))
    rd.fail(n["raan_deg"], path + ".raan_deg", "is undefined for an equatorial orbit");
}

void parse_optimize(const YamlReader& rd, const YAML::Node& n, MissionFile& m) {
  if (!n) return;
  const std::string path = "optimize";
  rd.check_keys(n, path, {"objective", "size", "structural_mass_factor", "solver", "max_iterations",
                          "tolerance", "target_orbit", "max_dynamic_pressure_kPa", "max_q_alpha_kPa_deg",
                          "max_axial_acceleration_g", "impact_points", "launch_direction",
                          "transcription", "segment_max_s", "pitch_bounds_deg", "yaw_range_deg", "duration_factor", "payload_factor", "ipopt", "keep_out", "gravity_turn_start", "threads",
                          "max_attitude_rate_deg_s", "max_fairing_heat_flux_W_m2"});
  design::ProblemSpec& p = m.problem;
  p.present = true;
  if (rd.has(n, "objective")) {
    const std::string o = rd.string(n, path, "objective");
    if (const auto e = design::parse_name<design::Objective>(o)) p.objective = *e;
    else rd.fail(n["objective"], path + ".objective", fmt::format("unknown objective '{}' ({})", o, design::name_list<design::Objective>()));
  }
  if (rd.has(n, "size")) {
    rd.require_sequence(n["size"], path + ".size", limits::max_elements);
    for (std::size_t i = 0; i < n["size"].size(); ++i) {
      if (!n["size"][i].IsScalar()) rd.fail(n["size"][i], at_index(path + ".size", i), "must be an element name");
      const std::string name = n["size"][i].Scalar();
      element_ref(rd, m.vehicle, n["size"][i], at_index(path + ".size", i), name);
      if (std::find(p.sized_elements.begin(), p.sized_elements.end(), name) != p.sized_elements.end())
        rd.fail(n["size"][i], at_index(path + ".size", i), fmt::format("'{}' is listed twice", name));
      p.sized_elements.push_back(name);
    }
  }
  if (p.objective == design::Objective::min_liftoff_mass && p.sized_elements.empty())
    rd.fail(n, path + ".size", "min_liftoff_mass needs the stages to size (size: [stage names])");
  if (p.objective != design::Objective::min_liftoff_mass && !p.sized_elements.empty())
    rd.fail(n["size"], path + ".size", "a fixed-vehicle objective sizes no stages; remove size");
  if (rd.has(n, "structural_mass_factor")) {
    const auto f = rd.numbers(n, path, "structural_mass_factor");
    if (f.size() != 2 || !(f[0] >= limits::min_structural_mass_factor) || !(f[0] <= 1.0) || !(f[1] >= 1.0) ||
        !(f[1] <= limits::max_structural_mass_factor) || !(f[1] > f[0]))
      rd.fail(n["structural_mass_factor"], path + ".structural_mass_factor",
              fmt::format("must be [min, max] with {} <= min <= 1 <= max <= {}, min < max", limits::min_structural_mass_factor,
                          limits::max_structural_mass_factor));
    p.structural_mass_min_factor = f[0];
    p.structural_mass_max_factor = f[1];
  }
  if (rd.has(n, "solver")) {
    const auto s = design::parse_name<design::Solver>(rd.string(n, path, "solver"));
    if (!s) rd.fail(n["solver"], path + ".solver", "must be " + design::name_list<design::Solver>());
    p.solver = *s;
  }
  if (rd.has(n, "max_iterations")) {
    p.max_iterations = rd.integer(n, path, "max_iterations");
    if (p.max_iterations < 1 || p.max_iterations > limits::max_iterations)
      rd.fail(n["max_iterations"], path + ".max_iterations", fmt::format("must lie in 1..{}", limits::max_iterations));
  }
  if (rd.has(n, "tolerance")) {
    p.tolerance = rd.positive(n, path, "tolerance");
    if (p.tolerance > limits::max_tolerance || p.tolerance < limits::min_tolerance)
      rd.fail(n["tolerance"], path + ".tolerance",
              fmt::format("must lie in [{}, {}] (finer than double precision can honour is refused)", limits::min_tolerance, limits::max_tolerance));
  }
  if (rd.has(n, "target_orbit")) {
    parse_orbit(rd, n["target_orbit"], p.orbit, m);
    if (const std::string why = design::unreachable_inclination(m); !why.empty())
      rd.fail(n["target_orbit"]["inclination_deg"], path + ".target_orbit.inclination_deg", why);
  }
  if (rd.has(n, "max_dynamic_pressure_kPa")) p.max_dynamic_pressure_Pa = rd.positive(n, path, "max_dynamic_pressure_kPa") * 1e3;
  if (rd.has(n, "max_q_alpha_kPa_deg")) p.max_q_alpha_Pa_rad = rd.positive(n, path, "max_q_alpha_kPa_deg") * 1e3 * kDeg;
  if (rd.has(n, "max_axial_acceleration_g")) p.max_axial_acceleration_m_s2 = rd.positive(n, path, "max_axial_acceleration_g") * constants::g0_m_s2;
  if (rd.has(n, "max_attitude_rate_deg_s")) p.max_attitude_rate_rad_s = rd.positive(n, path, "max_attitude_rate_deg_s") * kDeg;
  if (rd.has(n, "max_fairing_heat_flux_W_m2")) {
    if (!m.vehicle.fairing) rd.fail(n["max_fairing_heat_flux_W_m2"], path + ".max_fairing_heat_flux_W_m2", "the vehicle has no fairing");
    p.max_fairing_heat_flux_W_m2 = rd.positive(n, path, "max_fairing_heat_flux_W_m2");
  }
  if (rd.has(n, "impact_points")) {
    rd.require_sequence(n["impact_points"], path + ".impact_points", limits::max_impact_points);
    for (std::size_t i = 0; i < n["impact_points"].size(); ++i)
      p.impacts.push_back(parse_impact(rd, n["impact_points"][i], at_index(path + ".impact_points", i), m));
  }
  if (rd.has(n, "launch_direction")) {
    const std::string d = rd.string(n, path, "launch_direction");
    if (d != "north" && d != "south") rd.fail(n["launch_direction"], path + ".launch_direction", "must be north or south");
    p.launch_southward = d == "south";
  }
  parse_optimize_settings(rd, n, m);  // transcription and bounds: io/optimize_settings.cpp
}

}  // namespace

MissionFile parse_mission(const std::string& text, const std::string& file) {
  YamlReader rd(file);
  if (text.size() > limits::max_file_bytes)
    throw InputError(fmt::format("{}: the file is {} bytes; a mission file may have at most {}", file, text.size(), limits::max_file_bytes));
  YAML::Node root;
  try {
    const std::vector<YAML::Node> docs = YAML::LoadAll(text);
    if (docs.size() > 1) refuse_second_document(file, text, docs[1]);
    if (!docs.empty()) root = docs.front();
  } catch (const YAML::ParserException& e) {
    throw InputError(fmt::format("{}:{}:{}: YAML syntax error: {}", file, e.mark.line + 1, e.mark.column + 1, e.msg));
  }
  if (!root.IsMap() && root.IsDefined() && !root.IsNull() && root.Mark().line >= 0)
    rd.fail(root, "(top level)", "the mission file must be a mapping of keys (name, launch_site, vehicle, flight, ...)");
  if (!root.IsMap()) throw InputError(fmt::format("{}: the mission file must be a mapping of keys (name, launch_site, vehicle, flight, ...)", file));
  rd.check_keys(root, "", {"name", "earth", "atmosphere", "launch_site", "vehicle", "flight", "integration", "optimize", "dispersions"});
  MissionFile m;
  m.source_file = file;
  m.source_sha256 = sha256_hex(text);
  m.name = rd.has(root, "name") ? rd.string(root, "", "name") : file;
  m.earth = parse_earth(rd, root["earth"]);
  m.atmosphere_settings = parse_atmosphere(rd, root["atmosphere"]);
  if (!root["launch_site"]) rd.fail(root, "launch_site", "missing (required)");
  m.launch_site = parse_site(rd, root["launch_site"]);
  if (!root["vehicle"]) rd.fail(root, "vehicle", "missing (required)");
  m.vehicle = parse_vehicle(rd, root["vehicle"]);
  if (wants_auto_sequence(rd, root)) root["flight"] = auto_flight_node(rd, root, m);  // flight: auto (io/auto_sequence.cpp)
  if (!root["flight"]) rd.fail(root, "flight", "missing (required): the list of phases");
  rd.require_sequence(root["flight"], "flight", limits::max_phases);
  if (root["flight"].size() == 0) rd.fail(root["flight"], "flight", "must list at least one phase");
  for (std::size_t i = 0; i < root["flight"].size(); ++i)
    m.phases.push_back(parse_phase(rd, root["flight"][i], at_index("flight", i), m.vehicle));
  check_separation_order(rd, root, m);
  check_sequence(rd, root["flight"], m);
  check_throttle(rd, root, m);  // issue 11 (io/throttle_keys.cpp)
  if (flight::with_law(m.phases.front().steering, [](const auto& law) { return law.zero_alpha; }))
    rd.fail(root["flight"][0]["steering"], "flight[0].steering", "a gravity turn cannot start on the pad (no airspeed); start with vertical");
  if (rd.has(root, "integration")) {
    const YAML::Node n = root["integration"];
    rd.check_keys(n, "integration", {"max_step_atmosphere_s", "max_step_vacuum_s", "output_step_s"});
    // Bounded both ways: a tiny step would make the flight take forever, a large one is
    // inaccurate (the limits and the measurement behind them: docs/reliability.md).
    auto step = [&](const char* key, double& s, double lo, double hi) {
      if (!rd.has(n, key)) return;
      s = rd.positive(n, "integration", key);
      if (s < lo || s > hi) rd.fail(n[key], fmt::format("integration.{}", key), fmt::format("must lie in [{}, {}] s, got {}", lo, hi, s));
    };
    step("max_step_atmosphere_s", m.integration.max_step_atmosphere_s, limits::min_step_s, limits::max_step_atmosphere_s);
    step("max_step_vacuum_s", m.integration.max_step_vacuum_s, limits::min_step_s, limits::max_step_vacuum_s);
    step("output_step_s", m.integration.output_step_s, limits::min_output_step_s, limits::max_output_step_s);
  }
  parse_optimize(rd, root["optimize"], m);
  parse_safety(rd, root, m);  // range safety: zones, keep-out, dispersions (io/zones_file.cpp)
  check_mission(rd, root, m);  // physics and cross-field consistency (mission_checks.cpp)
  check_engine_sizing(rd, root, m);  // issue 11 (io/engine_keys.cpp)
  m.problem.phrasing_notes = design::changed_default_warnings(m);  // design/phrasing.hpp
  for (auto& note : design::normalise_phrasing(m)) m.problem.phrasing_notes.push_back(std::move(note));
  design::fill_initial_steering(m);
  return m;
}

MissionFile load_mission(const std::string& path) {
  // Only a regular file of modest size: a device (/dev/zero) or a pipe could be read forever.
  return parse_mission(read_input_file(path, "mission file", limits::max_file_bytes), path);
}

}  // namespace liftoff::io
