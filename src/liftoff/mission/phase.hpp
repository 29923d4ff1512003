#pragma once
// The flight sequence: an ordered list of phases joined at events (paper Fig. 4, eq. 20).
#include <string>
#include <vector>

#include "liftoff/mission/throttle.hpp"

namespace liftoff::mission {

enum class DurationKind {
  fixed,    // duration_s as given
  burnout,  // until the propellant of `burnout_element` is exhausted (depends on its mass)
  free      // chosen by the optimizer (a cut-off time); duration_s is the initial guess
};

// Steering of one phase: a law by name (the laws are types, listed in one place:
// flight/steering/registry.hpp) and its values, in the law's own layout. The values are the
// initial values of the law's decision variables; NaN leaves one to the first guess
// (design/initial_guess.hpp). pitch_yaw: pitch and yaw of node 1, node 2, ... [rad], nodes at
// equal fractions j/n (j = 1..n) of the phase; the value at the start of the phase is the
// attitude at the end of the previous phase, so that the commanded attitude is continuous
// across phases. With start_free (`start: free`) the start is a node of its own (the first of
// n + 1, at fraction 0) and the attitude may jump there (at t = 0 or at a phase boundary).
struct Steering {
  std::string law = "vertical";
  std::vector<double> values;
  bool start_free = false;
};

enum class EventKind { separate, jettison_fairing };

struct Event {
  EventKind kind = EventKind::separate;
  int element = -1;  // for separate: index into Vehicle::elements
};

struct Phase {
  std::string name;
  std::vector<int> burning;  // indices of the burning elements (empty: coast)
  DurationKind duration_kind = DurationKind::fixed;
  double duration_s = 0.0;   // fixed, or initial guess for free; ignored for burnout
  int burnout_element = -1;  // for burnout
  Steering steering;
  Throttle throttle;          // none: full thrust (docs/models/throttle.md)
  std::vector<Event> events;  // at the end of the phase, in order
  int steps = 0;              // fixed RK4 steps (0: chosen from the maximum step size)
};

}  // namespace liftoff::mission
