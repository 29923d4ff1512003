#pragma once
// `vertical`: thrust along the local (geocentric) vertical; no variables.
#include "liftoff/flight/steering.hpp"
#include "liftoff/earth/constants.hpp"

namespace liftoff::flight {

struct VerticalLaw : LawBase {
  static constexpr const char* name = "vertical";
  static constexpr bool yaw_defined = false;  // the yaw of a vertical attitude is undefined
  static constexpr bool scalar_form = true;

  // The pitch is vertical; the yaw (and its variable) stays the one handed in.
  template <class T>
  Handover<T> hand_over(const SteeringProfile<T>&, const StepSample<T>&, const Handover<T>& previous, int,
                        const Steering&) const {
    Handover<T> h = previous;
    h.attitude.pitch_rad = T(constants::pi / 2);
    h.pitch_ref = {};
    return h;
  }
};

}  // namespace liftoff::flight
