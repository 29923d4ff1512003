#pragma once
// The engines of a mission's flight after engine sizing (mission/engine_sizing.hpp): the hook
// the simulation calls. Without sizing these are the file's engines.
#include <vector>

#include "liftoff/atmosphere/atmosphere.hpp"
#include "liftoff/mission/mission.hpp"
#include "liftoff/mission/engine_sizing.hpp"

namespace liftoff::flight {

template <class T>
std::vector<mission::SizedEngine<T>> sized_engines(const Mission& m, const std::vector<T>& structural_mass_kg,
                                                   const T& payload_mass_kg, int nd) {
  double pad_pressure_Pa = 0.0;
  if (mission::any_engine_sized(m.vehicle)) {
    const atmosphere::Atmosphere atm = atmosphere::make_atmosphere(m.atmosphere_settings);
    pad_pressure_Pa = atmosphere::evaluate(atm, m.launch_site.altitude_m).pressure_Pa;
  }
  return mission::size_engines(m.vehicle, m.phases, structural_mass_kg, payload_mass_kg, pad_pressure_Pa, nd);
}

}  // namespace liftoff::flight
