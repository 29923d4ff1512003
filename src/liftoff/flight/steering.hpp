#pragma once
// What every steering law shares: attitudes, the per-flight profile of a phase, the attitude a
// phase hands to the next, and LawBase, the defaults a law overrides. The laws themselves are
// types, one file each in flight/steering/, listed in flight/steering/registry.hpp
// (docs/architecture.md, "How to add a steering law").
#include <functional>
#include <string>
#include <vector>

#include "liftoff/earth/frames.hpp"
#include "liftoff/flight/records.hpp"
#include "liftoff/flight/mission_types.hpp"
#include "liftoff/earth/constants.hpp"

namespace liftoff::flight {

template <class T>
struct Attitude {
  T pitch_rad;
  T yaw_rad;
};

// The steering of one phase during one flight: the law's values with their derivatives.
template <class T>
struct SteeringProfile {
  std::vector<T> values;      // in the law's layout (pitch_yaw: the start node first)
  Vec3<T> hold_direction_eci;  // hold
};

// The attitude a phase ends with, for the next phase's start, and the decision variables behind it.
template <class T>
struct Handover {
  Attitude<T> attitude{T(constants::pi / 2), T(0.0)};
  bool yaw_defined = false;
  AngleRef pitch_ref, yaw_ref;
};

// What a law sees at one instant of its phase.
template <class T>
struct SteeringInstant {
  const earth::EnuBasis<T>& local;  // geocentric east-north-up at the vehicle
  const Vec3<T>& v_rel_eci;         // velocity relative to the atmosphere
  const T& v_rel_norm;
  const T& tau_s;                   // time since the phase start [s]
  const T& duration_s;              // of the phase [s]
};

// Multiple shooting: the segment whose steering values are seeded into the 4 angle slots.
struct SegmentSlots {
  int phase = 0;
  int first_step = 0;   // RK4 step of the phase where the segment starts
  int steps = 1;        // RK4 steps of the segment
  int first_slot = -1;  // first of the 4 angle slots (-1: no derivatives)
  int derivatives = 0;  // derivative vector size
};

// A value seeded into a derivative slot with derivative `scale` (d value / d variable).
template <class T>
T seeded_slot(double value, int slot, int derivatives, double scale = 1.0) {
  if constexpr (std::is_same_v<T, double>) return value;
  else {
    T a = constant<T>(value, derivatives);
    if (slot >= 0 && slot < derivatives) a.derivatives()(slot) = scale;
    return a;
  }
}

// Which setting bounds a decision variable of a law (for the diagnosis of active bounds).
enum class LawBound { pitch, yaw, own };

// One decision variable of a law, in its phase (design/launch_problem.cpp makes it a variable).
struct LawVariable {
  std::string name;      // as result.json lists it
  double lower = 0.0, upper = 0.0;  // physical [rad] or [law unit]
  double scale = 1.0;    // physical per unit of the NLP variable
  bool angle = true;     // [rad], shown in degrees
  const char* unit = "deg";  // display unit
  LawBound bound = LawBound::own;
};

// The optimizer's angle limits (design::ProblemSpec), passed down as plain numbers.
struct AngleLimits {
  double pitch_min_rad = 0.0, pitch_max_rad = 0.0;
  double yaw_range_rad = 0.0;  // around the guess
};

// A mission-file key of a law written as a map `{law: name, key: value, ...}` (io/mission_file.cpp).
struct LawKey {
  const char* key;
  double to_si;          // SI value per file value (degrees -> radians)
  double min, max;       // allowed file values
  double default_value;  // NaN: from the first guess
};

// The defaults of every law; a law derives from it and overrides what differs. Every member is
// used through std::visit on flight::AnyLaw, so a law's member shadows the default.
struct LawBase {
  static constexpr bool commands_attitude = false;  // samples report the commanded attitude (else from the direction)
  static constexpr bool zero_alpha = false;          // thrust along the air-relative velocity by construction
  static constexpr bool yaw_defined = true;          // its attitude has a yaw (attitude-rate rows)
  static constexpr bool scalar_form = false;         // written as its bare name in a mission file
  static constexpr bool multiple_shooting = true;    // supported by multiple shooting
  static constexpr bool end_attitude_from_state = false;   // its end attitude is a function of the state
  static constexpr bool hands_over_variables = true;       // its end attitude is one decision variable per angle (or none)

