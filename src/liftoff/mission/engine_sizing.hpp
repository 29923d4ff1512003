#pragma once
// Engines sized with their stage (docs/models/engine-sizing.md). An element with an
// EngineSizing keeps the file's Isp and nozzle shape; its thrust, mass flow and exit area scale
// by one factor s so that its thrust at ignition is thrust_to_weight * g0 * (mass at ignition),
// and its engine is counted once in its dry mass:
//   T_vac = s T_vac,file,  mdot = s mdot_file,  A_e = s A_e,file,
//   m_E,file = k T_vac,file              (the file's engine, k = engine mass per N of thrust),
//   dry = (m_s - r m_E,file) + s m_E,file,  r = m_s / m_s,file,
// i.e. the structure without its engine scales with the stage as m_s does (eq. 23) and the
// engine is the sized thrust's: dm_engine = dry - m_s = m_E,file (s - r) per unit. The file's
// engine is inside the file's structural mass (the paper's eps includes it), so an unsized
// element, or the file's vehicle at s = 1, is the paper's vehicle exactly. The ignition mass
// depends on the engine masses of the group igniting together and above: solved in closed form
// group by group, from the top down. Written once for any scalar, so that the derivatives reach
// the optimizer.
#include <string>
#include <vector>

#include "liftoff/earth/constants.hpp"
#include "liftoff/earth/scalar.hpp"
#include "liftoff/mission/phase.hpp"
#include "liftoff/vehicle/vehicle.hpp"

