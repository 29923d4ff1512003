#pragma once
// `{pitch_deg, yaw_deg}` / `{nodes}`: pitch and yaw at nodes, linear in time between them (the
// paper's scheme, sec. III.C). Values: pitch, yaw of node 1, node 2, ... [rad]; the nodes lie at
// fractions j/n of the phase; the start is the previous phase's end attitude, or with
// `start: free` a node of its own (the first value pair, at fraction 0).
#include <cmath>
#include <fmt/format.h>

#include "liftoff/flight/node_interval.hpp"
#include "liftoff/flight/steering.hpp"
#include "liftoff/earth/constants.hpp"

namespace liftoff::flight {

struct PitchYawLaw : LawBase {
  static constexpr const char* name = "pitch_yaw";
  static constexpr bool commands_attitude = true;

  // Node intervals of the phase: the nodes after the start.
  static int intervals(const Steering& s) { return static_cast<int>(s.values.size() / 2) - (s.start_free ? 1 : 0); }
  bool reads_previous_attitude(const Steering& s) const { return !s.start_free; }
  int step_multiple(const Steering& s) const { return intervals(s); }
  int segments(const Steering& s) const { return intervals(s); }  // one per node interval: a segment uses two nodes

  std::vector<LawVariable> variables(const Steering& s, const std::string& phase, const AngleLimits& lim) const {
    std::vector<LawVariable> out;
    for (std::size_t j = 0; j < s.values.size() / 2; ++j) {
      out.push_back({fmt::format("pitch {} #{}", phase, j + 1), lim.pitch_min_rad, lim.pitch_max_rad, 1.0, true, "deg", LawBound::pitch});
      const double y0 = s.values[2 * j + 1];
      out.push_back({fmt::format("yaw {} #{}", phase, j + 1), y0 - lim.yaw_range_rad, y0 + lim.yaw_range_rad, 1.0, true, "deg", LawBound::yaw});
    }
    return out;
  }

  // Profile values: pitch, yaw of the start node, then of nodes 1..n.
  template <class T>
  void start(SteeringProfile<T>& p, const std::vector<T>& values, const Steering& s, const Handover<T>& previous,
             const Vec3<T>&) const {
    constexpr double pi = constants::pi;
    p.values.clear();
    if (!s.start_free) {  // continuity: the start node is the previous phase's end attitude
      p.values.push_back(previous.attitude.pitch_rad);
      T yaw0 = previous.yaw_defined ? previous.attitude.yaw_rad : values[1];
      if (previous.yaw_defined) {  // unwrap towards this phase's first node
        while (value_of(yaw0) - value_of(values[1]) > pi) yaw0 -= 2 * pi;
        while (value_of(yaw0) - value_of(values[1]) < -pi) yaw0 += 2 * pi;
      }
      p.values.push_back(yaw0);
    }
    p.values.insert(p.values.end(), values.begin(), values.end());
  }

  // Segment k's steering: the two nodes of its interval seeded into the angle slots.
  template <class T>
  void seed(SteeringProfile<T>& p, const Steering& s, const SegmentSlots& seg, const Handover<T>& previous,
            std::array<AngleRef, 4>& refs) const {
    const int nodes = intervals(s);
    const int own = s.start_free ? 0 : 1;  // profile node -> the phase's node index
    const int j = seg.first_step * nodes / seg.steps;  // node interval [j, j+1] of the profile
    for (int a = 0; a < 2; ++a) {
      const int node = j + a;  // profile node (0: the phase start)
      AngleRef pr_ref, yr_ref;
      if (node - own >= 0) {
        pr_ref = {seg.phase, 2 * (node - own)};
        yr_ref = {seg.phase, 2 * (node - own) + 1};
      } else {
        pr_ref = previous.pitch_ref;
        yr_ref = previous.yaw_defined ? previous.yaw_ref : AngleRef{seg.phase, 1};
      }
      const int slot = seg.first_slot < 0 ? -1 : seg.first_slot + 2 * a;
      T& pitch = p.values[2 * node];
      T& yaw = p.values[2 * node + 1];
      if (pr_ref.phase >= 0) pitch = seeded_slot<T>(value_of(pitch), slot, seg.derivatives);
      if (yr_ref.phase >= 0) yaw = seeded_slot<T>(value_of(yaw), slot < 0 ? -1 : slot + 1, seg.derivatives);
      refs[2 * a] = pr_ref;
      refs[2 * a + 1] = yr_ref;
    }
  }

  // Linear interpolation at phase fraction s in [0, 1].
  template <class T>
  static Attitude<T> interpolate(const SteeringProfile<T>& p, const T& s) {
    const auto& v = p.values;
    const auto [j, w] = node_interval(s, static_cast<int>(v.size() / 2) - 1);
    return {v[2 * j] + w * (v[2 * j + 2] - v[2 * j]), v[2 * j + 1] + w * (v[2 * j + 3] - v[2 * j + 1])};
  }

  template <class T>
  Vec3<T> direction(const SteeringProfile<T>& p, const SteeringInstant<T>& at, Attitude<T>& att) const {
    att = interpolate(p, T(at.tau_s / at.duration_s));
    return direction_from_attitude(at.local, att.pitch_rad, att.yaw_rad);
  }

  // The last node, with its variables.
  template <class T>
  Handover<T> hand_over(const SteeringProfile<T>& p, const StepSample<T>&, const Handover<T>&, int phase,
                        const Steering& s) const {
    Handover<T> h;
    h.attitude = {p.values[p.values.size() - 2], p.values.back()};
    h.yaw_defined = true;
    const int n = int(s.values.size());
    h.pitch_ref = {phase, n - 2};
    h.yaw_ref = {phase, n - 1};
    return h;
  }

  void bias(std::vector<double>& values, double pitch_rad, double yaw_rad) const {
    for (std::size_t i = 0; i < values.size(); ++i) values[i] += i % 2 == 0 ? pitch_rad : yaw_rad;
  }

  // Every open node at its time.
  void fill_guess(Steering& s, const std::vector<bool>& open, double t0, double t1, double yaw,
                  const std::function<double(double)>& pitch_at) const {
    const int n = int(s.values.size() / 2), first = s.start_free ? 0 : 1;
    for (int j = 0; j < n; ++j) {
      if (!open[2 * j]) continue;
      s.values[2 * j] = pitch_at(t0 + double(j + first) / intervals(s) * (t1 - t0));
      s.values[2 * j + 1] = yaw;
    }
  }
};

}  // namespace liftoff::flight
