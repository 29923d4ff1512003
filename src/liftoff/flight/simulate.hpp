#pragma once
// Fly a mission: the phases in order, joined at their events (eq. 20).
#include "liftoff/flight/flight_inputs.hpp"
#include "liftoff/flight/records.hpp"

namespace liftoff {
struct Mission;
}

namespace liftoff::flight {

struct SimulationOptions {
  bool record_samples = true;
  // Accuracy reference: adaptive Dormand-Prince (double only) instead of fixed RK4.
  bool adaptive = false;
  double relative_tolerance = 1e-11;
  double absolute_tolerance = 1e-8;
  double output_step_s = 1.0;  // sample spacing of the adaptive flight [s]
};

// Fixed-step RK4 with the mission's step counts: the whole flight is a smooth function
// of the inputs, so the optimizer can differentiate it (T = AD).
template <class T>
FlightResult<T> simulate(const Mission& mission, const FlightInputs<T>& inputs,
                         const SimulationOptions& options = {});

// The fixed RK4 step count of each phase, from its nominal duration and the step bounds.
std::vector<int> resolve_step_counts(const Mission& mission, const FlightInputs<double>& inputs);

}  // namespace liftoff::flight