  // Whether it starts from the attitude the previous phase ended with.
  bool reads_previous_attitude(const Steering&) const { return false; }
  // RK4 steps of the phase are a multiple of this (no step straddles a kink of the profile).
  int step_multiple(const Steering&) const { return 1; }
  // Multiple-shooting segments of the phase (0: equal segments of at most optimize.segment_max_s).
  int segments(const Steering&) const { return 0; }
  // Its decision variables, one per value, in the order of the values.
  std::vector<LawVariable> variables(const Steering&, const std::string&, const AngleLimits&) const { return {}; }
  // Mission-file keys of the map form, in the order of the values.
  std::vector<LawKey> keys() const { return {}; }
  // The profile at the phase start from the inputs' values, the previous phase's end and the start position.
  template <class T>
  void start(SteeringProfile<T>&, const std::vector<T>&, const Steering&, const Handover<T>&, const Vec3<T>&) const {}
  // Multiple shooting: seeds the values segment `s` reads into the angle slots and names them in `refs`.
  template <class T>
  void seed(SteeringProfile<T>&, const Steering&, const SegmentSlots&, const Handover<T>&, std::array<AngleRef, 4>&) const {}
  // The thrust direction (ECI); `att` is set when commands_attitude.
  template <class T>
  Vec3<T> direction(const SteeringProfile<T>&, const SteeringInstant<T>& at, Attitude<T>&) const { return at.local.up; }
  // The attitude handed to the next phase, from the end sample (default: its attitude, no variables behind it).
  template <class T>
  Handover<T> hand_over(const SteeringProfile<T>&, const StepSample<T>& end, const Handover<T>&, int, const Steering&) const {
    Handover<T> h;
    h.attitude = {end.pitch_rad, end.yaw_rad};
    h.yaw_defined = true;
    return h;
  }
  // Dispersion: attitude biases [rad] added to the values.
  void bias(std::vector<double>&, double, double) const {}
  // First guess: the values left open (NaN) from the guessed pitch history over [t0, t1] along `yaw`.
  void fill_guess(Steering&, const std::vector<bool>&, double, double, double, const std::function<double(double)>&) const {}
};

// Unit vector of a pitch (above the local horizontal) / yaw (azimuth from north) attitude.
template <class T>
Vec3<T> direction_from_attitude(const earth::EnuBasis<T>& b, const T& pitch, const T& yaw) {
  using std::cos; using std::sin;
  const T cp = cos(pitch);
  return (cp * cos(yaw)) * b.north + (cp * sin(yaw)) * b.east + sin(pitch) * b.up;
}

// Pitch and yaw of a direction; yaw is unwrapped to lie within pi of `yaw_near`.
template <class T>
Attitude<T> attitude_from_direction(const earth::EnuBasis<T>& b, const Vec3<T>& d, double yaw_near) {
  using std::asin; using std::atan2;
  const double pi = constants::pi;
  const T sin_pitch = d.dot(b.up) / d.norm();
  // Rounding can put |sin| a hair above 1 along the vertical: clamp (by value).
  T pitch = value_of(sin_pitch) >= 1.0 ? T(pi / 2) : value_of(sin_pitch) <= -1.0 ? T(-pi / 2) : T(asin(sin_pitch));
  T yaw = atan2(d.dot(b.east), d.dot(b.north));
  while (value_of(yaw) - yaw_near > pi) yaw -= 2.0 * pi;
  while (value_of(yaw) - yaw_near < -pi) yaw += 2.0 * pi;
  return {pitch, yaw};
}

}  // namespace liftoff::flight
