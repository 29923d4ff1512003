#pragma once
// What a flight carries from one phase to the next: one struct, so that a phase is a function of
// it, a checkpoint (flight/checkpoint.hpp) is one assignment, and a branch of the trajectory (a
// returning stage) can start from a copy of it taken at an event.
#include <vector>

#include "liftoff/flight/dynamics.hpp"
#include "liftoff/flight/steering.hpp"

namespace liftoff::flight {

template <class T>
struct VehicleState {
  State<T> y;                   // r_eci [m], v_eci [m/s] and the four loss integrals [m/s] (flight/dynamics.hpp)
  T mass_kg = T(0.0);           // [kg]
  T time_s = T(0.0);            // since lift-off [s]
  std::vector<T> consumed_kg;   // propellant burnt per element (per unit) [kg]
  std::vector<bool> attached;   // per element
  bool fairing_attached = false;
  Handover<T> last;             // the attitude the previous phase ended with (vertical before lift-off)
};

}  // namespace liftoff::flight
