#pragma once
// Throttle nodes of a phase in flight (issue 11, docs/models/throttle.md). The throttle k scales
// the mass flow and the vacuum thrust of the phase's throttleable burning elements together (Isp
// constant); the nozzle pressure term A_e p_a stays. k is linear between nodes at equal fractions
// s_j = j/(n-1) of the phase, so the propellant burnt, m_dot D K(s) with K(s) = integral of k from 0
// to s, is a closed form, and the mean throttle K(1) turns a burn-out duration into
// D = propellant left / (m_dot K(1)): exact and smooth in the nodes, the masses and the durations.
#include <algorithm>
#include <cstddef>
#include <vector>

#include "liftoff/earth/scalar.hpp"
#include "liftoff/flight/node_interval.hpp"
#include "liftoff/flight/mission_types.hpp"
#include "liftoff/mission/mission.hpp"

namespace liftoff::flight {

// The throttled units of one phase.
template <class T>
struct ThrottledBurn {
  std::vector<T> nodes;        // empty: nothing throttles in this phase
  T vacuum_thrust_N = T(0.0);  // rated sums over the throttled units
  T mass_flow_kg_s = T(0.0);
};

// k(s) at phase fraction s in [0, 1].
template <class T>
T throttle_at(const std::vector<T>& k, const T& s) {
  const int n = static_cast<int>(k.size()) - 1;
  if (n == 0) return k.front();
  const auto [j, w] = node_interval(s, n);
  return k[j] + w * (k[j + 1] - k[j]);
}

// K(s): the integral of k from 0 to s (a quadratic on each interval).
template <class T>
T throttle_integral(const std::vector<T>& k, const T& s) {
  const int n = static_cast<int>(k.size()) - 1;
  if (n == 0) return k.front() * s;
  const double h = 1.0 / n;
  const auto [j, w] = node_interval(s, n);
  T sum = 0.0 * k.front();  // carries the derivative size (scalar.hpp)
  for (int i = 0; i < j; ++i) sum += (0.5 * h) * (k[i] + k[i + 1]);
  return sum + (w * h) * (k[j] + (0.5 * w) * (k[j + 1] - k[j]));
}

// K(1), the mean throttle over the phase.
template <class T>
T throttle_mean(const std::vector<T>& k) {
  const T one = 0.0 * k.front() + 1.0;  // with the nodes' derivative size (an AD constant without one breaks products)
  return throttle_integral(k, one);
}

// Whether element e throttles in phase ph: the phase has nodes and the element a range.
inline bool throttles(const Mission& m, const Phase& ph, int e) {
  return ph.throttle.given() && m.vehicle.elements[e].throttle.has_value();
}

// The bounds of a phase's throttle nodes: the intersection of the ranges of its throttleable
// burning elements (none: empty range {1, 1}; the loader refuses nodes on such a phase).
inline vehicle::ThrottleRange phase_throttle_range(const Mission& m, const Phase& ph) {
  vehicle::ThrottleRange r{0.0, 1e9};
  bool any = false;
  for (int e : ph.burning)
    if (const auto& t = m.vehicle.elements[e].throttle) {
      r.min = std::max(r.min, t->min);
      r.max = std::min(r.max, t->max);
      any = true;
    }
  return any ? r : vehicle::ThrottleRange{};
}

// The throttle nodes of phase p: the inputs' when they have them, else the mission's (an input
// built without throttle flies the file's nodes).
template <class T>
std::vector<T> throttle_nodes(const Mission& m, const std::vector<std::vector<T>>& inputs, std::size_t p, int nd) {
  const auto& given = m.phases[p].throttle.nodes;
  if (p < inputs.size() && inputs[p].size() == given.size()) return inputs[p];
  std::vector<T> out;
  for (double k : given) out.push_back(constant<T>(k, nd));
  return out;
}

// Propellant the throttled units burn in the first tau seconds of a phase of duration D.
template <class T>
T throttled_burnt_kg(const ThrottledBurn<T>& b, const T& tau_s, const T& duration_s) {
  return b.mass_flow_kg_s * duration_s * throttle_integral(b.nodes, T(tau_s / duration_s));
}

// Vacuum thrust of the throttled units at phase time tau.
template <class T>
T throttled_vacuum_thrust_N(const ThrottledBurn<T>& b, const T& tau_s, const T& duration_s) {
  return b.vacuum_thrust_N * throttle_at(b.nodes, T(tau_s / duration_s));
}

// The throttle of the throttled units at phase time tau, for output (1 when nothing throttles).
template <class T>
double throttle_value(const ThrottledBurn<T>& b, const T& tau_s, const T& duration_s) {
  return b.nodes.empty() ? 1.0 : value_of(throttle_at(b.nodes, T(tau_s / duration_s)));
}

}  // namespace liftoff::flight
