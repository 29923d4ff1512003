#include "liftoff/design/phrasing.hpp"

#include <fmt/format.h>

#include <cmath>

#include "liftoff/flight/steering/registry.hpp"
#include "liftoff/earth/constants.hpp"

namespace liftoff::design {
namespace {

constexpr double kVerticalPitchRad = constants::pi / 2;

// Whether phase p starts vertical: the first phase, or one after a vertical phase.
bool starts_vertical(const Mission& m, std::size_t p) {
  return p == 0 || m.phases[p - 1].steering.law == "vertical";
}

}  // namespace

std::vector<std::string> normalise_phrasing(PosedMission& m) {
  std::vector<std::string> notes;
  if (!m.problem.present || !m.problem.align_gravity_turn_start) return notes;
  for (std::size_t p = 0; p < m.phases.size(); ++p) {
    mission::Steering& s = m.phases[p].steering;
    if (s.law != "pitch_yaw" || s.start_free || s.values.size() != 2 || !flight::hands_over_to_zero_alpha(m.phases, p)) continue;
    // The middle node on the flight as written: halfway from the start attitude to the node
    // (known when the phase starts vertical; else left to the first guess).
    const double pitch = s.values[0], yaw = s.values[1];
    const bool known = std::isfinite(pitch) && starts_vertical(m, p);
    const double mid_pitch = known ? 0.5 * (kVerticalPitchRad + pitch) : std::nan("");
    const double mid_yaw = known ? yaw : std::nan("");
    s.values = {mid_pitch, mid_yaw, pitch, yaw};
    notes.push_back(fmt::format(
        "phase '{}' has one pitch/yaw node before the gravity turn; under gravity_turn_start: aligned its end is fixed "
        "by the alignment rows, so it is flown with two nodes (a node added at the middle of the phase, on the same "
        "first-guess flight; result.json names them '#1' and '#2'). Write {{nodes: 2}} to say so, or "
        "gravity_turn_start: free for the paper's formulation",
        m.phases[p].name));
  }
  return notes;
}

std::vector<std::string> changed_default_warnings(const PosedMission& m) {
  std::vector<std::string> out;
  if (!m.problem.present || m.problem.align_gravity_turn_start_given) return out;
  for (std::size_t p = 0; p < m.phases.size(); ++p)
    if (flight::hands_over_to_zero_alpha(m.phases, p)) {
      out.push_back(fmt::format(
          "optimize.gravity_turn_start is not given: its default changed from 'free' to 'aligned' (CHANGELOG.md), "
          "so '{}' must end with its thrust along the air-relative velocity; state gravity_turn_start: aligned, "
          "or free for the paper's formulation, to silence this",
          m.phases[p].name));
      break;
    }
  return out;
}

}  // namespace liftoff::design
