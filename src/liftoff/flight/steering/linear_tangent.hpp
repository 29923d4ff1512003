#pragma once
// `{law: linear_tangent, pitch_deg, tan_pitch_rate_per_s, yaw_deg}`: the linear tangent law of
// Bryson and Ho (Applied Optimal Control, 1975, sec. 2.7), the optimal thrust direction of a
// flat-earth vacuum ascent: tan(pitch) = tan(pitch_0) - c tau, tau the time since the phase
// start, along a constant yaw. Pitch and yaw are measured in the local horizon (as every law's
// attitude here), which makes every multiple-shooting segment depend on its own state only.
// Values: pitch_0 [rad], c [1/s], yaw [rad]; all three are decision variables, and the attitude
// may jump at the phase start (pitch_0 is free).
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "liftoff/flight/steering.hpp"
#include "liftoff/earth/constants.hpp"

namespace liftoff::flight {

struct LinearTangentLaw : LawBase {
  static constexpr const char* name = "linear_tangent";
  static constexpr bool commands_attitude = true;
  // The end attitude depends on pitch_0 and c: more than one variable per angle.
  static constexpr bool hands_over_variables = false;
  static constexpr double kMaxPitch = 89.0 * constants::pi / 180.0;  // tan(pitch_0) stays finite
  static constexpr double kRateScale = 1e-2;  // [1/s] per unit of the NLP variable
  static constexpr double kMaxRate = 0.1;     // [1/s]: tan(pitch) changes by at most 0.1 per second

  std::vector<LawKey> keys() const {
    const double deg = constants::deg, open = std::numeric_limits<double>::quiet_NaN();
    return {{"pitch_deg", deg, -89.0, 89.0, open}, {"tan_pitch_rate_per_s", 1.0, -kMaxRate, kMaxRate, open},
            {"yaw_deg", deg, -720.0, 720.0, open}};
  }

  std::vector<LawVariable> variables(const Steering& s, const std::string& phase, const AngleLimits& lim) const {
    const double y0 = s.values[2];
    return {{fmt::format("pitch {} start", phase), lim.pitch_min_rad, std::min(lim.pitch_max_rad, kMaxPitch), 1.0, true, "deg", LawBound::pitch},
            {fmt::format("tan pitch rate {} [1/s]", phase), -kMaxRate, kMaxRate, kRateScale, false, "1/s", LawBound::own},
            {fmt::format("yaw {}", phase), y0 - lim.yaw_range_rad, y0 + lim.yaw_range_rad, 1.0, true, "deg", LawBound::yaw}};
  }

  template <class T>
  void start(SteeringProfile<T>& p, const std::vector<T>& values, const Steering&, const Handover<T>&, const Vec3<T>&) const {
    p.values = values;
  }

  // Every segment of the phase reads all three values.
  template <class T>
  void seed(SteeringProfile<T>& p, const Steering&, const SegmentSlots& seg, const Handover<T>&,
            std::array<AngleRef, 4>& refs) const {
    for (int i = 0; i < 3; ++i) {
      const int slot = seg.first_slot < 0 ? -1 : seg.first_slot + i;
      p.values[i] = seeded_slot<T>(value_of(p.values[i]), slot, seg.derivatives, i == 1 ? kRateScale : 1.0);
      refs[i] = {seg.phase, i};
    }
    refs[3] = {};
  }

  template <class T>
  static T pitch_at(const SteeringProfile<T>& p, const T& tau_s) {
    using std::atan2; using std::tan;  // atan(u) = atan2(u, 1): AutoDiff has atan2 (earth/scalar.hpp), not atan
    return atan2(T(tan(p.values[0]) - p.values[1] * tau_s), T(1.0));
  }

  template <class T>
  Vec3<T> direction(const SteeringProfile<T>& p, const SteeringInstant<T>& at, Attitude<T>& att) const {
    att = {pitch_at(p, at.tau_s), p.values[2]};
    return direction_from_attitude(at.local, att.pitch_rad, att.yaw_rad);
  }

  // The end attitude; its yaw is the yaw variable (a vertical phase after it passes that on), its
  // pitch depends on pitch_0 and c (no one variable: hands_over_variables).
  template <class T>
  Handover<T> hand_over(const SteeringProfile<T>& p, const StepSample<T>& end, const Handover<T>& previous, int phase,
                        const Steering& s) const {
    Handover<T> h = LawBase::hand_over(p, end, previous, phase, s);
    h.yaw_ref = {phase, 2};
    return h;
  }

  void bias(std::vector<double>& values, double pitch_rad, double yaw_rad) const {
    values[0] += pitch_rad;
    values[2] += yaw_rad;
  }

  // pitch_0 from the guess at the start, c so that the law meets the guess at the end.
  void fill_guess(Steering& s, const std::vector<bool>& open, double t0, double t1, double yaw,
                  const std::function<double(double)>& pitch_at) const {
    auto& v = s.values;
    if (open[0]) v[0] = std::clamp(pitch_at(t0), -kMaxPitch, kMaxPitch);
    if (open[1]) v[1] = std::clamp((std::tan(v[0]) - std::tan(std::clamp(pitch_at(t1), -kMaxPitch, kMaxPitch))) / std::max(t1 - t0, 1.0),
                                   -kMaxRate, kMaxRate);
    if (open[2]) v[2] = yaw;
  }
};

}  // namespace liftoff::flight
