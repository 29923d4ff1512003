#pragma once
// The flight sequence's types are the mission's (mission/phase.hpp, namespace liftoff::mission, a layer
// below flight); the flight code names them unqualified.
#include "liftoff/mission/phase.hpp"

namespace liftoff::flight {

using mission::DurationKind;
using mission::Event;
using mission::EventKind;
using mission::Phase;
using mission::Steering;
using mission::Throttle;

}  // namespace liftoff::flight
