#pragma once
// A rocket engine (or the cluster of one stage): constant mass flow, thrust by eq. 17.
#include "liftoff/earth/scalar.hpp"

namespace liftoff::vehicle {

struct Engine {
  double exhaust_velocity_m_s = 0.0;  // vacuum effective exhaust velocity v_ex [m/s]
  double mass_flow_kg_s = 0.0;        // propellant mass flow [kg/s] (eq. 11)
  double nozzle_exit_area_m2 = 0.0;   // A_e [m^2]

  double vacuum_thrust_N() const { return exhaust_velocity_m_s * mass_flow_kg_s; }

  // Eq. 17: T = v_ex * mdot - A_e * p_a.
  template <class T>
  T thrust_N(const T& ambient_pressure_Pa) const {
    return vacuum_thrust_N() - nozzle_exit_area_m2 * ambient_pressure_Pa;
  }
};

}  // namespace liftoff::vehicle