namespace liftoff::mission {

// Per unit of an element, after sizing.
template <class T>
struct SizedEngine {
  T scale;                 // s [-]
  T vacuum_thrust_N;       // [N]
  T mass_flow_kg_s;        // [kg/s]
  T exit_area_m2;          // [m^2]
  T engine_mass_delta_kg;  // added to the structural mass m_s: m_E,file (s - m_s / m_s,file) [kg]
};

inline bool any_engine_sized(const vehicle::Vehicle& v) {
  for (const auto& e : v.elements)
    if (e.engine_sizing) return true;
  return false;
}

// The file's engine mass per unit, m_E,file = k T_vac,file [kg]: the part of the file's structural
// mass that is engine (0 without sizing). The loader keeps it below the structural mass.
inline double file_engine_mass_kg(const vehicle::Element& el) {
  return el.engine_sizing ? el.engine_sizing->engine_mass_per_thrust_kg_N * el.engine.vacuum_thrust_N() : 0.0;
}

// The first phase each element burns in (-1: never).
inline std::vector<int> ignition_phases(const vehicle::Vehicle& v, const std::vector<Phase>& phases) {
  std::vector<int> ign(v.elements.size(), -1);
  for (std::size_t p = 0; p < phases.size(); ++p)
    for (int e : phases[p].burning)
      if (ign[e] < 0) ign[e] = int(p);
  return ign;
}

// Which elements (and the fairing, last entry) are still attached at the start of phase p.
inline std::vector<bool> attached_at(const vehicle::Vehicle& v, const std::vector<Phase>& phases, int p) {
  std::vector<bool> on(v.elements.size() + 1, true);
  on.back() = v.fairing.has_value();
  for (int q = 0; q < p; ++q)
    for (const auto& ev : phases[q].events)
      if (ev.kind == mission::EventKind::jettison_fairing) on.back() = false;
      else if (ev.element >= 0) on[ev.element] = false;
  return on;
}

// Why this vehicle's engine sizing is not defined ("" if it is): the ignition mass must not
// depend on propellant burnt earlier by an element still attached (its flow would be circular).
inline std::string engine_sizing_problem(const vehicle::Vehicle& v, const std::vector<Phase>& phases) {
  const std::vector<int> ign = ignition_phases(v, phases);
  for (std::size_t i = 0; i < v.elements.size(); ++i) {
    if (!v.elements[i].engine_sizing) continue;
    if (ign[i] < 0) return v.elements[i].name + " never burns";
    const std::vector<bool> on = attached_at(v, phases, ign[i]);
    for (std::size_t e = 0; e < v.elements.size(); ++e)
      if (on[e] && ign[e] >= 0 && ign[e] < ign[i])
        return v.elements[i].name + " ignites while " + v.elements[e].name +
               ", which burnt before, is still attached (its ignition mass would depend on that burn)";
  }
  return "";
}

// The sized engines of every element; masses per unit as in FlightInputs. liftoff_pressure_Pa:
// ambient pressure on the pad (elements igniting later are sized on their vacuum thrust).
template <class T>
std::vector<SizedEngine<T>> size_engines(const vehicle::Vehicle& v, const std::vector<Phase>& phases,
                                         const std::vector<T>& structural_mass_kg, const T& payload_mass_kg,
                                         double liftoff_pressure_Pa, int nd) {
  const std::size_t ne = v.elements.size();
  std::vector<SizedEngine<T>> out;
  out.reserve(ne);
  for (const auto& el : v.elements)
    out.push_back({constant<T>(1.0, nd), constant<T>(el.engine.vacuum_thrust_N(), nd),
                   constant<T>(el.engine.mass_flow_kg_s, nd), constant<T>(el.engine.nozzle_exit_area_m2, nd),
                   constant<T>(0.0, nd)});
  if (!any_engine_sized(v)) return out;
  const std::vector<int> ign = ignition_phases(v, phases);
  for (int p = int(phases.size()) - 1; p >= 0; --p) {
    std::vector<int> group;
    for (std::size_t e = 0; e < ne; ++e)
      if (v.elements[e].engine_sizing && ign[e] == p) group.push_back(int(e));
    if (group.empty()) continue;
    const std::vector<bool> on = attached_at(v, phases, p);
    // Ignition mass with the group's file engines (and the engines sized above).
    T m0 = constant<T>(on.back() ? v.fairing->mass_kg : 0.0, nd) + payload_mass_kg;
    for (std::size_t e = 0; e < ne; ++e)
      if (on[e]) {
        const auto& el = v.elements[e];
        m0 += double(el.count) * (structural_mass_kg[e] + el.propellant_mass_kg(structural_mass_kg[e]) +
                                  out[e].engine_mass_delta_kg);
      }
    // m = m0 + sum_g a_g (s_g - r_g), s_g = b_g m  =>  m = (m0 - sum a r) / (1 - sum a b);
    // a_g = count m_E,file, r_g = m_s / m_s,file (the file's engine share that scales with m_s).
    const double pressure = p == 0 ? liftoff_pressure_Pa : 0.0;
    T sum_ar = constant<T>(0.0, nd);
    double sum_ab = 0.0;
    std::vector<double> b(group.size());
    std::vector<T> r(group.size());
    for (std::size_t k = 0; k < group.size(); ++k) {
      const auto& el = v.elements[group[k]];
      const double tv = el.engine.vacuum_thrust_N();
      const double f_ref = el.count * (tv - el.engine.nozzle_exit_area_m2 * pressure);
      const double a = el.count * file_engine_mass_kg(el);
      b[k] = el.engine_sizing->thrust_to_weight * constants::g0_m_s2 / f_ref;
      r[k] = structural_mass_kg[group[k]] / el.structural_mass_kg;
      sum_ar += a * r[k];
      sum_ab += a * b[k];
    }
    const T m = (m0 - sum_ar) / (1.0 - sum_ab);  // sum_ab < 1: checked by the loader (engines lift themselves)
    for (std::size_t k = 0; k < group.size(); ++k) {
      const auto& el = v.elements[group[k]];
      SizedEngine<T>& s = out[group[k]];
      s.scale = b[k] * m;
      s.vacuum_thrust_N = el.engine.vacuum_thrust_N() * s.scale;
      s.mass_flow_kg_s = el.engine.mass_flow_kg_s * s.scale;
      s.exit_area_m2 = el.engine.nozzle_exit_area_m2 * s.scale;
      s.engine_mass_delta_kg = file_engine_mass_kg(el) * (s.scale - r[k]);
    }
  }
  return out;
}

}  // namespace liftoff::mission
