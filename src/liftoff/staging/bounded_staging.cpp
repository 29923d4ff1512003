// P_S with bounds on the stage masses at ignition (a thrust-to-weight condition). docs/models/staging.md sec. 7.
#include "liftoff/staging/bounded_staging.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace liftoff::staging {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A bound counts as met up to this relative excess (the active ones are met by a bisection from below).
constexpr double kBoundTolerance = 1e-9;

bool carries_fairing(const FairingSpec* f) { return f != nullptr && f->mass_kg > 0.0; }

// Stages [first, last) as a vehicle of their own, with the fairing if one of them drops it.
struct Segment {
  std::vector<StageSpec> stages;
  FairingSpec fairing{};
  bool has_fairing = false;
  const FairingSpec* fairing_ptr() const { return has_fairing ? &fairing : nullptr; }
};

Segment segment(const std::vector<StageSpec>& stages, std::size_t first, std::size_t last, const FairingSpec* f) {
  Segment s;
  s.stages.assign(stages.begin() + static_cast<std::ptrdiff_t>(first), stages.begin() + static_cast<std::ptrdiff_t>(last));
  if (carries_fairing(f) && static_cast<std::size_t>(f->stage_index) >= first &&
      static_cast<std::size_t>(f->stage_index) < last) {
    s.fairing = *f;
    s.fairing.stage_index -= static_cast<int>(first);
    s.has_fairing = true;
  }
  return s;
}

double delta_v_limit(const std::vector<StageSpec>& stages) {
  double b = 0;
  for (const auto& s : stages) b += -s.exhaust_velocity_m_s * std::log(s.structural_fraction);
  return b;
}

}  // namespace

double max_delta_v_for_mass(const std::vector<StageSpec>& stages, double liftoff_mass_kg, double payload_mass_kg,
                            const FairingSpec* fairing) {
  const double base = payload_mass_kg + (carries_fairing(fairing) ? fairing->mass_kg : 0.0);
  if (!(liftoff_mass_kg > base)) return 0.0;
  auto mass = [&](double dv) {
    try {
      return optimal_staging(stages, dv, payload_mass_kg, fairing).liftoff_mass_kg;
    } catch (const std::invalid_argument&) {
      return kInf;  // beyond the stages' reach
    }
  };
  // The minimum lift-off mass increases with the total delta-v (to +inf at the limit sum c ln(1/eps)):
  // bisection, the lower end always meeting the mass.
  double lo = 0.0;
  double hi = delta_v_limit(stages);
  for (int i = 0; i < 200 && hi - lo > 1e-11 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (mass(mid) <= liftoff_mass_kg ? lo : hi) = mid;
  }
  return lo;
}

StagingResult optimal_staging_bounded(const std::vector<StageSpec>& stages, double total, double payload,
                                      const FairingSpec* fairing, const std::vector<double>& max_mass) {
  constexpr const char* where = "optimal_staging_bounded";
  const std::size_t n = stages.size();
  if (!max_mass.empty() && max_mass.size() != n)
    throw std::invalid_argument(std::string(where) + ": one ignition-mass bound per stage is needed (got " +
                                std::to_string(max_mass.size()) + " for " + std::to_string(n) + " stages)");
  auto bound = [&](std::size_t k) { return max_mass.empty() ? kInf : max_mass[k]; };
  for (std::size_t k = 0; k < n; ++k)
    if (!(bound(k) > 0))
      throw std::invalid_argument(std::string(where) + ": the ignition-mass bound of stage " + std::to_string(k + 1) +
                                  " must be positive");
  auto meets = [&](const StagingResult& r) {
    for (std::size_t k = 0; k < n; ++k)
      if (r.stages[k].initial_mass_kg > bound(k) * (1 + kBoundTolerance)) return false;
    return true;
  };
  StagingResult best = optimal_staging(stages, total, payload, fairing);  // throws for invalid input
  if (meets(best)) return best;

  // Active sets A of the bounds of stages 1..n-1 (stage 0's bound is the lift-off mass, the objective itself:
  // it can only be checked). With A = {a_1 < ... < a_m} held as equalities, segment [a_j, a_j+1) lifts
  // m_i,a_j+1 (M at a_j+1; the payload above a_m) at the ignition mass M_a_j and delivers the most delta-v it
  // can for that mass; the bottom segment [0, a_1) is the P_S of the remaining delta-v with payload M_a_1.
  // The lightest candidate that meets every bound is the optimum (the optimum's own active set is one of them).
  bool found = false;
  const unsigned subsets = n > 1 ? (1u << (n - 1)) : 1u;
  for (unsigned mask = 1; mask < subsets; ++mask) {
    std::vector<std::size_t> active;
    bool finite = true;
    for (std::size_t k = 1; k < n; ++k)
      if (mask & (1u << (k - 1))) {
        active.push_back(k);
        finite = finite && std::isfinite(bound(k));
      }
    if (!finite) continue;
    std::vector<double> dv(n, 0.0);
    double dv_above = 0.0;
    bool ok = true;
    for (std::size_t j = active.size(); j-- > 0 && ok;) {
      const std::size_t a = active[j];
      const std::size_t b = j + 1 < active.size() ? active[j + 1] : n;
      const double lifted = j + 1 < active.size() ? bound(b) : payload;
      const Segment sg = segment(stages, a, b, fairing);
      const double seg_dv = max_delta_v_for_mass(sg.stages, bound(a), lifted, sg.fairing_ptr());
      if (!(seg_dv > 0)) {
        ok = false;
        break;
      }
      const StagingResult r = optimal_staging(sg.stages, seg_dv, lifted, sg.fairing_ptr());
      for (std::size_t i = 0; i < sg.stages.size(); ++i) dv[a + i] = r.stages[i].delta_v_m_s;
      dv_above += seg_dv;
    }
    if (!ok || !(total - dv_above > 0)) continue;
    const Segment bottom = segment(stages, 0, active.front(), fairing);
    try {
      const StagingResult r0 = optimal_staging(bottom.stages, total - dv_above, bound(active.front()), bottom.fairing_ptr());
      for (std::size_t i = 0; i < bottom.stages.size(); ++i) dv[i] = r0.stages[i].delta_v_m_s;
      StagingResult cand = size_for_stage_delta_v(stages, dv, payload, fairing);
      if (!meets(cand) || (found && cand.liftoff_mass_kg >= best.liftoff_mass_kg)) continue;
      cand.lagrange_multiplier_m_s = r0.lagrange_multiplier_m_s;
      for (std::size_t k : active) cand.active_ignition_bounds.push_back(static_cast<int>(k));
      best = cand;
      found = true;
    } catch (const std::invalid_argument&) {
      continue;  // the bottom segment cannot reach the rest of the delta-v
    }
  }
  if (!found) {
    std::string list;
    for (std::size_t k = 0; k < n; ++k)
      if (std::isfinite(bound(k)))
        list += (list.empty() ? "" : ", ") + stages[k].name + " <= " + std::to_string(static_cast<long long>(bound(k))) + " kg";
    throw std::invalid_argument(std::string(where) + ": no split of " + std::to_string(total) +
                                " m/s meets the stages' ignition-mass (thrust-to-weight) bounds (" + list + ")");
  }
  return best;
}

}  // namespace liftoff::staging
