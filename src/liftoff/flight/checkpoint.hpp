#pragma once
// A double flight's state at the start of a phase, kept so that later flights which differ only
// in the steering of that phase and the ones after it fly those phases alone
// (SimulationOptions::save / resume). The first guess's nested searches vary the upper stages'
// steering only: the first stage, most of a flight's RK4 steps, is flown once instead of some
// hundred times, with bit-identical results (the same arithmetic from the same state).
#include "liftoff/flight/flight_inputs.hpp"
#include "liftoff/flight/records.hpp"
#include "liftoff/flight/vehicle_state.hpp"

namespace liftoff {
struct Mission;
}

namespace liftoff::flight {

struct FlightCheckpoint {
  int phase = -1;                    // the phase whose start this is; set before the saving flight
  const Mission* mission = nullptr;  // the saving flight's (a resumed one must fly the same object)
  bool kept = false;                 // the saving flight reached that phase
  FlightInputs<double> inputs;       // of the saving flight (a resumed one must agree before `phase`)
  FlightResult<double> result;       // what the flight had recorded up to the phase
  VehicleState<double> state;        // the vehicle at the start of the phase
};

// Whether a flight of `mission` with `inputs` may resume from `c`: the same mission object, the same
// masses, durations and throttle nodes, and the same steering in the phases before c.phase.
bool resumable(const FlightCheckpoint& c, const Mission& mission, const FlightInputs<double>& inputs);

}  // namespace liftoff::flight
